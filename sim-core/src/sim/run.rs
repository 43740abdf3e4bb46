//! A run: simulate for some seconds (with pushes) and report what happened, the summary
//! `mnet run --json` prints. Natively it also times itself with `std::time::Instant`; that
//! panics on `wasm32-unknown-unknown`, so the browser's runs ([`simulate_untimed`]) report
//! no wall-clock figures.

use serde::Serialize;

use super::motion::{MotionSummary, MotionTracker};
use super::record::Recorder;
use super::Simulation;
use crate::error::Error;
use crate::input::num;
use crate::physics::Push;

/// The longest run (sim seconds), as `mnet run --seconds` allows.
pub const MAX_RUN_SECONDS: f32 = 3600.0;

/// What a run did: the centre of mass and pelvis height at the start and end, the fall,
/// the effort, the step counts and the native speed.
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
    /// Wall-clock time of the run; absent where there is no clock (the browser's core).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wall_seconds: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps_per_second: Option<f64>,
    /// Flight, jump distance and height, bad contact, balance at the end.
    #[serde(flatten)]
    pub motion: MotionSummary,
    /// When the graph runs controllers in sequence: each start, the first at time 0.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub controllers: Vec<ControllerStart>,
}

/// A controller of a sequence starting.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ControllerStart {
    /// Controller time of its first frame (s).
    pub time: f32,
    pub name: String,
}

/// Simulate `sim` for `seconds` of sim time with `pushes` scheduled.
#[cfg(not(target_arch = "wasm32"))]
pub fn simulate(sim: &mut Simulation, seconds: f32, pushes: &[Push]) -> Result<RunReport, Error> {
    simulate_recorded(sim, seconds, pushes, None)
}

/// [`simulate`], capturing every frame into `recorder` when given.
#[cfg(not(target_arch = "wasm32"))]
pub fn simulate_recorded(
    sim: &mut Simulation,
    seconds: f32,
    pushes: &[Push],
    recorder: Option<&mut Recorder>,
) -> Result<RunReport, Error> {
    run_frames(
        sim,
        seconds,
        pushes,
        recorder,
        Some(std::time::Instant::now),
    )
}

/// [`simulate`] without the wall-clock figures (the same motion, the same report less
/// `wall_seconds` and `steps_per_second`): what the browser's core can run.
pub fn simulate_untimed(
    sim: &mut Simulation,
    seconds: f32,
    pushes: &[Push],
) -> Result<RunReport, Error> {
    run_frames(sim, seconds, pushes, None, None)
}

fn run_frames(
    sim: &mut Simulation,
    seconds: f32,
    pushes: &[Push],
    mut recorder: Option<&mut Recorder>,
    clock: Option<fn() -> std::time::Instant>,
) -> Result<RunReport, Error> {
    if !(seconds.is_finite() && (0.0..=MAX_RUN_SECONDS).contains(&seconds)) {
        return Err(Error::invalid(
            "seconds",
            format!(
                "must be from 0 to {} s, found {}",
                num(MAX_RUN_SECONDS),
                num(seconds)
            ),
        ));
    }
    for p in pushes {
        sim.push(p.clone())?;
    }
    let com_start = sim.sensors().com;
    let h0 = sim.sensors().root_height;
    let (mut hmin, mut hmax) = (h0, h0);
    let frames = (seconds * sim.settings().anim_hz).round().max(0.0) as u64;
    let mut motion = MotionTracker::new(sim);
    let t0 = clock.map(|now| now());
    if let Some(r) = recorder.as_deref_mut() {
        r.capture(sim);
    }
    let mut controllers: Vec<ControllerStart> = Vec::new();
    for _ in 0..frames {
        sim.step_frame()?;
        if let Some(a) = sim.active_controller() {
            if controllers.last().is_none_or(|c| c.name != a.name) {
                controllers.push(ControllerStart {
                    time: ((sim.frames() - 1) as f64 / sim.settings().anim_hz as f64) as f32,
                    name: a.name,
                });
            }
        }
        motion.observe(sim);
        if let Some(r) = recorder.as_deref_mut() {
            r.capture(sim);
        }
        let h = sim.sensors().root_height;
        hmin = hmin.min(h);
        hmax = hmax.max(h);
    }
    let wall = t0.map(|t| t.elapsed().as_secs_f64());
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
        steps_per_second: wall.map(|w| if w > 0.0 { sim.steps() as f64 / w } else { 0.0 }),
        motion: motion.finish(sim),
        controllers,
    })
}
