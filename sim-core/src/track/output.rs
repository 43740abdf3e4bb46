//! The tracked clip as a graph file: the tracking graph with, for each corrected channel, a
//! `samples` node of its corrections (one value per window boundary, linear in between) and
//! an `add` node summing the clip's value (lifted, with the step-height edit) and the
//! correction into the channel's output.

use serde_json::{json, Value};

use super::problem::TrackProblem;

/// The graph file (pretty JSON, a node or edge per line) of `problem` with `corrections`
/// (one row per window boundary, one value per corrected channel).
pub fn graph_json(problem: &TrackProblem, corrections: &[Vec<f32>]) -> String {
    let mut g = problem.base.clone();
    let mut nodes = g["nodes"].as_array().cloned().unwrap_or_default();
    let mut edges = g["edges"].as_array().cloned().unwrap_or_default();
    let duration = problem.correction_duration() as f64;
    // What drives each output now: the clip's node, or the step-height edit's sum.
    let source = |edges: &[Value], output: &str| {
        let to = format!("{output}.in");
        edges
            .iter()
            .find(|e| e["to"] == to.as_str())
            .and_then(|e| e["from"].as_str())
            .map(|f| f.trim_end_matches(".out").to_string())
    };
    let lifted = problem
        .corrected
        .iter()
        .any(|c| source(&edges, &c.output).is_some_and(|s| s != c.node));
    // Columns: the clip's samples (x 40), the corrections, the lifted values (with the
    // step-height edit), the sums, then the import's constants and outputs moved right to
    // make room (the feedback sits beyond them).
    let room = if lifted { 900.0 } else { 600.0 };
    for n in nodes.iter_mut() {
        if let Some(x) = n["position"][0].as_f64().filter(|&x| x >= 640.0) {
            n["position"][0] = Value::from(x + room);
        }
    }
    for (d, c) in problem.corrected.iter().enumerate() {
        let fix = format!("{}_correction", c.node);
        let sum = format!("{}_corrected", c.node);
        // The correction's node sits beside the clip's, the sum between it and the output.
        let at = nodes
            .iter()
            .find(|n| n["id"] == c.node.as_str())
            .and_then(|n| n["position"].as_array().cloned())
            .unwrap_or_default();
        let (x, y) = (
            at.first().and_then(Value::as_f64).unwrap_or(0.0),
            at.get(1).and_then(Value::as_f64).unwrap_or(0.0),
        );
        let values: Vec<f64> = corrections
            .iter()
            .map(|row| (row[d] as f64 * 1e4).round() / 1e4)
            .collect();
        nodes.push(json!({"id": fix, "type": "samples",
            "label": format!("{} correction", c.channel),
            "position": [x + 300.0, y],
            "params": {"duration": duration, "mode": "hold", "values": values}}));
        nodes.push(
            json!({"id": sum, "type": "add", "label": format!("{} tracked", c.channel),
            "position": [x + room, y]}),
        );
        let from = source(&edges, &c.output).unwrap_or_else(|| c.node.clone());
        if from != c.node {
            if let Some(n) = nodes.iter_mut().find(|n| n["id"] == from.as_str()) {
                n["position"] = json!([x + 600.0, y]);
            }
        }
        let into_output = format!("{}.in", c.output);
        edges.retain(|e| e["to"] != into_output.as_str());
        edges.push(json!({"from": format!("{from}.out"), "to": format!("{sum}.in")}));
        edges.push(json!({"from": format!("{fix}.out"), "to": format!("{sum}.in")}));
        edges.push(json!({"from": format!("{sum}.out"), "to": into_output}));
    }
    g["nodes"] = Value::Array(nodes);
    g["edges"] = Value::Array(edges);
    pretty(&g)
}

/// One node or edge per line: the trajectories are long, the file stays readable.
fn pretty(g: &Value) -> String {
    let lines = |key: &str| {
        g[key]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|v| format!("    {v}"))
                    .collect::<Vec<_>>()
                    .join(",\n")
            })
            .unwrap_or_default()
    };
    let mut head = serde_json::Map::new();
    if let Some(o) = g.as_object() {
        for (k, v) in o {
            if k != "nodes" && k != "edges" {
                head.insert(k.clone(), v.clone());
            }
        }
    }
    let head: Vec<String> = head
        .iter()
        .map(|(k, v)| format!("  {}: {}", json!(k), v))
        .collect();
    format!(
        "{{\n{},\n  \"nodes\": [\n{}\n  ],\n  \"edges\": [\n{}\n  ]\n}}\n",
        head.join(",\n"),
        lines("nodes"),
        lines("edges")
    )
}
