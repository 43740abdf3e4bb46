//! The gait period of a graph: the duration of the step function that drives its `stance`
//! channel. Tools that spread trials over a cycle (the push test's phases) read it here, so
//! they need not know how a graph is wired.

use std::collections::{HashSet, VecDeque};

use serde::Serialize;

use super::format::GraphFile;
use super::template;

/// The step function found upstream of the stance channel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StancePeriod {
    /// Its duration (s): one full gait cycle.
    pub seconds: f32,
    /// Its node id (`instance/inner` inside templates).
    pub node: String,
}

/// The catalog default of a step node's `duration`.
const DEFAULT_DURATION: f64 = 1.0;

/// The period of the stance step function: the nearest `step` node upstream of an output
/// that drives `stance` (with any `-`/`~` prefixes). `None` when nothing drives the stance
/// or no step function feeds it. Works on unvalidated files (it only reads the wiring).
pub fn stance_period(file: &GraphFile) -> Option<StancePeriod> {
    let mut ignored = Vec::new();
    let flat = template::expand(file, &mut ignored);
    let is_stance = |c: &serde_json::Value| {
        c.as_str()
            .is_some_and(|s| s.trim_start_matches(['-', '~']) == "stance")
    };
    let mut queue: VecDeque<&str> = flat
        .nodes
        .iter()
        .filter(|n| n.def.node_type == "output")
        .filter(|n| {
            n.def
                .params
                .get("channels")
                .and_then(|c| c.as_array())
                .is_some_and(|cs| cs.iter().any(is_stance))
        })
        .map(|n| n.id.as_str())
        .collect();
    let mut seen: HashSet<&str> = queue.iter().copied().collect();
    // Breadth first, in file order: the nearest step function wins.
    while let Some(id) = queue.pop_front() {
        if let Some(n) = flat
            .nodes
            .iter()
            .find(|n| n.id == id && n.def.node_type == "step")
        {
            let d = n.def.params.get("duration").and_then(|v| v.as_f64());
            return Some(StancePeriod {
                seconds: d.unwrap_or(DEFAULT_DURATION) as f32,
                node: n.id.clone(),
            });
        }
        for e in &flat.edges {
            let (Some((to, _)), Some((from, _))) = (e.to.rsplit_once('.'), e.from.rsplit_once('.'))
            else {
                continue;
            };
            if to == id && seen.insert(from) {
                queue.push_back(from);
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::load;

    fn graph(nodes: &str, edges: &str) -> GraphFile {
        load(&format!(
            r#"{{"format":"mnet-graph/1","nodes":[{nodes}],"edges":[{edges}]}}"#
        ))
        .unwrap()
    }

    #[test]
    fn finds_the_step_through_other_nodes() {
        let g = graph(
            r#"{"id":"gait","type":"step","params":{"duration":0.7}},
               {"id":"other","type":"step","params":{"duration":3}},
               {"id":"not","type":"invert"},
               {"id":"o","type":"output","params":{"channels":["~stance"]}}"#,
            r#"{"from":"gait.out","to":"not.in"},{"from":"not.out","to":"o.in"}"#,
        );
        assert_eq!(
            stance_period(&g),
            Some(StancePeriod {
                seconds: 0.7,
                node: "gait".into()
            })
        );
    }

    #[test]
    fn none_without_a_stance_step() {
        let g = graph(
            r#"{"id":"s","type":"step","params":{"duration":0.7}},
               {"id":"o","type":"output","params":{"channels":["double_support"]}}"#,
            r#"{"from":"s.out","to":"o.in"}"#,
        );
        assert_eq!(stance_period(&g), None);
        let g = graph(
            r#"{"id":"k","type":"constant_bool"},
               {"id":"o","type":"output","params":{"channels":["stance"]}}"#,
            r#"{"from":"k.out","to":"o.in"}"#,
        );
        assert_eq!(stance_period(&g), None);
    }

    #[test]
    fn default_duration_and_templates() {
        let text = r#"{"format":"mnet-graph/1",
          "templates":[{"id":"gait","outputs":[{"name":"stance","from":"s.out"}],
                        "nodes":[{"id":"s","type":"step"}]}],
          "nodes":[{"id":"g","type":"template","params":{"template":"gait"}},
                   {"id":"o","type":"output","params":{"channels":["stance"]}}],
          "edges":[{"from":"g.stance","to":"o.in"}]}"#;
        let p = stance_period(&load(text).unwrap()).unwrap();
        assert_eq!((p.seconds, p.node.as_str()), (1.0, "g/s"));
    }
}
