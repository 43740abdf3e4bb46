//! `mnet catalog --json`: the node catalog, as the editor reads it.

use serde_json::{json, Value};

use crate::character::CharacterDef;
use crate::graph;

/// The catalog (node types with ports, params and docs; channel patterns and prefixes),
/// plus the concrete channel names and joints of the built-in humanoid and the formats
/// this build reads.
pub fn catalog_json() -> Value {
    let mut v =
        serde_json::to_value(graph::catalog()).unwrap_or_else(|e| json!({"error": e.to_string()}));
    let humanoid = CharacterDef::humanoid();
    v["readable_formats"] = json!(graph::readable_formats());
    v["humanoid"] = json!({
        "joints": humanoid.joints.iter().map(|j| json!({"name": j.name, "kind": j.kind, "axes": j.kind.free_axes().iter().map(|a| ["x", "y", "z"][*a]).collect::<Vec<_>>()})).collect::<Vec<_>>(),
        "feet": humanoid.feet,
        "channels": graph::channel_names(&humanoid),
    });
    v
}

#[cfg(test)]
mod tests {
    #[test]
    fn catalog_lists_every_node_with_docs() {
        let v = super::catalog_json();
        let nodes = v["nodes"].as_array().unwrap();
        for t in [
            "constant",
            "output",
            "spline",
            "samples",
            "step",
            "add",
            "multiply",
            "modulation",
            "switch",
            "gain",
            "negate",
            "invert",
            "mirror",
            "clamp",
            "com_position",
            "com_velocity",
            "total_torque",
            "foot_contact",
            "clock",
            "template",
        ] {
            let n = nodes
                .iter()
                .find(|n| n["type"] == t)
                .unwrap_or_else(|| panic!("{t}"));
            assert!(!n["doc"].as_str().unwrap().is_empty());
        }
        assert!(v["channels"].as_array().unwrap().len() > 10);
        assert!(v["humanoid"]["channels"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c == "joint/left_knee/angle/x"));
    }
}
