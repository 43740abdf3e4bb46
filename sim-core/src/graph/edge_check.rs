//! The editor's question while a wire is being dragged: would the core accept it? Answered
//! by compiling the graph with the wire added, so the answer is the core's own (type rules,
//! cycles), not a second copy of them.

use super::compile::compile;
use super::format::{EdgeDef, GraphFile};
use crate::character::CharacterDef;
use crate::error::Error;

/// `Ok` when a wire `from` ("node.port") -> `to` would be accepted; otherwise the reason
/// the compiler gives for it (a type mismatch at `to`, or the cycle it closes). Problems the
/// graph has elsewhere do not count against the wire.
pub fn check_edge(
    file: &GraphFile,
    character: &CharacterDef,
    from: &str,
    to: &str,
) -> Result<(), String> {
    let (Some((to_node, to_port)), Some((from_node, _))) =
        (to.split_once('.'), from.split_once('.'))
    else {
        return Err(format!(
            "a wire joins \"node.port\" to \"node.port\", not \"{from}\" to \"{to}\""
        ));
    };
    if from_node == to_node {
        return Err("a node cannot feed itself (cycle)".into());
    }
    let mut with = file.clone();
    // The new wire replaces what fed that input (as the editor does for a single input);
    // removing wires can neither create a type error nor close a cycle.
    with.edges.retain(|e| e.to != to);
    with.edges.push(EdgeDef {
        from: from.to_string(),
        to: to.to_string(),
    });
    let before = issues(file, character);
    match compile(&with, character) {
        Ok(_) => Ok(()),
        Err(Error::Invalid(list)) => {
            let new = list.iter().find(|i| {
                !before.contains(&i.message)
                    && ((i.node.as_deref() == Some(to_node) && i.port.as_deref() == Some(to_port))
                        || i.message.contains("cycle")
                        || i.message.contains(from))
            });
            match new {
                Some(i) => Err(i.message.clone()),
                None => Ok(()),
            }
        }
        Err(e) => Err(e.to_string()),
    }
}

fn issues(file: &GraphFile, character: &CharacterDef) -> Vec<String> {
    match compile(file, character) {
        Err(Error::Invalid(list)) => list.into_iter().map(|i| i.message).collect(),
        _ => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::load;

    fn graph(extra_nodes: &str, extra_edges: &str) -> GraphFile {
        let text = format!(
            r#"{{"format": "mnet-graph/1", "nodes": [
                {{"id": "k", "type": "constant", "params": {{"value": 0.1}}}},
                {{"id": "b", "type": "constant_bool", "params": {{"value": true}}}},
                {{"id": "out", "type": "output", "params": {{"channels": ["joint/left_knee/angle/x"]}}}}{extra_nodes}],
              "edges": [{extra_edges}]}}"#
        );
        load(&text).unwrap()
    }

    #[test]
    fn a_type_mismatch_is_refused_with_the_compilers_reason() {
        let g = graph(r#", {"id": "inv", "type": "invert"}"#, "");
        let h = CharacterDef::humanoid();
        let e = check_edge(&g, &h, "k.out", "inv.in").unwrap_err();
        assert!(e.contains("type mismatch"), "{e}");
        assert!(check_edge(&g, &h, "b.out", "inv.in").is_ok());
        // A bool may feed a scalar input, and anything feeds an output node.
        assert!(check_edge(&g, &h, "b.out", "out.in").is_ok());
    }

    #[test]
    fn a_cycle_is_refused() {
        let g = graph(
            r#", {"id": "g1", "type": "gain"}, {"id": "g2", "type": "gain"}"#,
            r#"{"from": "g1.out", "to": "g2.in"}"#,
        );
        let h = CharacterDef::humanoid();
        let e = check_edge(&g, &h, "g2.out", "g1.in").unwrap_err();
        assert!(e.contains("cycle"), "{e}");
        assert!(check_edge(&g, &h, "g1.out", "g1.in").is_err());
    }

    #[test]
    fn problems_elsewhere_do_not_count_against_the_wire() {
        // "g" has no input yet (missing required input): wiring "k" into "out" is still fine.
        let g = graph(r#", {"id": "g", "type": "gain"}"#, "");
        assert!(check_edge(&g, &CharacterDef::humanoid(), "k.out", "out.in").is_ok());
    }
}
