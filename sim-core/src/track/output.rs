//! The tracked clip as a graph file: the tracking graph with, for each corrected channel, a
//! `samples` node of its corrections (one value per window boundary, linear in between) and
//! an `add` node summing the clip's value (lifted, with the step-height edit) and the
//! correction into the channel's output.
//!
//! Tracked at several step heights, a channel has one `samples` node per height, blended by
//! the `step_height` input (`mix` nodes, linear between neighbouring heights): at each
//! height tracked the graph gives that pass's corrections exactly, so it replays as the
//! pass was searched.

use serde_json::{json, Value};

use super::problem::TrackProblem;
use super::step_height::INPUT;
use crate::error::Error;

/// The graph file (pretty JSON, a node or edge per line) of `problem` with `corrections`:
/// per variant (pass), one row per window boundary, one value per corrected channel.
/// The balance feedback on the tracked motion ([`super::path_feedback`]) comes last: it is
/// recorded from a replay of the rest. Errors only when that replay cannot be built.
pub fn graph_json(problem: &TrackProblem, corrections: &[Vec<Vec<f32>>]) -> Result<String, Error> {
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
    let heights = blended_heights(problem, corrections.len());
    let n = heights.len().max(1);
    // Columns: the clip's samples (x 40), the corrections (one per height), their blends,
    // the lifted values (with the step-height edit), the sums, then the import's constants
    // and outputs moved right to make room (the feedback sits beyond them).
    let blend_at = 300.0 * (n + 1) as f64;
    let lifted_at = blend_at + 300.0 * (n - 1) as f64;
    let room = lifted_at + if lifted { 300.0 } else { 0.0 };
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
        let values = |pass: &[Vec<f32>]| -> Vec<f64> {
            pass.iter()
                .map(|row| (row[d] as f64 * 1e4).round() / 1e4)
                .collect()
        };
        let fix = match heights.as_slice() {
            [] => {
                nodes.push(json!({"id": fix, "type": "samples",
                    "label": format!("{} correction", c.channel),
                    "position": [x + 300.0, y],
                    "params": {"duration": duration, "mode": "hold",
                               "values": values(&corrections[0])}}));
                fix
            }
            _ => {
                // One per height, lowest first, then a chain of blends from the lowest up.
                let mut last = String::new();
                for (k, &(h, pass)) in heights.iter().enumerate() {
                    let id = format!("{fix}_{k}");
                    nodes.push(json!({"id": id, "type": "samples",
                        "label": format!("{} correction at step height {h} m", c.channel),
                        "position": [x + 300.0 * (k + 1) as f64, y],
                        "params": {"duration": duration, "mode": "hold",
                                   "values": values(&corrections[pass])}}));
                    if k == 0 {
                        last = id;
                        continue;
                    }
                    let mix = format!("{fix}_to_{k}");
                    nodes.push(json!({"id": mix, "type": "mix",
                        "label": format!("{} correction, blended up to {h} m", c.channel),
                        "position": [x + blend_at + 300.0 * (k - 1) as f64, y]}));
                    edges.push(json!({"from": format!("{last}.out"), "to": format!("{mix}.a")}));
                    edges.push(json!({"from": format!("{id}.out"), "to": format!("{mix}.b")}));
                    edges.push(json!({"from": format!("{INPUT}_weight_{k}.out"),
                                      "to": format!("{mix}.t")}));
                    last = mix;
                }
                last
            }
        };
        nodes.push(
            json!({"id": sum, "type": "add", "label": format!("{} tracked", c.channel),
            "position": [x + room, y]}),
        );
        let from = source(&edges, &c.output).unwrap_or_else(|| c.node.clone());
        if from != c.node {
            if let Some(n) = nodes.iter_mut().find(|n| n["id"] == from.as_str()) {
                n["position"] = json!([x + lifted_at, y]);
            }
        }
        let into_output = format!("{}.in", c.output);
        edges.retain(|e| e["to"] != into_output.as_str());
        edges.push(json!({"from": format!("{from}.out"), "to": format!("{sum}.in")}));
        edges.push(json!({"from": format!("{fix}.out"), "to": format!("{sum}.in")}));
        edges.push(json!({"from": format!("{sum}.out"), "to": into_output}));
    }
    add_weights(&mut nodes, &mut edges, &heights);
    g["nodes"] = Value::Array(nodes);
    g["edges"] = Value::Array(edges);
    super::path_feedback::add(problem, &mut g, &heights)?;
    Ok(pretty(&g))
}

