//! Compile a file's `sequence`: each controller's template as a graph of its own (the file's
//! settings, templates and character), the transitions resolved to controller indices and
//! boolean ports, the inputs of all controllers merged into the document's.

use serde_json::{Map, Value};

use super::format::SequenceDef;
use super::{Condition, Controller, Sequence, Transition, MAX_BLEND_SECONDS};
use crate::character::CharacterDef;
use crate::error::{Error, Issue};
use crate::graph::format::{GraphFile, NodeDef};
use crate::graph::nodes::input::InputDef;
use crate::graph::nodes::TEMPLATE_TYPE;
use crate::graph::plan::{Plan, WatchedPort};
use crate::graph::types::PortType;
use crate::input::num;

/// The compiled sequence of `file` (whose top-level graph compiled to `top`) and the
/// document's inputs: the top-level graph's first, then each controller's new names.
pub fn compile(
    file: &GraphFile,
    def: &SequenceDef,
    character: &CharacterDef,
    top: &Plan,
) -> Result<(Sequence, Vec<InputDef>), Error> {
    check_counts(def)?;
    check_size(file, def)?;
    let mut issues = Vec::new();
    let mut inputs: Vec<InputDef> = top.inputs().to_vec();
    let mut controllers = Vec::new();
    for (i, c) in def.controllers.iter().enumerate() {
        let place = format!("sequence.controllers[{i}] (\"{}\")", c.name.escape_debug());
        if def.controllers[..i].iter().any(|o| o.name == c.name) {
            issues.push(Issue::new(&place, "another controller has this name"));
            continue;
        }
        if c.name.is_empty() || c.name == "*" || c.name.chars().count() > 100 {
            issues.push(Issue::new(
                &place,
                "a name must be 1 to 100 characters and not \"*\"",
            ));
            continue;
        }
        let Some(template) = file.templates.iter().find(|t| t.id == c.template) else {
            let ids: Vec<&str> = file.templates.iter().map(|t| t.id.as_str()).collect();
            issues.push(Issue::new(
                format!("{place}.template"),
                format!(
                    "no template \"{}\" in the file (its templates: {})",
                    c.template.escape_debug(),
                    if ids.is_empty() {
                        "none".into()
                    } else {
                        ids.join(", ")
                    }
                ),
            ));
            continue;
        };
        let sub = GraphFile {
            format: file.format.clone(),
            name: c.name.clone(),
            description: String::new(),
            settings: file.settings.clone(),
            nodes: template.nodes.clone(),
            edges: template.edges.clone(),
            character: None,
            world: None,
            templates: file.templates.clone(),
            sampling: None,
            editor: None,
            sequence: None,
        };
        let plan = match crate::graph::compile(&sub, character) {
            Ok(p) => p,
            Err(Error::Invalid(found)) => {
                issues.extend(found.into_iter().map(|f| within(&place, &c.template, f)));
                continue;
            }
            Err(Error::TooLarge(f)) => return Err(Error::TooLarge(within(&place, &c.template, f))),
            Err(e) => return Err(e),
        };
        let mut map = Vec::new();
        for d in plan.inputs() {
            match inputs.iter().position(|o| o.name == d.name) {
                Some(k) if inputs[k] == *d => map.push(k),
                Some(k) => issues.push(Issue::new(
                    format!("{place}: input \"{}\"", d.name),
                    format!(
                        "has range {} to {} and default {} here but {} to {} and default {} elsewhere in the document; one name, one range",
                        num(d.min), num(d.max), num(d.default),
                        num(inputs[k].min), num(inputs[k].max), num(inputs[k].default)
                    ),
                )),
                None => {
                    map.push(inputs.len());
                    inputs.push(d.clone());
                }
            }
        }
        controllers.push(Controller {
            name: c.name.clone(),
            plan,
            inputs: map,
        });
    }
    if !issues.is_empty() {
        return Err(Error::Invalid(issues));
    }
    let index = |name: &str| controllers.iter().position(|c| c.name == name);
    let names: Vec<String> = controllers
        .iter()
        .map(|c| format!("\"{}\"", c.name))
        .collect();
    let unknown = |place: String, name: &str, or: &str| {
        Issue::new(
            place,
            format!(
                "no controller \"{}\" (the controllers: {}{or})",
                name.escape_debug(),
                names.join(", ")
            ),
        )
    };
    let start = index(&def.start);
    if start.is_none() {
        issues.push(unknown("sequence.start".into(), &def.start, ""));
    }
    let mut transitions = Vec::new();
    for (i, t) in def.transitions.iter().enumerate() {
        let place = format!("sequence.transitions[{i}]");
        let from = if t.from == "*" {
            Some(None)
        } else {
            index(&t.from).map(Some)
        };
        let to = index(&t.to);
        if from.is_none() {
            issues.push(unknown(
                format!("{place}.from"),
                &t.from,
                ", or \"*\" for any",
            ));
        }
        if to.is_none() {
            issues.push(unknown(format!("{place}.to"), &t.to, ""));
        }
        if from == Some(to) {
            issues.push(Issue::new(
                &place,
                "a transition must go to another controller",
            ));
        }
        if !(t.blend.is_finite() && (0.0..=MAX_BLEND_SECONDS).contains(&t.blend)) {
            issues.push(Issue::new(
                format!("{place}.blend"),
                format!(
                    "must be from 0 to {} s, found {}",
                    num(MAX_BLEND_SECONDS),
                    num(t.blend)
                ),
            ));
        }
        let (Some(from), Some(to)) = (from, to) else {
            continue;
        };
        let own = from.map(|f| &controllers[f]);
        match condition(&t.when, own.map(|c| &c.plan), top) {
            Ok(when) => transitions.push(Transition {
                from,
                to,
                when,
                blend: t.blend,
            }),
            Err(message) => issues.push(Issue::new(format!("{place}.when"), message)),
        }
    }
    match start {
        Some(start) if issues.is_empty() => Ok((
            Sequence {
                controllers,
                transitions,
                start,
            },
            inputs,
        )),
        _ => Err(Error::Invalid(issues)),
    }
}

