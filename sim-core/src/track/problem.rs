//! The immutable part of a tracking search: the clip's tracking graph (every joint played
//! from the clip, simulated), its kinematic reference, the channels the search corrects and
//! the windows it corrects them in. Made once per clip; [`super::Tracker`] is made from it.

use serde_json::Value;

use super::error::ErrorLayout;
use super::reference::Reference;
use crate::anim::{DenseSamples, LoopMode};
use crate::character::CharacterDef;
use crate::control::ControlTargets;
use crate::error::Error;
use crate::graph::{self, GraphFile};
use crate::mocap::{self, graph::GraphOptions};
use crate::sim::Simulation;

/// How hard to search (the defaults track the shipped clip; see docs/mocap.md). As JSON
/// (the browser's), every field is optional.
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrackOptions {
    pub seed: u64,
    /// Window length (s), rounded to whole animation frames.
    pub window_s: f32,
    /// How far past the window a sample is simulated to judge it (s).
    pub lookahead_s: f32,
    /// Samples tried per window.
    pub samples: usize,
    /// States kept per window to go on from.
    pub keep: usize,
    /// Largest number of rollouts in all (samples per window x windows, plus the kept
    /// states' replays); `None`: no limit beyond `samples`.
    pub budget: Option<u64>,
    /// Scale of the corrections sampled (1: the channels' own spreads).
    pub spread: f32,
    /// Step heights (m) to track the clip at, one pass each, with the step-height edit on it
    /// (see [`super::step_height`]; the first is the input's default); none: the clip as it is.
    pub step_heights: Vec<f32>,
}

impl Default for TrackOptions {
    fn default() -> Self {
        TrackOptions {
            seed: 1,
            window_s: 0.1,
            lookahead_s: 0.6,
            samples: 300,
            keep: 20,
            budget: None,
            spread: 1.0,
            step_heights: Vec::new(),
        }
    }
}

/// Fewest samples per window worth searching with: below it, a budget is called too small.
pub const MIN_SAMPLES: usize = 8;
/// Most samples per window and states kept (a bound on memory: each kept state is a world).
pub const MAX_SAMPLES: usize = 10_000;
pub const MAX_KEEP: usize = 200;

/// Where a correction is added in the targets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Slot {
    /// `joint/<j>/angle/<axis>`.
    JointAngle { joint: usize, axis: usize },
    /// `root/rotation/<axis>`.
    RootRotation { axis: usize },
}

/// One corrected channel: its place, the clip node it is added to, and its spread (rad).
#[derive(Debug, Clone, PartialEq)]
pub struct Corrected {
    pub channel: String,
    /// The clip's `samples` node for the channel, and the output node it drives.
    pub node: String,
    pub output: String,
    pub slot: Slot,
    pub spread: f32,
}

impl Corrected {
    /// Add `value` where this channel's target is (the graph's `add` node does the same
    /// sum: the clip's value plus the correction).
    pub fn add_to(&self, targets: &mut ControlTargets, value: f32) {
        match self.slot {
            Slot::JointAngle { joint, axis } => {
                if let Some(j) = targets.joints.get_mut(joint) {
                    j.angle[axis] += value;
                }
            }
            Slot::RootRotation { axis } => {
                if let Some(r) = targets.root_rotation.as_mut() {
                    r[axis] += value;
                }
            }
        }
    }
}

/// The channels sampled, with their spreads (rad): the legs carry the balance (as in
/// SAMCON, which corrects the lower body and waist most), the waist and the root goal lean.
const CORRECTED: [(&str, f32); 16] = [
    ("joint/left_hip/angle/x", 0.12),
    ("joint/left_hip/angle/y", 0.05),
    ("joint/left_hip/angle/z", 0.08),
    ("joint/left_knee/angle/x", 0.12),
    ("joint/left_ankle/angle/x", 0.1),
    ("joint/left_ankle/angle/z", 0.06),
    ("joint/right_hip/angle/x", 0.12),
    ("joint/right_hip/angle/y", 0.05),
    ("joint/right_hip/angle/z", 0.08),
    ("joint/right_knee/angle/x", 0.12),
    ("joint/right_ankle/angle/x", 0.1),
    ("joint/right_ankle/angle/z", 0.06),
    ("joint/waist/angle/x", 0.06),
    ("joint/waist/angle/z", 0.06),
    ("root/rotation/x", 0.05),
    ("root/rotation/z", 0.05),
];

