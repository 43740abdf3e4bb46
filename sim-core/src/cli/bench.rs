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
    let seconds = a
        .number("--seconds")
        .ok()
        .flatten()
        .unwrap_or(10.0)
        .clamp(0.1, 600.0) as f32;
    let runs = a
        .number("--runs")
        .ok()
        .flatten()
        .unwrap_or(5.0)
        .clamp(1.0, 50.0) as usize;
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
        }),
    )
}
