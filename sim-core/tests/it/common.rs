//! Helpers shared by the integration tests (each test file includes this with `mod common;`).

use serde_json::Value;

/// The graph with its `swing_offset` spline's middle point set to `v` metres: the one value
/// a designer edits in the step-height networks (Figure 10).
pub fn with_swing_offset(graph: &str, v: f64) -> String {
    let mut g: Value = serde_json::from_str(graph).unwrap();
    let node = g["nodes"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|n| n["id"] == "swing_offset")
        .expect("the graph has a swing_offset spline");
    node["params"]["points"][1]["v"] = v.into();
    g.to_string()
}