/// The fall rule's pelvis height for a clip that squats: this fraction of its lowest pelvis.
const FALL_MARGIN: f32 = 0.75;

fn round_cm(v: f32) -> f64 {
    ((v as f64) * 100.0).floor() / 100.0
}

/// One setting the clip is tracked at: the step height (none: the clip as imported) and the
/// clip's playback at it, which the rollouts at that height are measured against.
pub struct Variant {
    pub step_height: Option<f32>,
    pub reference: Reference,
}

impl Variant {
    /// Set `sim` (a simulation of the problem at its start) to this variant's step height;
    /// it goes on in the snapshots taken from it.
    pub fn start(&self, sim: &mut Simulation) -> Result<(), Error> {
        set_step_height(sim, self.step_height)
    }
}

fn set_step_height(sim: &mut Simulation, height: Option<f32>) -> Result<(), Error> {
    match height {
        Some(h) => sim.set_input(super::step_height::INPUT, h),
        None => Ok(()),
    }
}

/// A clip prepared for tracking.
pub struct TrackProblem {
    pub options: TrackOptions,
    pub def: CharacterDef,
    /// The tracking graph (the clip's, simulated, without corrections) as JSON and compiled.
    pub base: Value,
    pub graph: GraphFile,
    /// What the search tracks, one pass each: one variant, or one per step height (the
    /// first is the graph's default).
    pub variants: Vec<Variant>,
    pub corrected: Vec<Corrected>,
    /// Animation frames per window, windows, and frames in all (the clip's).
    pub window_frames: usize,
    pub lookahead_frames: usize,
    pub windows: usize,
    pub frames: usize,
    pub anim_hz: f32,
    pub clip_seconds: f32,
    /// The clip's foot contacts per frame (left, right), for the foot-slide figures.
    pub contacts: [Vec<bool>; 2],
    /// With the step-height edit, the steps it lifts per frame (left, right; see
    /// [`super::step_height::steps`]); empty without it.
    pub lifted_steps: [Vec<bool>; 2],
}