/// The step heights to blend between, lowest first, each with its pass: empty unless the
/// problem has several variants with a step height and a correction set for each.
fn blended_heights(problem: &TrackProblem, passes: usize) -> Vec<(f32, usize)> {
    let mut heights: Vec<(f32, usize)> = problem
        .variants
        .iter()
        .enumerate()
        .filter_map(|(k, v)| v.step_height.map(|h| (h, k)))
        .filter(|&(_, k)| k < passes)
        .collect();
    if heights.len() < 2 {
        return Vec::new();
    }
    heights.sort_by(|a, b| a.0.total_cmp(&b.0));
    heights
}

/// Per blend `k` (from height `k - 1` to height `k`), the weight `step_height_weight_<k>`:
/// `clamp(gain * step_height + offset, 0, 1)`, exactly 0 at the lower height and 1 at the
/// upper one (so each height gives its own pass's corrections), linear in between.
fn add_weights(nodes: &mut Vec<Value>, edges: &mut Vec<Value>, heights: &[(f32, usize)]) {
    let bottom = nodes
        .iter()
        .filter_map(|n| n["position"][1].as_f64())
        .fold(0.0f64, f64::max);
    for k in 1..heights.len() {
        let (lo, hi) = (heights[k - 1].0, heights[k].0);
        let (gain, offset) = exact_ramp(lo, hi);
        let y = bottom + 180.0 + 90.0 * (k - 1) as f64;
        let ramp = format!("{INPUT}_ramp_{k}");
        let weight = format!("{INPUT}_weight_{k}");
        nodes.push(json!({"id": ramp, "type": "gain",
            "label": format!("step height from {lo} to {hi} m, as 0 to 1"),
            "position": [40.0, y], "params": {"gain": gain as f64, "offset": offset as f64}}));
        nodes.push(json!({"id": weight, "type": "clamp",
            "label": format!("blend to the {hi} m corrections"),
            "position": [340.0, y], "params": {"min": 0.0, "max": 1.0}}));
        edges.push(json!({"from": format!("{INPUT}.out"), "to": format!("{ramp}.in")}));
        edges.push(json!({"from": format!("{ramp}.out"), "to": format!("{weight}.in")}));
    }
}

/// `(gain, offset)` with `gain * lo + offset` at most 0 and `gain * hi + offset` at least 1
/// in f32 (as the gain node computes it), so that the clamped weight is exactly 0 and 1
/// there: 1 / (hi - lo) and -lo / (hi - lo), nudged up by a rounding where needed.
pub fn exact_ramp(lo: f32, hi: f32) -> (f32, f32) {
    let up = |x: f32| {
        f32::from_bits(if x >= 0.0 {
            x.to_bits() + 1
        } else {
            x.to_bits() - 1
        })
    };
    let mut gain = 1.0 / (hi - lo);
    loop {
        // + 0 turns -0 (at lo = 0) into 0, which the file writes plainly.
        let offset = -(gain * lo) + 0.0;
        if gain * hi + offset >= 1.0 {
            return (gain, offset);
        }
        gain = up(gain);
    }
}

/// One node or edge per line: the trajectories are long, the file stays readable.
pub fn pretty(g: &Value) -> String {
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

#[cfg(test)]
mod tests {
    use super::exact_ramp;

    #[test]
    fn the_blend_weight_is_exactly_0_and_1_at_the_heights_it_joins() {
        let weight = |g: f32, o: f32, h: f32| (g * h + o).clamp(0.0, 1.0);
        for (lo, hi) in [
            (0.0, 0.05),
            (0.05, 0.1),
            (0.0, 0.1),
            (0.03, 0.07),
            (0.1, 0.2),
        ] {
            let (g, o) = exact_ramp(lo, hi);
            // As the graph file writes them and reads them back.
            let (g, o) = ((g as f64).to_string(), (o as f64).to_string());
            let (g, o): (f32, f32) = (g.parse().unwrap(), o.parse().unwrap());
            assert_eq!(weight(g, o, lo), 0.0, "{lo}..{hi}");
            assert_eq!(weight(g, o, hi), 1.0, "{lo}..{hi}");
            let mid = weight(g, o, 0.5 * (lo + hi));
            assert!((mid - 0.5).abs() < 1e-5, "{lo}..{hi}: {mid}");
        }
    }
}
