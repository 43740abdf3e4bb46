//! The expanded size of a graph (nodes, edges, trajectory points), computed from the file
//! alone before [`super::template::expand`] allocates anything: nested templates whose
//! inputs fan out multiply, so a 2 KB file can describe billions of edges. Saturating
//! arithmetic over each (template, nesting level) once, memoized.
//!
//! Exact for the expansion when templates do not contain themselves; with a cycle (an error
//! the expansion reports) the count follows the cycle to the depth limit, an overestimate.

use std::collections::HashMap;

use serde_json::Value;

use super::format::{EdgeDef, GraphFile, NodeDef, TemplateDef};
use super::limits::{MAX_DEPTH, MAX_EDGES, MAX_NODES, MAX_TOTAL_POINTS};
use super::nodes::TEMPLATE_TYPE;
use crate::error::{Error, Issue};

#[derive(Clone, Copy, Default)]
struct Size {
    nodes: u64,
    edges: u64,
    points: u64,
}

impl Size {
    fn add(self, o: Size) -> Size {
        Size {
            nodes: self.nodes.saturating_add(o.nodes),
            edges: self.edges.saturating_add(o.edges),
            points: self.points.saturating_add(o.points),
        }
    }
}

struct Counter<'a> {
    templates: HashMap<&'a str, &'a TemplateDef>,
    /// Per scope (the address of its node list): node id -> node.
    ids: HashMap<usize, HashMap<&'a str, &'a NodeDef>>,
    sizes: HashMap<(&'a str, usize), Size>,
    fans: HashMap<(&'a str, &'a str, usize), u64>,
}

/// Trajectory points a node holds (the length of its points or values list).
fn points(node: &NodeDef) -> u64 {
    let key = match node.node_type.as_str() {
        "spline" | "step" => "points",
        "samples" => "values",
        _ => return 0,
    };
    node.params
        .get(key)
        .and_then(Value::as_array)
        .map_or(0, |a| a.len() as u64)
}

impl<'a> Counter<'a> {
    /// The template `node` instantiates, if it is an instance that expands at `level`.
    fn child(&self, node: &NodeDef, level: usize) -> Option<&'a TemplateDef> {
        if node.node_type != TEMPLATE_TYPE || level >= MAX_DEPTH {
            return None;
        }
        let name = node.params.get("template")?.as_str()?;
        self.templates.get(name).copied()
    }

    /// Expanded edges one edge into `to` (`node.port`) of a scope becomes.
    fn fan(&mut self, nodes: &'a [NodeDef], to: &'a str, level: usize) -> u64 {
        let Some((id, port)) = to.rsplit_once('.') else {
            return 1;
        };
        let scope = self
            .ids
            .entry(nodes.as_ptr() as usize)
            .or_insert_with(|| nodes.iter().map(|n| (n.id.as_str(), n)).collect());
        let node = scope.get(id).copied();
        let child = node.and_then(|n| self.child(n, level));
        match child {
            Some(t) => self.fan_in(t, port, level + 1),
            None => 1,
        }
    }

    /// Expanded edges an edge into input `port` of an instance of `t` (at `level`) becomes.
    fn fan_in(&mut self, t: &'a TemplateDef, port: &'a str, level: usize) -> u64 {
        if let Some(&f) = self.fans.get(&(t.id.as_str(), port, level)) {
            return f;
        }
        let mut f = 0u64;
        for input in t.inputs.iter().filter(|i| i.name == port) {
            for to in &input.to {
                f = f.saturating_add(self.fan(&t.nodes, to, level));
            }
        }
        // An unknown input is an error; it still costs its edge until then.
        let f = f.max(1);
        self.fans.insert((t.id.as_str(), port, level), f);
        f
    }

    /// Size of an instance of `t` whose nodes sit at nesting `level`.
    fn template(&mut self, t: &'a TemplateDef, level: usize) -> Size {
        if let Some(&s) = self.sizes.get(&(t.id.as_str(), level)) {
            return s;
        }
        let aliases: u64 = t.inputs.iter().map(|i| i.to.len() as u64).sum();
        let mut s = self.scope(&t.nodes, &t.edges, level);
        s.edges = s.edges.saturating_add(aliases);
        self.sizes.insert((t.id.as_str(), level), s);
        s
    }

    /// Size of the nodes and edges of one scope at `level`, and of each node's share.
    fn scope(&mut self, nodes: &'a [NodeDef], edges: &'a [EdgeDef], level: usize) -> Size {
        let mut total = Size::default();
        for node in nodes {
            total = total.add(self.node(node, level));
        }
        for e in edges {
            let f = self.fan(nodes, &e.to, level);
            total.edges = total.edges.saturating_add(f);
        }
        total
    }

    fn node(&mut self, node: &'a NodeDef, level: usize) -> Size {
        let own = Size {
            nodes: 1,
            edges: 0,
            points: points(node),
        };
        match self.child(node, level) {
            Some(t) => own.add(self.template(t, level + 1)),
            None => own,
        }
    }
}