impl TrackProblem {
    /// Import `bvh` onto `def` (the existing retargeting) and prepare it. Errors name the
    /// option or the clip's problem; nothing is simulated beyond the kinematic reference.
    pub fn new(
        bvh: &str,
        def: CharacterDef,
        name: &str,
        options: TrackOptions,
    ) -> Result<Self, Error> {
        check_options(&options)?;
        let imported = mocap::import(bvh, &def, 60.0)?;
        let clip = imported.clip;
        let opts = GraphOptions {
            feet_ik: false,
            swing_peak: 0.0,
            kinematic: false,
        };
        let text = mocap::graph::graph_json(&clip, name, &opts);
        let mut base: Value = serde_json::from_str(&text)
            .map_err(|e| Error::invalid("tracking graph", e.to_string()))?;
        base["description"] = Value::String(format!(
            "\"{name}\" tracked in simulation: the clip's joint angles plus one correction \
             trajectory per corrected channel (\"<channel> correction\", found by sampling \
             window by window), with the clip's stance for the balance terms. Edit the \
             corrections or anything else like any graph."
        ));
        tracking_gains(&mut base);
        let contacts = [clip.feet[0].contact.clone(), clip.feet[1].contact.clone()];
        // The simulation starts in the clip's first pose, pelvis tilt included.
        base["settings"]["start_at_root_rotation"] = Value::Bool(true);
        if def != CharacterDef::humanoid() {
            base["character"] = serde_json::to_value(&def)
                .map_err(|e| Error::invalid("character", e.to_string()))?;
        }
        let mut plain = graph::load(&base.to_string())?;
        let anim_hz = plain.settings.anim_hz;
        let frames = clip.frames;
        let window_frames = ((options.window_s * anim_hz).round() as usize).max(1);
        let windows = frames.div_ceil(window_frames).max(1);
        let lookahead_frames = (options.lookahead_s * anim_hz).round() as usize;
        // A budget too small is said before anything is simulated.
        if let Some(budget) = options.budget {
            let per_window = budget / windows as u64;
            if per_window < (MIN_SAMPLES + options.keep) as u64 {
                return Err(Error::invalid(
                    "budget",
                    format!(
                        "{budget} rollouts give {per_window} per window over the clip's \
                         {windows} windows; tracking needs at least {} per window \
                         ({MIN_SAMPLES} samples and the {} kept states' replays)",
                        MIN_SAMPLES + options.keep,
                        options.keep
                    ),
                ));
            }
        }
        let corrected = corrected_channels(&def, &base)?;
        // The reference is the clip's own playback (at each step height), before any
        // feedback is added.
        let mut sim = Simulation::from_graph(&plain, def.clone())?;
        let as_captured = Reference::record(&mut sim, frames)?;
        let mut lifted_steps = [Vec::new(), Vec::new()];
        let heights: Vec<Option<f32>> = match options.step_heights.as_slice() {
            [] => vec![None],
            h => {
                let feet = ErrorLayout::new(&def).feet().to_vec();
                let places: Vec<[[f32; 2]; 2]> = as_captured
                    .poses
                    .iter()
                    .map(|p| {
                        [0, 1].map(|s| feet.get(s).map_or([0.0; 2], |&b| [p[b * 7], p[b * 7 + 2]]))
                    })
                    .collect();
                lifted_steps = super::step_height::steps(&contacts, &places, clip.rate);
                super::step_height::add(&mut base, h, &lifted_steps, clip.rate);
                plain = graph::load(&base.to_string())?;
                h.iter().copied().map(Some).collect()
            }
        };
        let mut variants = Vec::with_capacity(heights.len());
        for step_height in heights {
            let reference = match step_height {
                None => as_captured.clone(),
                Some(_) => {
                    let mut sim = Simulation::from_graph(&plain, def.clone())?;
                    set_step_height(&mut sim, step_height)?;
                    Reference::record(&mut sim, frames)?
                }
            };
            variants.push(Variant {
                step_height,
                reference,
            });
        }
        super::feedback::add(&mut base, &variants[0].reference, anim_hz);
        // A clip that squats below the fall rule's pelvis height would fall on its own path
        // (the CMU clip's pelvis comes down to 0.49 m): the rule sits a quarter below the
        // clip's lowest pelvis instead.
        let root = def.body_index(&def.root).unwrap_or(0);
        let lowest = variants
            .iter()
            .map(|v| v.reference.lowest(root))
            .fold(f32::INFINITY, f32::min);
        if FALL_MARGIN * lowest < graph::DEFAULT_FALL_HEIGHT {
            base["settings"]["fall_height"] = serde_json::json!(round_cm(FALL_MARGIN * lowest));
        }
        let graph = graph::load(&base.to_string())?;
        Ok(TrackProblem {
            options,
            def,
            base,
            graph,
            variants,
            corrected,
            window_frames,
            lookahead_frames,
            windows,
            frames,
            anim_hz,
            clip_seconds: frames as f32 / anim_hz,
            contacts,
            lifted_steps,
        })
    }

    /// The clip's playback at the graph's default (the first variant's).
    pub fn reference(&self) -> &Reference {
        &self.variants[0].reference
    }

    /// Which feet the clip has down at frame `k` and the frame before.
    pub fn planted(&self, k: usize) -> [bool; 2] {
        let down = |side: usize, f: usize| self.contacts[side].get(f).copied().unwrap_or(false);
        [0, 1].map(|side| k > 0 && down(side, k) && down(side, k - 1))
    }

    /// [`super::error::FrameError::slip`] at frame `k`: the simulated poses after it (`now`)
    /// and after the frame before (`before`), against the clip's.
    pub fn slip(
        &self,
        layout: &ErrorLayout,
        reference: &Reference,
        k: usize,
        now: &[f32],
        before: &[f32],
    ) -> f32 {
        let down = self.planted(k);
        if !(down[0] || down[1]) {
            return 0.0;
        }
        let dt = 1.0 / self.anim_hz;
        let r = reference;
        let sim = layout.feet_speeds(now, before, dt);
        let clip = layout.feet_speeds(r.at(k), r.at(k.saturating_sub(1)), dt);
        ErrorLayout::slip(sim, clip, down)
    }

