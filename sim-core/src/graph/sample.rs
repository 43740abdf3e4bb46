//! The curve editor's question: what does this trajectory node look like? Its values over a
//! span of controller time, its keys with their tangents resolved and, for a step function,
//! its exact intervals. Read through the same params and curves the compiler builds, so the
//! editor draws exactly what the simulation plays (it never evaluates a curve itself).

use serde_json::{json, Value};

use super::catalog::spec_of;
use super::format::GraphFile;
use super::nodes::specs;
use super::nodes::trajectory::{shape, Shape};
use super::params::Params;
use crate::anim::{StepFunction, Trajectory};

/// Most samples one request may ask for.
pub const MAX_SAMPLES: usize = 10_000;
/// Most step intervals listed (a very short step function over a long span).
const MAX_INTERVALS: usize = 10_000;

/// Sample the top-level trajectory node `node_id` (`spline`, `samples` or `step`) at `n`
/// evenly spaced controller times from `t0` to `t1` (its loop mode applies). JSON:
/// `{"node", "type", "duration", "mode", "times", "values"}` plus `"knots"`
/// (`[{t, v, in, out, step}]`, tangents resolved) for a spline and `"intervals"`
/// (`[{value, start, end}]`, cut to the span) for a step function. An error names what is
/// wrong: the node, its type, or its params (the compiler's message).
pub fn sample_trajectory(
    file: &GraphFile,
    node_id: &str,
    t0: f32,
    t1: f32,
    n: usize,
) -> Result<Value, String> {
    if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
        return Err(format!(
            "the span must be two finite times with t1 > t0, found {t0} .. {t1}"
        ));
    }
    if !(2..=MAX_SAMPLES).contains(&n) {
        return Err(format!("ask for 2 to {MAX_SAMPLES} samples, not {n}"));
    }
    let node = file
        .nodes
        .iter()
        .find(|x| x.id == node_id)
        .ok_or_else(|| format!("no node \"{node_id}\" in the graph"))?;
    let all = specs();
    let spec = spec_of(&all, &node.node_type)
        .map(|i| &all[i])
        .ok_or_else(|| {
            format!(
                "node \"{node_id}\": unknown node type \"{}\"",
                node.node_type
            )
        })?;
    let mut p = Params::new(node_id, &node.params, spec);
    let made = shape(&node.node_type, &mut p).ok_or_else(|| {
        format!(
            "node \"{node_id}\" is a \"{}\", not a trajectory (spline, samples or step)",
            node.node_type
        )
    })?;
    let mode = p.choice("mode").to_string();
    if let Some(issue) = p.issues.first() {
        return Err(issue.to_string());
    }
    let shape = made.map_err(|e| format!("node \"{node_id}\" param \"points\": {e}"))?;
    let times: Vec<f32> = (0..n)
        .map(|k| t0 + (t1 - t0) * k as f32 / (n - 1) as f32)
        .collect();
    let mut out = json!({
        "node": node_id,
        "type": node.node_type,
        "duration": shape.duration(),
        "mode": mode,
    });
    match &shape {
        Shape::Curve(c) => {
            let values: Vec<f32> = times.iter().map(|&t| c.at_time(t)).collect();
            out["values"] = json!(values);
            if let Trajectory::Hermite(s) = c {
                out["knots"] = json!(s.knots());
            }
        }
        Shape::Step(s) => {
            let values: Vec<f32> = times
                .iter()
                .map(|&t| {
                    if s.interval_at_time(t).value {
                        1.0
                    } else {
                        0.0
                    }
                })
                .collect();
            out["values"] = json!(values);
            out["intervals"] = Value::Array(intervals(s, t0, t1));
        }
    }
    out["times"] = json!(times);
    Ok(out)
}

/// The steps of `s` covering `[t0, t1]` in controller time, each cut to the span.
fn intervals(s: &StepFunction, t0: f32, t1: f32) -> Vec<Value> {
    let mut out = Vec::new();
    let mut t = t0.max(0.0);
    while out.len() < MAX_INTERVALS {
        let i = s.interval_at_time(t);
        out.push(json!({"value": i.value, "start": i.start.max(t0), "end": i.end.min(t1)}));
        if !(i.end < t1) {
            break;
        }
        // the next step starts at this one's end (step values are right-continuous)
        t = if i.end > t { i.end } else { t + 1e-4 };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::load;

    fn file(node: &str) -> GraphFile {
        load(&format!(
            r#"{{"format": "mnet-graph/1", "nodes": [{node}]}}"#
        ))
        .unwrap()
    }

    #[test]
    fn a_spline_samples_like_the_compiled_curve_with_resolved_tangents() {
        let f = file(
            r#"{"id": "s", "type": "spline", "params": {"duration": 1, "mode": "loop",
                "points": [{"t": 0, "v": 0, "tangent": "linear"}, {"t": 0.5, "v": 1, "tangent": "linear"}]}}"#,
        );
        let v = sample_trajectory(&f, "s", 0.0, 2.0, 9).unwrap();
        let values: Vec<f64> = serde_json::from_value(v["values"].clone()).unwrap();
        // a triangle wave: 0 at 0, 1 at 0.5, 0 at 1, ...
        let want = [0.0, 0.5, 1.0, 0.5, 0.0, 0.5, 1.0, 0.5, 0.0];
        for (a, b) in values.iter().zip(want) {
            assert!((a - b).abs() < 1e-5, "{values:?}");
        }
        assert_eq!(v["knots"][0]["out"], 2.0);
        assert_eq!(v["knots"][1]["in"], 2.0);
        assert_eq!(v["mode"], "loop");
        assert_eq!(v["duration"], 1.0);
    }

    #[test]
    fn a_step_function_lists_its_exact_intervals() {
        let f = file(
            r#"{"id": "g", "type": "step", "params": {"duration": 0.6, "points": [{"t": 0, "v": 1}, {"t": 0.3, "v": 0}]}}"#,
        );
        let v = sample_trajectory(&f, "g", 0.0, 1.2, 5).unwrap();
        let iv = v["intervals"].as_array().unwrap();
        assert_eq!(iv.len(), 4, "{iv:?}");
        assert_eq!(iv[0]["value"], true);
        assert!((iv[1]["start"].as_f64().unwrap() - 0.3).abs() < 1e-6);
        assert!((iv[3]["end"].as_f64().unwrap() - 1.2).abs() < 1e-6);
    }

    #[test]
    fn errors_name_the_node_or_its_params() {
        let f = file(r#"{"id": "k", "type": "constant"}"#);
        assert!(sample_trajectory(&f, "k", 0.0, 1.0, 4)
            .unwrap_err()
            .contains("not a trajectory"));
        assert!(sample_trajectory(&f, "nope", 0.0, 1.0, 4)
            .unwrap_err()
            .contains("no node \"nope\""));
        assert!(sample_trajectory(&f, "k", 1.0, 0.0, 4).is_err());
        assert!(sample_trajectory(&f, "k", 0.0, 1.0, 1).is_err());
        let bad = file(
            r#"{"id": "s", "type": "spline", "params": {"points": [{"t": 0.5, "v": 0}, {"t": 0.2, "v": 1}]}}"#,
        );
        let e = sample_trajectory(&bad, "s", 0.0, 1.0, 4).unwrap_err();
        assert!(e.contains("\"s\"") && e.contains("points"), "{e}");
    }
}
