//! Template expansion: instances (`"type": "template"`) are replaced by copies of the
//! template's nodes, with ids `<instance>/<inner id>`, and edges through the instance's
//! ports are rewired to the inner ports. Nested templates expand the same way.

use std::collections::{HashMap, HashSet};

use serde_json::Value;

use super::format::{EdgeDef, GraphFile, NodeDef, TemplateDef};
use super::nodes::TEMPLATE_TYPE;
use crate::error::Issue;

use super::limits::{MAX_DEPTH, MAX_NODES};

/// A node of the expanded graph.
pub(crate) struct FlatNode<'a> {
    /// Full id (`inst/inner` inside templates).
    pub id: String,
    pub def: &'a NodeDef,
    /// The template it came from, for messages.
    pub template: Option<&'a str>,
}

/// An edge of the expanded graph, endpoints `node.port` with full ids.
pub(crate) struct FlatEdge {
    pub from: String,
    pub to: String,
    /// Where it was written, for messages (`edges[3]`, `template "arm" edges[0]`).
    pub place: String,
}

/// The expanded graph.
#[derive(Default)]
pub(crate) struct Flat<'a> {
    pub nodes: Vec<FlatNode<'a>>,
    pub edges: Vec<FlatEdge>,
    /// Exposed outputs of instances: (instance id, port, inner `node.port`).
    pub exposed_outputs: Vec<(String, String, String)>,
    /// Inner input endpoint -> (instance id, template input) that feeds it.
    pub exposed_inputs: HashMap<String, (String, String)>,
    /// Ids of template instances (for "no such port" messages).
    pub instances: HashSet<String>,
}

struct Scope<'a> {
    nodes: &'a [NodeDef],
    edges: &'a [EdgeDef],
    prefix: String,
    chain: Vec<&'a str>,
    template: Option<&'a str>,
}

/// Expand every template instance of `file`. Problems go to `issues`.
pub(crate) fn expand<'a>(file: &'a GraphFile, issues: &mut Vec<Issue>) -> Flat<'a> {
    let mut templates: HashMap<&str, &TemplateDef> = HashMap::new();
    for (i, t) in file.templates.iter().enumerate() {
        if !valid_id(&t.id) {
            issues.push(Issue::new(
                format!("templates[{i}]"),
                format!("template id \"{}\" must be letters, digits, _ or -", t.id),
            ));
        }
        if templates.insert(t.id.as_str(), t).is_some() {
            issues.push(Issue::new(
                format!("template \"{}\"", t.id),
                "duplicate template id",
            ));
        }
        let mut names = HashSet::new();
        for name in t
            .inputs
            .iter()
            .map(|p| &p.name)
            .chain(t.outputs.iter().map(|p| &p.name))
        {
            if !valid_id(name) || !names.insert(name) {
                issues.push(Issue::new(
                    format!("template \"{}\"", t.id),
                    format!(
                        "port name \"{name}\" must be unique and made of letters, digits, _ or -"
                    ),
                ));
            }
        }
    }
    let mut flat = Flat::default();
    let mut out_alias: HashMap<String, String> = HashMap::new();
    let mut in_alias: HashMap<String, Vec<String>> = HashMap::new();
    let mut work = vec![Scope {
        nodes: &file.nodes,
        edges: &file.edges,
        prefix: String::new(),
        chain: Vec::new(),
        template: None,
    }];
    let mut count = 0usize;
    while let Some(scope) = work.pop() {
        let place = |i: usize| match scope.template {
            None => format!("edges[{i}]"),
            Some(t) => format!(
                "template \"{t}\" edges[{i}] in \"{}\"",
                scope.prefix.trim_end_matches('/')
            ),
        };
        for (i, e) in scope.edges.iter().enumerate() {
            flat.edges.push(FlatEdge {
                from: format!("{}{}", scope.prefix, e.from),
                to: format!("{}{}", scope.prefix, e.to),
                place: place(i),
            });
        }
        for node in scope.nodes {
            count += 1;
            if count > MAX_NODES {
                issues.push(Issue::new(
                    "nodes",
                    format!("the graph has more than {MAX_NODES} nodes after expanding templates"),
                ));
                return flat;
            }
            let full = format!("{}{}", scope.prefix, node.id);
            if node.node_type != TEMPLATE_TYPE {
                flat.nodes.push(FlatNode {
                    id: full,
                    def: node,
                    template: scope.template,
                });
                continue;
            }
            flat.instances.insert(full.clone());
            let Some(t) = instance_template(node, &full, &templates, issues) else {
                continue;
            };
            if scope.chain.contains(&t.id.as_str()) {
                let mut chain = scope.chain.clone();
                chain.push(&t.id);
                issues.push(Issue::at_node(
                    &full,
                    Some("template"),
                    format!(
                        "template \"{}\" contains itself ({})",
                        t.id,
                        chain.join(" > ")
                    ),
                ));
                continue;
            }
            if scope.chain.len() >= MAX_DEPTH {
                issues.push(Issue::at_node(
                    &full,
                    Some("template"),
                    format!("templates nest deeper than {MAX_DEPTH}"),
                ));
                continue;
            }
            let child = format!("{full}/");
            for input in &t.inputs {
                let targets: Vec<String> =
                    input.to.iter().map(|to| format!("{child}{to}")).collect();
                for target in &targets {
                    flat.exposed_inputs
                        .insert(target.clone(), (full.clone(), input.name.clone()));
                }
                in_alias.insert(format!("{full}.{}", input.name), targets);
            }
            for output in &t.outputs {
                let inner = format!("{child}{}", output.from);
                flat.exposed_outputs
                    .push((full.clone(), output.name.clone(), inner.clone()));
                out_alias.insert(format!("{full}.{}", output.name), inner);
            }
            let mut chain = scope.chain.clone();
            chain.push(&t.id);
            work.push(Scope {
                nodes: &t.nodes,
                edges: &t.edges,
                prefix: child,
                chain,
                template: Some(&t.id),
            });
        }
    }
    // Rewire edges through instance ports.
    let raw = std::mem::take(&mut flat.edges);
    for e in raw {
        let Some(from) = resolve_from(&e.from, &out_alias, &flat.instances, &e.place, issues)
        else {
            continue;
        };
        for to in resolve_to(&e.to, &in_alias, &flat.instances, &e.place, issues) {
            flat.edges.push(FlatEdge {
                from: from.clone(),
                to,
                place: e.place.clone(),
            });
        }
    }
    for exposed in &mut flat.exposed_outputs {
        let mut ignore = Vec::new();
        if let Some(r) = resolve_from(&exposed.2, &out_alias, &flat.instances, "", &mut ignore) {
            exposed.2 = r;
        }
    }
    flat
}