    /// [`super::error::FrameError::lift`] at frame `k`, the simulated poses after it `now`.
    pub fn lift(&self, layout: &ErrorLayout, reference: &Reference, k: usize, now: &[f32]) -> f32 {
        let lifted = self.lifted(k);
        if !(lifted[0] || lifted[1]) {
            return 0.0;
        }
        layout.lift(now, reference.at(k), lifted)
    }

    /// [`super::error::FrameError::under`] at frame `k`, the simulated poses after it `now`,
    /// `floor` the lower height's feet per frame (empty in the first pass).
    pub fn under(&self, layout: &ErrorLayout, floor: &[[f32; 2]], k: usize, now: &[f32]) -> f32 {
        match floor.get(k) {
            Some(&f) => layout.under(now, f, self.lifted(k)),
            None => 0.0,
        }
    }

    /// Which feet are in a step the edit lifts at frame `k` (left, right).
    pub fn lifted(&self, k: usize) -> [bool; 2] {
        [0, 1].map(|side| self.lifted_steps[side].get(k).copied().unwrap_or(false))
    }

    /// The first window whose rollouts see a lifted step (in the window or its look-ahead):
    /// before it every step height moves the same. None without the edit.
    pub fn first_lifted_window(&self) -> Option<usize> {
        let first = self
            .lifted_steps
            .iter()
            .filter_map(|side| side.iter().position(|&l| l))
            .min()?;
        Some(first.saturating_sub(self.lookahead_frames) / self.window_frames)
    }

    /// Samples tried per window: the option's, or fewer to stay within the budget.
    pub fn samples_per_window(&self) -> usize {
        let o = &self.options;
        match o.budget {
            Some(b) => {
                let per_window = (b / self.windows as u64) as usize;
                o.samples.min(per_window.saturating_sub(o.keep))
            }
            None => o.samples,
        }
    }

    /// Duration of the correction trajectories (s): every window, to the last's end.
    pub fn correction_duration(&self) -> f32 {
        (self.windows * self.window_frames) as f32 / self.anim_hz
    }

    /// Each corrected channel's correction over the whole clip, as the tracked graph's
    /// `samples` node holds it: the values at the window boundaries given (then `end`, if
    /// any), the last held to the final boundary.
    pub fn correction_curves(
        &self,
        boundaries: &[Vec<f32>],
        end: Option<&[f32]>,
    ) -> Vec<DenseSamples> {
        let n = self.windows + 1;
        (0..self.corrected.len())
            .map(|d| {
                let mut v: Vec<f32> = boundaries.iter().map(|b| b[d]).collect();
                if let Some(e) = end {
                    v.push(e[d]);
                }
                let last = v.last().copied().unwrap_or(0.0);
                v.resize(n.max(v.len()), last);
                v.truncate(n);
                DenseSamples::new(self.correction_duration(), LoopMode::Hold, v)
                    .expect("finite values, positive duration")
            })
            .collect()
    }

    /// One frame of `sim` with the corrections of `curves` added to the graph's targets (as
    /// the tracked graph's `add` nodes add them).
    pub fn step_corrected(
        &self,
        sim: &mut Simulation,
        curves: &[DenseSamples],
    ) -> Result<(), Error> {
        sim.step_frame_adjusted(|t, targets| {
            for (c, curve) in self.corrected.iter().zip(curves) {
                c.add_to(targets, curve.at_time(t));
            }
        })
    }

    /// A fresh simulation of the tracking graph (time 0, the clip's first pose).
    pub fn simulation(&self) -> Result<Simulation, Error> {
        Simulation::from_graph(&self.graph, self.def.clone())
    }
}

