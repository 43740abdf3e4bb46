//! Balance feedback on how far a pushed character is from the tracked graph's own motion
//! (its path), added once the corrections are found.
//!
//! The clip feedback ([`super::feedback`]) compares the state with the clip's, and the
//! search found corrections with it as it is: along the tracked motion it is not zero, so
//! raising its gains afterwards makes the unpushed character fall (x1.2 already did on the
//! CMU clip). This feedback compares the state with the tracked motion itself, the COM from
//! the stance foot `d` and its velocity `v` recorded frame by frame from a replay of the
//! graph (one record per step height, blended as the corrections are). Unpushed it is
//! exactly zero at every frame, so the graph moves bit for bit as the search rolled it out;
//! pushed, it adds, in the sagittal plane:
//! - on the swing hip, the clip feedback's own gains again (so twice them on what the push
//!   changed);
//! - on the stance ankles (both in double support): `1 (d - d_path) + 0.2 (v - v_path)` rad
//!   on the ankle's x offset, an ankle strategy for when no foot swings.
//!
//! On the CMU clip (8 directions x 3 times, 0.2 s pushes) the weakest push of
//! graphs/step-height-simulated.json at 0 m went from 90 to 130 N, and the plain track's
//! stayed 80 N (from the left) while its other sides gained up to 300 N (docs/mocap.md).
//! Swing-hip terms alone (both planes) left the first at 90 N (a push from the front-left
//! in double support). Coronal terms did not raise the weakest: the clip gains again on the
//! swing hip took the plain track's left to 70 N, and ankle gains of either sign gave 70 to
//! 90 N with other sides weaker, so there are none.
//!
//! The recorded values are read back with `samples` nodes in `nearest` interpolation: each
//! frame's sensors read at that frame's time exactly (linear reading is off by rounding in
//! the time, and the tracked motion is so sensitive that 1e-7 m grew to a fall).

use serde_json::{json, Value};

use super::feedback::{edge, Column, SAGITTAL};
use super::problem::TrackProblem;
use super::step_height::INPUT;
use crate::error::Error;
use crate::sim::Simulation;

/// Sagittal stance-ankle gains: rad per m of COM off the path, rad per m/s.
const ANKLE: (f32, f32) = (1.0, 0.2);

/// The plane (the feedback nodes' name), its sensor axis and the clip gains.
const PLANES: [(&str, usize, (f32, f32)); 1] = [("sagittal", 2, SAGITTAL)];

/// `d` and `v` per plane of [`PLANES`], as the graph reads them before each frame.
type Record = Vec<[[f32; 2]; 1]>;