/// The template an instance names, or an issue.
fn instance_template<'a>(
    node: &NodeDef,
    full: &str,
    templates: &HashMap<&str, &'a TemplateDef>,
    issues: &mut Vec<Issue>,
) -> Option<&'a TemplateDef> {
    for key in node.params.keys().filter(|k| *k != "template") {
        issues.push(Issue::at_node(
            full,
            Some(key),
            format!("unknown parameter \"{key}\"; a template instance has only \"template\""),
        ));
    }
    match node.params.get("template") {
        Some(Value::String(name)) => match templates.get(name.as_str()) {
            Some(t) => Some(*t),
            None => {
                issues.push(Issue::at_node(
                    full,
                    Some("template"),
                    format!("no template \"{name}\" in this file"),
                ));
                None
            }
        },
        _ => {
            issues.push(Issue::at_node(
                full,
                Some("template"),
                "must name a template of this file",
            ));
            None
        }
    }
}

fn split_port(end: &str) -> Option<(&str, &str)> {
    end.rsplit_once('.')
}

fn resolve_from(
    end: &str,
    alias: &HashMap<String, String>,
    instances: &HashSet<String>,
    place: &str,
    issues: &mut Vec<Issue>,
) -> Option<String> {
    let mut cur = end.to_string();
    for _ in 0..=MAX_DEPTH + 1 {
        if let Some(next) = alias.get(&cur) {
            cur = next.clone();
            continue;
        }
        if let Some((node, port)) = split_port(&cur) {
            if instances.contains(node) {
                issues.push(Issue::at_node(
                    node,
                    Some(port),
                    format!("{place}: the template instance has no output \"{port}\""),
                ));
                return None;
            }
        }
        return Some(cur);
    }
    None
}

fn resolve_to(
    end: &str,
    alias: &HashMap<String, Vec<String>>,
    instances: &HashSet<String>,
    place: &str,
    issues: &mut Vec<Issue>,
) -> Vec<String> {
    let mut out = Vec::new();
    let mut work = vec![(end.to_string(), 0usize)];
    while let Some((cur, depth)) = work.pop() {
        if let Some(next) = alias.get(&cur) {
            if depth <= MAX_DEPTH {
                work.extend(next.iter().map(|n| (n.clone(), depth + 1)));
            }
            continue;
        }
        if let Some((node, port)) = split_port(&cur) {
            if instances.contains(node) {
                issues.push(Issue::at_node(
                    node,
                    Some(port),
                    format!("{place}: the template instance has no input \"{port}\""),
                ));
                continue;
            }
        }
        out.push(cur);
    }
    out
}

/// Node, template and port ids: non-empty, at most 100 ASCII letters, digits, `_` or `-`.
pub(crate) fn valid_id(id: &str) -> bool {
    !id.is_empty()
        && id.len() <= 100
        && id
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
}
