//! `mnet run`: simulate a graph for some seconds (with pushes) and report what happened.

use serde::Serialize;
use serde_json::{json, Value};

use super::args::Args;
use super::usage_error;
use crate::error::Error;
use crate::physics::Push;
use crate::sim::motion::{MotionSummary, MotionTracker};
use crate::sim::record::Recorder;
use crate::sim::Simulation;

/// The summary `mnet run --json` prints.
#[derive(Debug, Clone, Serialize)]
pub struct RunReport {
    pub sim_seconds: f32,
    pub fell: bool,
    pub fall_time: Option<f32>,
    pub com_start: [f32; 3],
    pub com_end: [f32; 3],
    pub distance_m: f32,
    pub pelvis_height_start: f32,
    pub pelvis_height_end: f32,
    pub pelvis_height_min: f32,
    pub pelvis_height_max: f32,
    pub mean_total_torque: f32,
    pub steps: u64,
    pub frames: u64,
    pub wall_seconds: f64,
    pub steps_per_second: f64,
    /// Flight, jump distance and height, bad contact, balance at the end.
    #[serde(flatten)]
    pub motion: MotionSummary,
}

/// Simulate `sim` for `seconds` of sim time with `pushes` scheduled.
pub fn simulate(sim: &mut Simulation, seconds: f32, pushes: &[Push]) -> Result<RunReport, Error> {
    simulate_recorded(sim, seconds, pushes, None)
}

/// [`simulate`], capturing every frame into `recorder` when given.
pub fn simulate_recorded(
    sim: &mut Simulation,
    seconds: f32,
    pushes: &[Push],
    mut recorder: Option<&mut Recorder>,
) -> Result<RunReport, Error> {
    for p in pushes {
        sim.push(p.clone())?;
    }
    let com_start = sim.sensors().com;
    let h0 = sim.sensors().root_height;
    let (mut hmin, mut hmax) = (h0, h0);
    let frames = (seconds * sim.settings().anim_hz).round().max(0.0) as u64;
    let mut motion = MotionTracker::new(sim);
    let t0 = std::time::Instant::now();
    if let Some(r) = recorder.as_deref_mut() {
        r.capture(sim);
    }
    for _ in 0..frames {
        sim.step_frame()?;
        motion.observe(sim);
        if let Some(r) = recorder.as_deref_mut() {
            r.capture(sim);
        }
        let h = sim.sensors().root_height;
        hmin = hmin.min(h);
        hmax = hmax.max(h);
    }
    let wall = t0.elapsed().as_secs_f64();
    let com_end = sim.sensors().com;
    let dx = com_end[0] - com_start[0];
    let dz = com_end[2] - com_start[2];
    Ok(RunReport {
        sim_seconds: sim.time(),
        fell: sim.fall_time().is_some(),
        fall_time: sim.fall_time(),
        com_start,
        com_end,
        distance_m: (dx * dx + dz * dz).sqrt(),
        pelvis_height_start: h0,
        pelvis_height_end: sim.sensors().root_height,
        pelvis_height_min: hmin,
        pelvis_height_max: hmax,
        mean_total_torque: sim.mean_total_torque(),
        steps: sim.steps(),
        frames: sim.frames(),
        wall_seconds: wall,
        steps_per_second: if wall > 0.0 {
            sim.steps() as f64 / wall
        } else {
            0.0
        },
        motion: motion.finish(sim),
    })
}

/// The `run` command.
pub fn run(argv: &[String]) -> (i32, Value) {
    let a = match Args::parse(
        argv,
        &["--json", "--kinematic", "--simulate"],
        &["--seconds", "--push", "--record", "--watch"],
    ) {
        Ok(a) => a,
        Err(e) => return usage_error(&e),
    };
    let Some(path) = a.positional.first() else {
        return usage_error("run needs a graph file");
    };
    let seconds = match a.number("--seconds") {
        Ok(s) => s.unwrap_or(10.0) as f32,
        Err(e) => return usage_error(&e),
    };
    if !(0.0..=3600.0).contains(&seconds) {
        return usage_error("--seconds must be between 0 and 3600");
    }
    let mut pushes = Vec::new();
    for spec in a.all("--push") {
        match Push::parse(spec) {
            Ok(p) => pushes.push(p),
            Err(e) => return (1, error_json(path, &e)),
        }
    }
    let text = match super::read::read_text(path, crate::graph::limits::MAX_FILE_BYTES) {
        Ok(t) => t,
        Err(e) => return e,
    };
    let mut sim = match Simulation::from_graph_json(&text) {
        Ok(s) => s,
        Err(e @ Error::Parse(_)) => return (2, error_json(path, &e)),
        Err(e) => return (1, error_json(path, &e)),
    };
    // Overrides of the graph's own `kinematic` setting.
    if a.flag("--kinematic") || a.flag("--simulate") {
        sim.set_kinematic(a.flag("--kinematic"));
    }
    let record_path = a.all("--record").last().cloned();
    let mut recorder = match &record_path {
        Some(_) => match Recorder::new(&sim, a.all("--watch")) {
            Ok(r) => Some(r),
            Err(e) => return (1, error_json(path, &e)),
        },
        None => None,
    };
    let report = match simulate_recorded(&mut sim, seconds, &pushes, recorder.as_mut()) {
        Ok(r) => r,
        Err(e) => return (1, error_json(path, &e)),
    };
    if let (Some(out), Some(rec)) = (record_path, recorder) {
        let text = serde_json::to_string(&rec.finish()).expect("serializable");
        if let Err(e) = std::fs::write(&out, text) {
            return (
                2,
                json!({ "error": format!("{out}: cannot write the recording: {e}") }),
            );
        }
    }
    (0, serde_json::to_value(report).expect("serializable"))
}

/// An error as JSON: the message and, for validation errors, every issue with its place.
pub fn error_json(path: &str, e: &Error) -> Value {
    match e {
        Error::Invalid(issues) => {
            json!({ "file": path, "error": e.to_string(), "kind": e.kind(), "errors": issues })
        }
        _ => json!({ "file": path, "error": e.to_string(), "kind": e.kind() }),
    }
}
