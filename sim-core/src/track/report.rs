//! What a tracked graph does when replayed from its file (as `mnet run` replays it): how
//! much of the clip it follows without a fall, and how closely (the pelvis, each joint
//! group, the feet), with the clip's own foot sliding beside the simulation's.

use std::collections::BTreeMap;

use serde::Serialize;

use super::error::{pos, ErrorLayout, GROUPS};
use super::problem::{TrackProblem, Variant};
use crate::error::Error;
use crate::sim::Simulation;

/// The replay's figures (`mnet track --json` adds the search's).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Replay {
    pub clip_seconds: f32,
    /// Seconds of the clip followed before a fall (all of it when `fell` is false).
    pub tracked_seconds: f32,
    pub fell: bool,
    /// Mean joint rotation error over the tracked frames (rad), over all joints and per group.
    pub mean_joint_error_rad: f32,
    pub joint_error_rad: BTreeMap<String, f32>,
    /// Mean and largest horizontal distance of the pelvis from the clip's (m).
    pub mean_root_error_m: f32,
    pub max_root_error_m: f32,
    /// Mean pelvis height difference (m).
    pub mean_root_height_error_m: f32,
    /// Horizontal foot speed while the clip has the foot down (m/s), in the clip's own
    /// playback and in the simulation: a planted foot slides by this much.
    pub foot_slide_clip_m_s: f32,
    pub foot_slide_m_s: f32,
    /// Mean height of a planted foot above the clip's planted foot (m; positive: floating).
    pub foot_float_m: f32,
}

/// Everything `mnet track` reports.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct TrackReport {
    #[serde(flatten)]
    pub replay: Replay,
    pub windows: usize,
    pub windows_tracked: usize,
    pub samples_per_window: usize,
    pub kept_per_window: usize,
    pub rollouts: u64,
    /// Dead ends retried from an earlier window (SAMCON's backtracking).
    pub backtracks: u32,
    /// Simulated seconds of all the rollouts, counting each one's whole window and
    /// look-ahead (a rollout that failed early simulated less: this is an upper bound).
    pub simulated_seconds: f64,
    pub wall_seconds: f64,
    pub simulated_seconds_per_wall_second: f64,
    pub workers: usize,
    pub seed: u64,
    /// Why the search stopped before the clip's end, if it did.
    pub stopped: Option<String>,
    /// With the step-height edit: the replay at each step height tracked (empty without).
    pub step_heights: Vec<StepHeightReplay>,
}

/// The tracked graph replayed at one of the step heights it was tracked at.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct StepHeightReplay {
    pub step_height_m: f32,
    pub tracked_seconds: f32,
    pub fell: bool,
    /// Mean horizontal distance of the pelvis from the clip's playback at this height (m).
    pub mean_root_error_m: f32,
    /// Each step the edit lifts (see [`super::step_height::steps`]) that the replay
    /// reached, in the order they start: how high the swinging foot's body rose.
    pub swing_peaks: Vec<SwingPeak>,
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SwingPeak {
    /// "left" or "right".
    pub foot: String,
    /// When the clip has the foot in the air (s).
    pub from_s: f32,
    pub to_s: f32,
    /// Highest centre of the foot body over the swing (m; a foot standing flat is at its
    /// half height).
    pub peak_m: f32,
}

/// Replay `graph` (a tracked graph's text) from its start over the clip's frames, at its
/// inputs' defaults.
pub fn replay(problem: &TrackProblem, graph: &str) -> Result<Replay, Error> {
    let mut sim = Simulation::from_graph(&crate::graph::load(graph)?, problem.def.clone())?;
    Ok(measure(problem, &problem.variants[0], &mut sim)?.0)
}

/// Replay `graph` at each step height the problem tracks (none without the edit).
pub fn replay_step_heights(
    problem: &TrackProblem,
    graph: &str,
) -> Result<Vec<StepHeightReplay>, Error> {
    let file = crate::graph::load(graph)?;
    let mut out = Vec::new();
    for v in &problem.variants {
        let Some(h) = v.step_height else { continue };
        let mut sim = Simulation::from_graph(&file, problem.def.clone())?;
        v.start(&mut sim)?;
        let (r, feet) = measure(problem, v, &mut sim)?;
        out.push(StepHeightReplay {
            step_height_m: h,
            tracked_seconds: r.tracked_seconds,
            fell: r.fell,
            mean_root_error_m: r.mean_root_error_m,
            swing_peaks: swing_peaks(problem, &feet),
        });
    }
    Ok(out)
}