/// Counts checked on the parsed file before anything is compiled from it (a file made in
/// code, as the sampler's, has not been through [`super::check_limits`]).
fn check_counts(def: &SequenceDef) -> Result<(), Error> {
    if def.controllers.is_empty() {
        return Err(Error::invalid(
            "sequence.controllers",
            "a sequence needs at least one controller",
        ));
    }
    super::within_limits("controllers", def.controllers.len())?;
    super::within_limits("transitions", def.transitions.len())
}

/// The whole document within the graph limits, counted as if every controller were one
/// instance in the top-level graph (the controllers' plans are all held at once).
fn check_size(file: &GraphFile, def: &SequenceDef) -> Result<(), Error> {
    let instances: Vec<NodeDef> = def
        .controllers
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let mut params = Map::new();
            params.insert("template".into(), Value::String(c.template.clone()));
            NodeDef {
                id: format!("controller-{i}"),
                node_type: TEMPLATE_TYPE.into(),
                params,
                position: None,
                label: None,
            }
        })
        .collect();
    crate::graph::size::check_with(file, &instances)
}

/// A transition's boolean: `node.port` (or `node`: its `out`) of the `from` controller's
/// graph, else of the top-level graph. With `from` `*`, only the top-level graph.
fn condition(when: &str, own: Option<&Plan>, top: &Plan) -> Result<Condition, String> {
    let (node, port) = when.rsplit_once('.').unwrap_or((when, "out"));
    let check = |p: &WatchedPort| match p.port_type {
        PortType::Bool => Ok(p.clone()),
        t => Err(format!(
            "\"{}\" is a {} output; a transition needs a boolean (threshold, and, or, ...)",
            when.escape_debug(),
            t.name()
        )),
    };
    if let Some(p) = own.and_then(|plan| plan.port(node, port)) {
        return check(p).map(Condition::Controller);
    }
    if let Some(p) = top.port(node, port) {
        return check(p).map(Condition::Top);
    }
    Err(format!(
        "no output \"{}\" {}",
        when.escape_debug(),
        if own.is_some() {
            "in the from controller's template or the top-level graph"
        } else {
            "in the top-level graph (a transition from \"*\" reads the top-level graph)"
        }
    ))
}

/// An issue of a controller's template, placed in the document.
fn within(place: &str, template: &str, f: Issue) -> Issue {
    Issue {
        place: format!("{place}: {}", f.place),
        node: f.node.map(|n| format!("{template}/{n}")),
        ..f
    }
}
