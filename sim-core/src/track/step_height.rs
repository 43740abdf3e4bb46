//! The paper's step-height edit (section 9, Figure 10) on a tracked clip: one swing-shape
//! curve, stretched over every swing of each foot by a modulation node on that foot's swing
//! steps (the clip's contacts), times the graph input `step_height` (m), flexes the swing
//! leg's hip and knee. A clip tracked at several step heights (one search per height, their
//! corrections blended by the input) keeps its balance at each of them, so the designer's
//! slider works on the simulated clip, not only on its playback.

use serde_json::{json, Value};

/// The input's name.
pub const INPUT: &str = "step_height";
/// Most step heights one tracking run takes (each is a search of its own).
pub const MAX_HEIGHTS: usize = 4;
/// Largest step height (m): the swing hip then flexes a further 0.4 rad, the knee 0.8.
pub const MAX_HEIGHT: f32 = 0.2;
/// Shortest swing lifted (s). The clip's contacts also show the foot up for a tenth of a
/// second where it skims or pivots (the CMU clip has three such, of 0.08 to 0.13 s); a knee
/// flexed by the whole lift in half of that kicks the body instead of raising a step.
pub const MIN_SWING_S: f32 = 0.2;
/// Least forward travel of the foot over a step (m), in the clip's playback. A walk's swing
/// at 1 m/s travels about 0.6 m; the CMU clip's walking swings 1.1 to 1.4 m.
pub const MIN_STEP_M: f32 = 0.3;
/// Hip and knee flexion per metre of step height (rad/m; hip flexion is negative x). At 5 cm
/// a walking swing of the CMU clip peaks 2 to 6 cm higher in simulation (docs/mocap.md).
const HIP_PER_M: f64 = -2.0;
const KNEE_PER_M: f64 = 4.0;

fn round(v: f32) -> f64 {
    ((v as f64) * 1e4).round() / 1e4
}

/// The step heights checked: 1 to [`MAX_HEIGHTS`] distinct values of 0 to [`MAX_HEIGHT`] m.
pub fn check(heights: &[f32]) -> Result<(), String> {
    if heights.len() > MAX_HEIGHTS {
        return Err(format!(
            "at most {MAX_HEIGHTS} values (each one is a search of its own), found {}",
            heights.len()
        ));
    }
    for (i, &h) in heights.iter().enumerate() {
        if !(h.is_finite() && (0.0..=MAX_HEIGHT).contains(&h)) {
            return Err(format!("each must be 0 to {MAX_HEIGHT} m, found {h}"));
        }
        if heights[..i].contains(&h) {
            return Err(format!("{h} is given twice"));
        }
    }
    Ok(())
}

/// The channels the edit lifts, per side: `(clip node id, rad per metre)`.
fn lifted(side: &str) -> [(String, f64); 2] {
    [
        (format!("{side}_hip_x"), HIP_PER_M),
        (format!("{side}_knee_x"), KNEE_PER_M),
    ]
}

/// The swings the edit lifts, per foot and animation frame: the walk's steps. A step is a
/// swing of at least [`MIN_SWING_S`] (`rate` frames per second) in which the foot travels
/// forward at least [`MIN_STEP_M`], and more than sideways; it is lifted when the other
/// foot's swing just before or just after it is a step too, as in a gait. So side steps,
/// pivots, shuffles and a lone step out of a turn stay as captured: in the CMU clip the
/// three walking swings (left at 4.2 and 5.3 s, right at 4.7 s) are lifted, and not its
/// high side step (0.76 m sideways) nor the step out of its turn at 2.4 s (between two
/// 0.1 s shuffles of the other foot). `down` is the clip's contact per frame and `feet` each
/// foot's place (x, z) per frame in the clip's playback (which walks along +z).
pub fn steps(down: &[Vec<bool>; 2], feet: &[[[f32; 2]; 2]], rate: f32) -> [Vec<bool>; 2] {
    let shortest = ((MIN_SWING_S * rate).round() as usize).max(1);
    let place = |f: usize, side: usize| {
        feet.get(f.min(feet.len().saturating_sub(1)))
            .map(|p| p[side])
    };
    // Each foot's swings: (first frame, frame after the last, a step).
    let swings = [0, 1].map(|side| {
        let down = &down[side];
        let mut out = Vec::new();
        let mut k = 0;
        while k < down.len() {
            let from = k;
            while k < down.len() && !down[k] {
                k += 1;
            }
            if k > from {
                let step = match (place(from, side), place(k, side)) {
                    (Some(a), Some(b)) => {
                        let (dx, dz) = (b[0] - a[0], b[1] - a[1]);
                        k - from >= shortest && dz >= MIN_STEP_M && dz > dx.abs()
                    }
                    _ => false,
                };
                out.push((from, k, step));
            }
            k += 1;
        }
        out
    });
    [0, 1].map(|side| {
        let other = &swings[1 - side];
        let mut lifted = vec![false; down[side].len()];
        for &(from, to, step) in &swings[side] {
            let before = other.iter().rev().find(|o| o.0 < from).is_some_and(|o| o.2);
            let after = other.iter().find(|o| o.0 > from).is_some_and(|o| o.2);
            if step && (before || after) {
                lifted[from..to].iter_mut().for_each(|s| *s = true);
            }
        }
        lifted
    })
}