/// Add the path feedback to `graph`, the tracked graph (its corrections in place, blended
/// by `heights`: (step height, pass) lowest first, empty for one variant).
pub fn add(
    problem: &TrackProblem,
    graph: &mut Value,
    heights: &[(f32, usize)],
) -> Result<(), Error> {
    let file = crate::graph::load(&graph.to_string())?;
    let records: Vec<Record> = match heights {
        [] => vec![record(problem, &file, None)?],
        _ => heights
            .iter()
            .map(|&(h, _)| record(problem, &file, Some(h)))
            .collect::<Result<_, _>>()?,
    };
    let mut nodes = graph["nodes"].as_array().cloned().unwrap_or_default();
    let mut edges = graph["edges"].as_array().cloned().unwrap_or_default();
    let bottom = nodes
        .iter()
        .filter_map(|n| n["position"][1].as_f64())
        .fold(0.0f64, f64::max);
    // Left to right into the clip feedback's nodes: the recorded path (and its blends) ends
    // just left of the column after `fb_com`'s, where the deviation from it is taken, so
    // every wire runs rightwards (the hip gains feed `fb_<plane>`, four columns after it).
    let fb_x = nodes
        .iter()
        .find(|n| n["id"] == "fb_com")
        .and_then(|n| n["position"][0].as_f64())
        .unwrap_or(1900.0);
    let c = heights.len().max(1) as f64;
    let mut column = Column::at(fb_x - 340.0 * (c - 1.0), bottom + 300.0);
    let mut node = |nodes: &mut Vec<Value>, id: &str, ty: &str, label: &str, params: Value, col| {
        column.node(nodes, id, ty, label, params, col)
    };
    let dt = 1.0 / problem.anim_hz as f64;
    // The pose at time 0 is set from the graph read at rest, before any frame: off there.
    node(
        &mut nodes,
        "path_from_first_frame",
        "samples",
        "0 at time 0, then 1",
        json!({"duration": 2.0 * dt, "mode": "hold", "interpolation": "nearest",
               "values": [0.0, 1.0]}),
        c,
    );
    node(
        &mut nodes,
        "path_ankle",
        "add",
        "sagittal ankle feedback off the path (rad)",
        json!({}),
        c + 3.0,
    );
    for (p, (plane, _, gains)) in PLANES.iter().enumerate() {
        for (w, (what, port, gain)) in [("d", "fb_com", gains.0), ("v", "fb_vel", gains.1)]
            .into_iter()
            .enumerate()
        {
            let base = format!("path_{plane}_{what}");
            let label = match what {
                "d" => format!("Tracked COM from the stance foot, {plane} (m)"),
                _ => format!("Tracked COM velocity, {plane} (m/s)"),
            };
            let duration = (records[0].len().max(2) - 1) as f64 * dt;
            let samples = |r: &Record| -> Value {
                json!({"duration": duration, "mode": "hold", "interpolation": "nearest",
                       "values": r.iter().map(|f| f[p][w] as f64).collect::<Vec<_>>()})
            };
            let path = match heights {
                [] => {
                    node(
                        &mut nodes,
                        &base,
                        "samples",
                        &label,
                        samples(&records[0]),
                        0.0,
                    );
                    base.clone()
                }
                _ => {
                    let mut last = String::new();
                    for (k, &(h, _)) in heights.iter().enumerate() {
                        let id = format!("{base}_{k}");
                        node(
                            &mut nodes,
                            &id,
                            "samples",
                            &format!("{label} at {h} m"),
                            samples(&records[k]),
                            0.0,
                        );
                        if k > 0 {
                            let mix = format!("{base}_to_{k}");
                            node(
                                &mut nodes,
                                &mix,
                                "mix",
                                &format!("blended up to {h} m"),
                                json!({}),
                                k as f64,
                            );
                            edge(&mut edges, &format!("{last}.out"), &format!("{mix}.a"));
                            edge(&mut edges, &format!("{id}.out"), &format!("{mix}.b"));
                            edge(
                                &mut edges,
                                &format!("{INPUT}_weight_{k}.out"),
                                &format!("{mix}.t"),
                            );
                            last = mix;
                        } else {
                            last = id;
                        }
                    }
                    last
                }
            };
            let dev = format!("{base}_deviation");
            node(
                &mut nodes,
                &dev,
                "subtract",
                &format!("{plane} {what} off the path"),
                json!({}),
                c,
            );
            edge(&mut edges, &format!("{port}.{plane}"), &format!("{dev}.a"));
            edge(&mut edges, &format!("{path}.out"), &format!("{dev}.b"));
            let on = format!("{base}_on");
            node(&mut nodes, &on, "multiply", "", json!({}), c + 1.0);
            edge(&mut edges, &format!("{dev}.out"), &format!("{on}.in"));
            edge(&mut edges, "path_from_first_frame.out", &format!("{on}.in"));
            let hip = format!("{base}_hip_gain");
            node(
                &mut nodes,
                &hip,
                "gain",
                &format!("c{what} {plane}, off the path"),
                json!({"gain": gain}),
                c + 2.0,
            );
            edge(&mut edges, &format!("{on}.out"), &format!("{hip}.in"));
            edge(&mut edges, &format!("{hip}.out"), &format!("fb_{plane}.in"));
            let ankle = format!("{base}_ankle_gain");
            let g = if what == "d" { ANKLE.0 } else { ANKLE.1 };
            node(
                &mut nodes,
                &ankle,
                "gain",
                &format!("ankle c{what}, off the path"),
                json!({"gain": g}),
                c + 2.0,
            );
            edge(&mut edges, &format!("{on}.out"), &format!("{ankle}.in"));
            edge(&mut edges, &format!("{ankle}.out"), "path_ankle.in");
        }
    }
    // On a stance ankle: the stance foot's, and both in double support.
    for (side, stance) in [("left", "stance.out"), ("right", "fb_right_stance.out")] {
        let both = format!("path_ankle_{side}_double_support");
        node(&mut nodes, &both, "switch", "", json!({}), c + 4.0);
        edge(&mut edges, "double_support.out", &format!("{both}.step"));
        edge(&mut edges, "path_ankle.out", &format!("{both}.high"));
        edge(&mut edges, "fb_zero.out", &format!("{both}.low"));
        let sw = format!("path_ankle_{side}");
        node(
            &mut nodes,
            &sw,
            "switch",
            &format!("on the {side} ankle in stance"),
            json!({}),
            c + 5.0,
        );
        edge(&mut edges, stance, &format!("{sw}.step"));
        edge(&mut edges, "path_ankle.out", &format!("{sw}.high"));
        edge(&mut edges, &format!("{both}.out"), &format!("{sw}.low"));
        let out = format!("path_ankle_{side}_out");
        node(
            &mut nodes,
            &out,
            "output",
            "",
            json!({"channels": [format!("joint/{side}_ankle/offset/x")]}),
            c + 6.0,
        );
        edge(&mut edges, &format!("{sw}.out"), &format!("{out}.in"));
    }
    graph["nodes"] = Value::Array(nodes);
    graph["edges"] = Value::Array(edges);
    Ok(())
}

/// The graph replayed over the clip's frames (at step height `h`, if given): `d` and `v` of
/// each plane before each frame, as the feedback nodes read them. A fall does not end it
/// (the replay goes on the same way past one); a step that fails does, its last values
/// held.
fn record(
    problem: &TrackProblem,
    file: &crate::graph::GraphFile,
    h: Option<f32>,
) -> Result<Record, Error> {
    let mut sim = Simulation::from_graph(file, problem.def.clone())?;
    if let Some(h) = h {
        sim.set_input(INPUT, h)?;
    }
    let mut out: Record = Vec::with_capacity(problem.frames);
    let mut going = true;
    for _ in 0..problem.frames {
        let s = sim.sensors();
        let now =
            PLANES.map(|(_, axis, _)| [s.com_from_stance_local[axis], s.com_velocity_local[axis]]);
        out.push(match (going, out.last()) {
            (false, Some(&last)) => last,
            _ => now,
        });
        if going && sim.step_frame().is_err() {
            going = false;
        }
    }
    Ok(out)
}