/// `Error::TooLarge` when the expanded graph would pass [`MAX_NODES`], [`MAX_EDGES`] or
/// [`MAX_TOTAL_POINTS`], naming the top-level node that contributes most.
pub(crate) fn check(file: &GraphFile) -> Result<(), Error> {
    check_with(file, &[])
}

/// [`check`] of the file with `extra` top-level nodes beside its own (a sequence's
/// controllers, each counted as an instance of its template), without copying the file.
pub(crate) fn check_with(file: &GraphFile, extra: &[NodeDef]) -> Result<(), Error> {
    let mut c = Counter {
        templates: file.templates.iter().map(|t| (t.id.as_str(), t)).collect(),
        ids: HashMap::new(),
        sizes: HashMap::new(),
        fans: HashMap::new(),
    };
    let mut total = c.scope(&file.nodes, &file.edges, 0);
    for node in extra {
        total = total.add(c.node(node, 0));
    }
    let over = [
        (total.nodes, MAX_NODES, "nodes"),
        (total.edges, MAX_EDGES, "edges"),
        (total.points, MAX_TOTAL_POINTS, "trajectory points"),
    ]
    .into_iter()
    .find(|(n, max, _)| *n > *max as u64);
    let Some((n, max, what)) = over else {
        return Ok(());
    };
    // The top-level node whose expansion (with the edges into it) is the largest.
    let mut into: HashMap<&str, u64> = HashMap::new();
    for e in &file.edges {
        let f = c.fan(&file.nodes, &e.to, 0);
        let id = e.to.rsplit_once('.').map_or("", |(id, _)| id);
        let n = into.entry(id).or_default();
        *n = n.saturating_add(f);
    }
    let mut worst: Option<(&NodeDef, u64)> = None;
    for node in file.nodes.iter().chain(extra) {
        let own = c.node(node, 0);
        let s = match what {
            "nodes" => own.nodes,
            "edges" => own
                .edges
                .saturating_add(into.get(node.id.as_str()).copied().unwrap_or(0)),
            _ => own.points,
        };
        if worst.is_none_or(|(_, w)| s > w) {
            worst = Some((node, s));
        }
    }
    let message =
        format!("the graph expands to {n} {what} (limit {max}) after expanding templates");
    let issue = match worst {
        Some((node, s)) if node.node_type == TEMPLATE_TYPE && s > 0 => Issue::at_node(
            &node.id,
            Some("template"),
            format!("{message}; this instance alone makes {s}"),
        ),
        Some((node, s)) if what == "trajectory points" && s > 0 => {
            Issue::at_node(&node.id, None, message)
        }
        _ => Issue::new(if what == "edges" { "edges" } else { "nodes" }, message),
    };
    Err(Error::TooLarge(issue))
}