/// Add the edit to `graph` (a clip's tracking graph): the input (its default the first of
/// `heights`, its range theirs), the swing shape, the steps it lifts (see [`steps`]; one
/// value per animation frame at `rate`), and per lifted channel an add node
/// `<channel>_lifted` (the clip's value plus the lift) that now drives the channel's output.
/// A channel the clip does not drive is left alone.
pub fn add(graph: &mut Value, heights: &[f32], steps: &[Vec<bool>; 2], rate: f32) {
    let mut nodes = graph["nodes"].as_array().cloned().unwrap_or_default();
    let mut edges = graph["edges"].as_array().cloned().unwrap_or_default();
    let duration = graph["nodes"]
        .as_array()
        .and_then(|a| a.iter().find(|n| n["id"] == "stance"))
        .and_then(|n| n["params"]["duration"].as_f64())
        .unwrap_or(1.0);
    // A block below the clip's trajectories (x 40 and 340 stay put when the tracked graph
    // makes room for its corrections).
    let bottom = nodes
        .iter()
        .filter_map(|n| n["position"][1].as_f64())
        .fold(0.0f64, f64::max);
    let mut rows = [bottom + 180.0; 2];
    let mut node = |nodes: &mut Vec<Value>, col: usize, v: Value| {
        let mut v = v;
        v["position"] = json!([40.0 + 300.0 * col as f64, rows[col]]);
        rows[col] += 90.0;
        nodes.push(v);
    };
    let (lo, hi) = heights
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &h| {
            (a.min(h), b.max(h))
        });
    node(
        &mut nodes,
        0,
        json!({"id": INPUT, "type": "input", "label": "Step height (m)",
            "params": {"name": INPUT, "min": round(lo), "max": round(hi),
                       "default": round(heights[0])}}),
    );
    node(
        &mut nodes,
        0,
        json!({"id": "swing_shape", "type": "spline", "label": "Swing lift over one swing (0 to 1)",
            "params": {"duration": 1.0, "mode": "hold", "points": [
                {"t": 0.0, "v": 0.0, "in": 0.0, "out": 0.0},
                {"t": 0.5, "v": 1.0, "in": 0.0, "out": 0.0},
                {"t": 1.0, "v": 0.0, "in": 0.0, "out": 0.0}]}}),
    );
    let has = |nodes: &[Value], id: &str| nodes.iter().any(|n| n["id"] == id);
    for (k, side) in ["left", "right"].into_iter().enumerate() {
        let swing = &steps[k];
        let mut points = Vec::new();
        for (f, &v) in swing.iter().enumerate() {
            if f == 0 || v != swing[f - 1] {
                points.push(json!({"t": round(f as f32 / rate), "v": v as u8}));
            }
        }
        let steps = format!("{side}_swing");
        node(
            &mut nodes,
            0,
            json!({"id": steps, "type": "step",
                "label": format!("{side} foot's walking steps (lifted)"),
                "params": {"duration": duration, "mode": "hold", "points": points}}),
        );
        let shape = format!("{side}_swing_lift");
        node(
            &mut nodes,
            1,
            json!({"id": shape, "type": "modulation", "label": format!("{side} swing lift")}),
        );
        edges.push(json!({"from": format!("{steps}.out"), "to": format!("{shape}.step")}));
        edges.push(json!({"from": "swing_shape.out", "to": format!("{shape}.high")}));
        let lift = format!("{side}_step_height");
        node(
            &mut nodes,
            1,
            json!({"id": lift, "type": "multiply", "label": format!("{side} step height (m)")}),
        );
        edges.push(json!({"from": format!("{shape}.out"), "to": format!("{lift}.in")}));
        edges.push(json!({"from": format!("{INPUT}.out"), "to": format!("{lift}.in")}));
        for (clip, per_m) in lifted(side) {
            if !has(&nodes, &clip) {
                continue;
            }
            let gain = format!("{clip}_lift");
            node(
                &mut nodes,
                1,
                json!({"id": gain, "type": "gain", "label": format!("{clip} lift (rad per m)"),
                    "params": {"gain": per_m}}),
            );
            edges.push(json!({"from": format!("{lift}.out"), "to": format!("{gain}.in")}));
            // Placed beside its clip node by the tracked graph's layout.
            let sum = format!("{clip}_lifted");
            nodes.push(
                json!({"id": sum, "type": "add", "label": format!("{clip} lifted"),
                "position": [0.0, 0.0]}),
            );
            let into_output = format!("{clip}_out.in");
            edges.retain(|e| e["to"] != into_output.as_str());
            edges.push(json!({"from": format!("{clip}.out"), "to": format!("{sum}.in")}));
            edges.push(json!({"from": format!("{gain}.out"), "to": format!("{sum}.in")}));
            edges.push(json!({"from": format!("{sum}.out"), "to": into_output}));
        }
    }
    graph["nodes"] = Value::Array(nodes);
    graph["edges"] = Value::Array(edges);
}
