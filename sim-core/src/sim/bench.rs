//! The benchmark `mnet bench` runs: native steps per second of the standing character at
//! 1200 Hz, and the cost of evaluating a graph. Native only (it times with
//! `std::time::Instant`).

use serde::Serialize;
use serde_json::json;

use super::Simulation;

/// The standing graph the benchmark runs (the same file as `graphs/stand.json`).
pub const STAND_GRAPH: &str = include_str!("../../../graphs/stand.json");

/// What [`bench`] measured: `mnet bench --json` prints it.
#[derive(Debug, Clone, Serialize)]
pub struct BenchReport {
    /// Always `"stand"`.
    pub benchmark: &'static str,
    pub physics_hz: f32,
    pub runs: usize,
    pub sim_seconds_per_run: f32,
    /// The median of the runs.
    pub steps_per_second: f64,
    pub steps_per_second_runs: Vec<f64>,
    /// Sim seconds per wall second at the median.
    pub real_time_factor: f64,
    pub graph_eval: GraphEvalTimes,
}

/// Microseconds per animation frame of graph evaluation, next to the physics of one frame.
#[derive(Debug, Clone, Serialize)]
pub struct GraphEvalTimes {
    pub stand_us_per_frame: f64,
    pub synthetic_200_nodes_us_per_frame: f64,
    pub physics_us_per_frame: f64,
}

/// Time the standing graph: `runs` times, warm up 1 s, then time `seconds` of sim time.
/// The caller keeps `seconds` and `runs` sensible (the CLI takes 0.1 to 600 s, 1 to 50
/// runs); `runs` of 0 counts as 1.
pub fn bench(seconds: f32, runs: usize) -> BenchReport {
    let runs = runs.max(1);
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
    BenchReport {
        benchmark: "stand",
        physics_hz,
        runs,
        sim_seconds_per_run: seconds,
        steps_per_second: median,
        steps_per_second_runs: rates,
        real_time_factor: median / physics_hz as f64,
        graph_eval: GraphEvalTimes {
            stand_us_per_frame: graph_eval_us(STAND_GRAPH),
            synthetic_200_nodes_us_per_frame: graph_eval_us(&synthetic_graph(200)),
            physics_us_per_frame: frame_physics_us,
        },
    }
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