/// The balance gains of a tracked clip. The import's are graphs/stand.json's (the COM held
/// over the feet); a clip that walks needs the walk's instead (graphs/walk.json: gravity
/// compensation, a stiff torso, no pull of the COM back over the support).
fn tracking_gains(base: &mut Value) {
    let set = |base: &mut Value, id: &str, value: f64| {
        if let Some(n) = base["nodes"]
            .as_array_mut()
            .and_then(|a| a.iter_mut().find(|n| n["id"] == id))
        {
            n["params"]["value"] = Value::from(value);
        }
    };
    set(base, "com_kp", 0.0);
    set(base, "com_kd", 0.0);
    set(base, "torso_kp", 844.6);
    set(base, "torso_kd", 84.5);
    let nodes = base["nodes"].as_array_mut().expect("nodes");
    // Below the last node of the constants' and the outputs' columns.
    let below = |x: f64| {
        nodes
            .iter()
            .filter(|n| n["position"][0].as_f64() == Some(x))
            .filter_map(|n| n["position"][1].as_f64())
            .fold(-50.0f64, f64::max)
            + 90.0
    };
    let (yc, yo) = (below(640.0), below(940.0));
    nodes.push(serde_json::json!({"id": "gravity_comp", "type": "constant",
        "label": "Gravity compensation", "position": [640, yc], "params": {"value": 1.0}}));
    nodes.push(
        serde_json::json!({"id": "gravity_comp_out", "type": "output",
        "position": [940, yo], "params": {"channels": ["gain/gravity_comp"]}}),
    );
    base["edges"]
        .as_array_mut()
        .expect("edges")
        .push(serde_json::json!({"from": "gravity_comp.out", "to": "gravity_comp_out.in"}));
}

fn check_options(o: &TrackOptions) -> Result<(), Error> {
    let bad = |field: &str, why: String| Err(Error::invalid(field, why));
    if !(o.window_s.is_finite() && (0.02..=1.0).contains(&o.window_s)) {
        return bad(
            "window",
            format!("must be 0.02 to 1 s, found {}", o.window_s),
        );
    }
    if !(o.lookahead_s.is_finite() && (0.0..=2.0).contains(&o.lookahead_s)) {
        return bad(
            "lookahead",
            format!("must be 0 to 2 s, found {}", o.lookahead_s),
        );
    }
    if !(MIN_SAMPLES..=MAX_SAMPLES).contains(&o.samples) {
        return bad(
            "samples",
            format!(
                "must be {MIN_SAMPLES} to {MAX_SAMPLES}, found {}",
                o.samples
            ),
        );
    }
    if !(1..=MAX_KEEP.min(o.samples)).contains(&o.keep) {
        return bad(
            "keep",
            format!(
                "must be 1 to {} (and at most the samples), found {}",
                MAX_KEEP, o.keep
            ),
        );
    }
    if !(o.spread.is_finite() && (0.0..=10.0).contains(&o.spread)) {
        return bad("spread", format!("must be 0 to 10, found {}", o.spread));
    }
    if let Err(why) = super::step_height::check(&o.step_heights) {
        return bad("step heights", why);
    }
    Ok(())
}

/// The corrected channels that the character has and the clip drives (a clip without a
/// joint's track, or a character without the joint, leaves it uncorrected).
fn corrected_channels(def: &CharacterDef, base: &Value) -> Result<Vec<Corrected>, Error> {
    let nodes = base["nodes"].as_array().cloned().unwrap_or_default();
    let mut out = Vec::new();
    for (channel, spread) in CORRECTED {
        let Some(node) = nodes
            .iter()
            .find(|n| n["label"] == channel && n["type"] == "samples")
        else {
            continue;
        };
        let id = node["id"].as_str().unwrap_or_default().to_string();
        let parts: Vec<&str> = channel.split('/').collect();
        let axis = |a: &str| ["x", "y", "z"].iter().position(|x| *x == a).unwrap_or(0);
        let slot = match parts.as_slice() {
            ["joint", j, "angle", a] => match def.joint_index(j) {
                Some(joint) => Slot::JointAngle {
                    joint,
                    axis: axis(a),
                },
                None => continue,
            },
            ["root", "rotation", a] => Slot::RootRotation { axis: axis(a) },
            _ => continue,
        };
        out.push(Corrected {
            channel: channel.to_string(),
            output: format!("{id}_out"),
            node: id,
            slot,
            spread,
        });
    }
    if out.is_empty() {
        return Err(Error::invalid(
            "clip",
            "it drives none of the legs' or waist's joints, so there is nothing to track with",
        ));
    }
    Ok(out)
}