/// The peaks of the lifted steps in `feet` (each foot body's height after each frame).
fn swing_peaks(problem: &TrackProblem, feet: &[[f32; 2]]) -> Vec<SwingPeak> {
    let hz = problem.anim_hz;
    let mut peaks = Vec::new();
    for (side, foot) in ["left", "right"].into_iter().enumerate() {
        let lifted = &problem.lifted_steps[side];
        let mut k = 0;
        while k < lifted.len() {
            if !lifted[k] {
                k += 1;
                continue;
            }
            let from = k;
            while k < lifted.len() && lifted[k] {
                k += 1;
            }
            let reached = &feet[from.min(feet.len())..k.min(feet.len())];
            if reached.len() < k - from {
                continue;
            }
            peaks.push(SwingPeak {
                foot: foot.to_string(),
                from_s: from as f32 / hz,
                to_s: k as f32 / hz,
                peak_m: reached.iter().map(|f| f[side]).fold(f32::MIN, f32::max),
            });
        }
    }
    peaks.sort_by(|a, b| a.from_s.total_cmp(&b.from_s));
    peaks
}

/// The replay's figures against `variant`'s playback, and each foot body's height after
/// every frame it ran.
fn measure(
    problem: &TrackProblem,
    variant: &Variant,
    sim: &mut Simulation,
) -> Result<(Replay, Vec<[f32; 2]>), Error> {
    let layout = ErrorLayout::new(&problem.def);
    let r = &variant.reference;
    let mut heights = Vec::with_capacity(problem.frames);
    let mut poses = Vec::new();
    let mut prev: Option<Vec<f32>> = None;
    let (mut joints, mut groups) = (0.0f64, [0.0f64; 3]);
    let (mut root, mut root_max, mut height) = (0.0f64, 0.0f32, 0.0f64);
    let (mut slide_sim, mut slide_clip, mut float, mut planted) = (0.0f64, 0.0f64, 0.0f64, 0usize);
    let mut frames = 0usize;
    let mut fell = false;
    for k in 0..problem.frames {
        if sim.step_frame().is_err() || sim.fall_time().is_some() {
            fell = true;
            break;
        }
        sim.poses_into(&mut poses);
        let foot = |side: usize| layout.feet().get(side).map_or(0.0, |&f| pos(&poses, f).y);
        heights.push([foot(0), foot(1)]);
        let clip = r.at(k);
        let s = sim.sensors();
        let e = layout.frame_error(&poses, clip, [(s.com, s.com_velocity), r.com_at(k)]);
        frames += 1;
        joints += e.joints as f64;
        for g in 0..3 {
            groups[g] += e.groups[g] as f64;
        }
        root += e.root_horizontal as f64;
        root_max = root_max.max(e.root_horizontal);
        height += e.root_height as f64;
        if let Some(before) = prev.as_ref() {
            let down = problem.planted(k);
            let dt = 1.0 / problem.anim_hz;
            let sim_v = layout.feet_speeds(&poses, before, dt);
            let clip_v = layout.feet_speeds(clip, r.at(k - 1), dt);
            for (side, &foot) in layout.feet().iter().enumerate().take(2) {
                if !down[side] {
                    continue;
                }
                slide_sim += (sim_v[side] * dt) as f64;
                slide_clip += (clip_v[side] * dt) as f64;
                float += (pos(&poses, foot).y - pos(clip, foot).y) as f64;
                planted += 1;
            }
        }
        prev = Some(poses.clone());
    }
    let n = frames.max(1) as f64;
    let planted_s = planted as f64 / problem.anim_hz as f64;
    let per_s = |x: f64| {
        if planted_s > 0.0 {
            (x / planted_s) as f32
        } else {
            0.0
        }
    };
    let replay = Replay {
        clip_seconds: problem.clip_seconds,
        tracked_seconds: frames as f32 / problem.anim_hz,
        fell,
        mean_joint_error_rad: (joints / n) as f32,
        joint_error_rad: GROUPS
            .iter()
            .enumerate()
            .map(|(g, name)| (name.to_string(), (groups[g] / n) as f32))
            .collect(),
        mean_root_error_m: (root / n) as f32,
        max_root_error_m: root_max,
        mean_root_height_error_m: (height / n) as f32,
        foot_slide_clip_m_s: per_s(slide_clip),
        foot_slide_m_s: per_s(slide_sim),
        foot_float_m: if planted > 0 {
            (float / planted as f64) as f32
        } else {
            0.0
        },
    };
    Ok((replay, heights))
}
