//! `mnet bench`: native steps per second of the standing character at 1200 Hz.

use serde_json::{json, Value};

use super::args::Args;
use super::usage_error;
use crate::sim::Simulation;

/// The standing graph the benchmark runs (the same file as `graphs/stand.json`).
pub const STAND_GRAPH: &str = include_str!("../../../graphs/stand.json");

/// The `bench` command: warm up 1 s, then time `--seconds` (default 10) of sim time, 5 runs.
pub fn bench(argv: &[String]) -> (i32, Value) {
    let a = match Args::parse(argv, &["--json"], &["--seconds", "--runs"]) {
        Ok(a) => a,
        Err(e) => return usage_error(&e),
    };
    // Out of range is an error, not silently clamped.
    let ranged = |name: &str, default: f64, lo: f64, hi: f64| match a.number(name)? {
        None => Ok(default),
        Some(x) if (lo..=hi).contains(&x) => Ok(x),
        Some(x) => Err(format!(
            "{name} must be from {lo} to {hi}, found {}",
            crate::input::num(x)
        )),
    };
    let (seconds, runs) = match (
        ranged("--seconds", 10.0, 0.1, 600.0),
        ranged("--runs", 5.0, 1.0, 50.0),
    ) {
        (Ok(s), Ok(r)) if r.fract() == 0.0 => (s as f32, r as usize),
        (Ok(_), Ok(r)) => return usage_error(&format!("--runs must be a whole number, found {r}")),
        (Err(e), _) | (_, Err(e)) => return usage_error(&e),
    };
    let mut rates = Vec::with_capacity(runs);
    let mut physics_hz = 0.0;
    for _ in 0..runs {
        let mut sim = Simulation::from_graph_json(STAND_GRAPH).expect("built-in stand graph");
        physics_hz = sim.settings().physics.hz;
        for _ in 0..60 {
            sim.step_frame().expect("stand does not blow up");
        }
        let frames = (seconds * sim.settings().anim_hz) as u64;
        let s0 = sim.steps();
        let t0 = std::time::Instant::now();
        for _ in 0..frames {
            sim.step_frame().expect("stand does not blow up");
        }
        rates.push((sim.steps() - s0) as f64 / t0.elapsed().as_secs_f64());
    }
    rates.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    let median = rates[rates.len() / 2];
    let frame_physics_us = 1e6 / median * (physics_hz as f64 / 60.0);
    let graph_eval = json!({
        "stand_us_per_frame": graph_eval_us(STAND_GRAPH),
        "synthetic_200_nodes_us_per_frame": graph_eval_us(&synthetic_graph(200)),
        "physics_us_per_frame": frame_physics_us,
    });
    (
        0,
        json!({
            "benchmark": "stand",
            "physics_hz": physics_hz,
            "runs": runs,
            "sim_seconds_per_run": seconds,
            "steps_per_second": median,
            "steps_per_second_runs": rates,
            "real_time_factor": median / physics_hz as f64,
            "graph_eval": graph_eval,
        }),
    )
}

/// Microseconds per evaluation of a graph's plan (median of 5 batches of 2000 frames).
pub fn graph_eval_us(text: &str) -> f64 {
    let def = crate::character::CharacterDef::humanoid();
    let file = crate::graph::load(text).expect("benchmark graph loads");
    let plan = crate::graph::compile(&file, &def).expect("benchmark graph compiles");
    let mut state = plan.new_state();
    let sensors = crate::physics::Sensors {
        feet: vec![Default::default(); def.feet.len()],
        ..Default::default()
    };
    let rest = crate::control::ControlTargets::rest(def.joints.len());
    let mut targets = rest.clone();
    let mut batches = Vec::new();
    let mut frame = 0u64;
    for _ in 0..5 {
        let t0 = std::time::Instant::now();
        for _ in 0..2000 {
            targets.clone_from(&rest);
            plan.evaluate(&mut state, frame as f32 / 60.0, &sensors, &mut targets);
            frame += 1;
        }
        batches.push(t0.elapsed().as_secs_f64() * 1e6 / 2000.0);
    }
    batches.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    batches[2]
}

/// A graph of `n` nodes: a looping spline feeding a chain of gain and add nodes (each also
/// reading a COM feedback input) that ends in joint-angle outputs.
pub fn synthetic_graph(n: usize) -> String {
    let mut nodes = vec![
        json!({"id": "curve", "type": "spline", "params": {"duration": 1.0, "mode": "loop",
            "points": [{"t": 0.0, "v": 0.0}, {"t": 0.5, "v": 0.3}, {"t": 1.0, "v": 0.0}]}}),
        json!({"id": "com", "type": "com_velocity"}),
        json!({"id": "out", "type": "output", "params": {"channels": ["joint/left_knee/angle/x"]}}),
    ];
    let mut edges = Vec::new();
    let mut prev = "curve.out".to_string();
    let mut i = 0;
    while nodes.len() < n {
        let id = format!("n{i}");
        if i % 2 == 0 {
            nodes.push(json!({"id": id, "type": "gain", "params": {"gain": 0.999, "offset": 0.0}}));
            edges.push(json!({"from": prev, "to": format!("{id}.in")}));
        } else {
            nodes.push(json!({"id": id, "type": "add"}));
            edges.push(json!({"from": prev, "to": format!("{id}.in")}));
            edges.push(json!({"from": "com.sagittal", "to": format!("{id}.in")}));
        }
        prev = format!("{id}.out");
        i += 1;
    }
    edges.push(json!({"from": prev, "to": "out.in"}));
    json!({"format": "mnet-graph/1", "name": "synthetic", "nodes": nodes, "edges": edges})
        .to_string()
}
