//! The window-by-window search (SAMCON's sample-and-select loop). A [`Tracker`] holds the
//! states kept at the start of the current window; each window it proposes samples
//! (corrections at the window's end, each from one kept state), takes their costs, keeps the
//! best few and replays them to go on from. Proposing and choosing depend only on the seed
//! and the costs, and a cost only on its sample, so the result is the same whoever runs the
//! rollouts: one thread, rayon's, or browser workers each holding a replica.
//!
//! A dead end (every sample of a window fails) is retried as SAMCON retries it: from a few
//! windows back, with twice the samples and fresh draws, going further back each time the
//! same window stops it again.

use std::sync::Arc;

use serde::Serialize;

use super::error::ErrorLayout;
use super::problem::{TrackProblem, Variant};
use crate::error::Error;
use crate::sampler::rng::{stream_seed, Rng};
use crate::sim::{Simulation, Snapshot};

/// Largest pelvis distance (m) and orientation error (rad) from the clip before a sample
/// counts as lost: past them the clip is no longer being followed, whatever the cost says.
const LOST_DISTANCE: f32 = 1.5;
const LOST_ROTATION: f32 = 2.0;
/// Share of the previous window's correction a sample starts from (the rest decays, so
/// corrections stay bounded instead of drifting as a random walk).
const CARRY: f32 = 0.8;
/// Cost of a sample that fails in the look-ahead (plus one per frame it fell short): above
/// any sample that survives it, below none.
const LOOKAHEAD_FAILURE: f64 = 1e3;
/// Retries of dead ends, per clip.
const MAX_BACKTRACKS: u32 = 8;
/// Windows a retry goes back (a fall is often set up before the window it shows in); the
/// second retry of the same window goes back twice as far.
const BACKTRACK_WINDOWS: usize = 3;
/// Kept states remembered for retries: the beams at the start of this many past windows.
const HISTORY: usize = 2 * BACKTRACK_WINDOWS;

/// One kept state: where the simulation is at the current window's start (one snapshot per
/// variant of the problem) and the corrections that led there (one value per corrected
/// channel at each window boundary).
#[derive(Clone)]
struct Branch {
    snapshots: Vec<Snapshot>,
    boundaries: Vec<Vec<f32>>,
    /// Sum of the windows' mean frame costs so far.
    total: f64,
}

/// A sample of the current window: a kept state and the corrections at the window's end.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub parent: usize,
    pub end: Vec<f32>,
}

/// Where a search stands, after each window (the browser's progress bar).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct TrackProgress {
    /// Windows done, of `windows`.
    pub window: usize,
    pub windows: usize,
    /// The clip's seconds tracked so far, of `clip_seconds`.
    pub tracked_seconds: f32,
    pub clip_seconds: f32,
    /// Mean frame cost of the best kept state's last window (lower is closer to the clip).
    pub best_cost: f64,
    pub rollouts: u64,
    /// Dead ends retried from an earlier window so far.
    pub backtracks: u32,
    pub done: bool,
    /// Why the search stopped before the clip's end, if it did.
    pub stopped: Option<String>,
}

/// The mutable state of one search, made from a [`TrackProblem`].
pub struct Tracker {
    problem: Arc<TrackProblem>,
    layout: ErrorLayout,
    beam: Vec<Branch>,
    window: usize,
    samples: Vec<Sample>,
    rollouts: u64,
    best_cost: f64,
    stopped: Option<String>,
    /// The beams at the start of the last `HISTORY` windows (oldest first), to retry from.
    history: std::collections::VecDeque<(usize, Vec<Branch>)>,
    backtracks: u32,
    /// The dead end being retried (window index) and how many times it has been.
    retrying: Option<(usize, u32)>,
}

impl Tracker {
    /// The search at the clip's start, its first window's samples proposed. `sim` is a
    /// simulation of the problem (see [`TrackProblem::simulation`]) at time 0; it is left
    /// there.
    pub fn new(problem: Arc<TrackProblem>, sim: &mut Simulation) -> Self {
        let d = problem.corrected.len();
        let at_start = sim.snapshot();
        let snapshots = problem
            .variants
            .iter()
            .map(|v| {
                sim.restore(&at_start);
                v.start(sim)
                    .expect("the step height is within the input's range");
                sim.snapshot()
            })
            .collect();
        sim.restore(&at_start);
        let start = Branch {
            snapshots,
            boundaries: vec![vec![0.0; d]],
            total: 0.0,
        };
        let mut t = Tracker {
            layout: ErrorLayout::new(&problem.def),
            problem,
            beam: vec![start],
            window: 0,
            samples: Vec::new(),
            rollouts: 0,
            best_cost: 0.0,
            stopped: None,
            history: Default::default(),
            backtracks: 0,
            retrying: None,
        };
        t.propose();
        t
    }

    pub fn problem(&self) -> &TrackProblem {
        &self.problem
    }

    /// The current window's samples (empty once the search is over).
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    pub fn done(&self) -> bool {
        self.window >= self.problem.windows || self.stopped.is_some()
    }

    pub fn progress(&self) -> TrackProgress {
        TrackProgress {
            window: self.window,
            windows: self.problem.windows,
            tracked_seconds: self.tracked_seconds(),
            clip_seconds: self.problem.clip_seconds,
            best_cost: self.best_cost,
            rollouts: self.rollouts,
            backtracks: self.backtracks,
            done: self.done(),
            stopped: self.stopped.clone(),
        }
    }

    fn tracked_seconds(&self) -> f32 {
        let p = &self.problem;
        ((self.window * p.window_frames).min(p.frames) as f32 / p.anim_hz).min(p.clip_seconds)
    }

    /// Samples for the current window: each kept state in turn (best first), its
    /// corrections carried over in part plus a uniform draw within each channel's spread.
    fn propose(&mut self) {
        self.samples.clear();
        if self.done() {
            return;
        }
        let p = &self.problem;
        // A retry draws from its own stream (the backtrack count), with twice the samples
        // up to the window that stopped it.
        let stream = self.window as u64 | (self.backtracks as u64) << 32;
        let mut rng = Rng::new(stream_seed(p.options.seed, stream));
        let n = match self.retrying {
            Some((w, _)) if self.window <= w => 2 * p.samples_per_window(),
            _ => p.samples_per_window(),
        };
        for j in 0..n {
            let parent = j % self.beam.len();
            let last = self.beam[parent].boundaries.last().expect("one boundary");
            let end = p
                .corrected
                .iter()
                .zip(last)
                .map(|(c, &prev)| {
                    let s = (c.spread * p.options.spread) as f64;
                    let v = CARRY * prev + rng.uniform(-s, s) as f32;
                    // Quantized as the graph file writes it, so its replay is the same.
                    ((v as f64 * 1e4).round() / 1e4) as f32
                })
                .collect();
            self.samples.push(Sample { parent, end });
        }
    }

    /// The cost of sample `i` of the current window (mean frame cost over the window and
    /// the look-ahead after it; infinite when the character falls, blows up or loses the
    /// clip). `sim` is any simulation of the problem: it is restored to the sample's kept
    /// state first.
    pub fn cost(&self, sim: &mut Simulation, i: usize) -> f64 {
        match self.samples.get(i) {
            Some(s) => self.rollout(sim, s, None).unwrap_or(f64::INFINITY),
            None => f64::INFINITY,
        }
    }

    /// Simulate `s` from its kept states over the window and the look-ahead (the window's
    /// end corrections held), at every variant, pushing a snapshot per variant into `end`
    /// at the window's end; `None` when it fails in the window at any of them. The cost is
    /// the variants' mean; a failure in the look-ahead at any variant costs as the earliest
    /// one. The look-ahead is what lets a 0.1 s window see a fall coming (a sample that is
    /// fine at the window's end but doomed after it costs more).
    fn rollout(
        &self,
        sim: &mut Simulation,
        s: &Sample,
        mut end: Option<&mut Vec<Snapshot>>,
    ) -> Option<f64> {
        let p = &self.problem;
        let branch = &self.beam[s.parent];
        let curves = p.correction_curves(&branch.boundaries, Some(&s.end));
        let (mut sum, mut lookahead_failure) = (0.0f64, None::<f64>);
        for (variant, snapshot) in p.variants.iter().zip(&branch.snapshots) {
            sim.restore(snapshot);
            match self.rollout_variant(sim, variant, &curves, end.as_deref_mut())? {
                Ok(cost) => sum += cost,
                Err(failed) => {
                    lookahead_failure = Some(lookahead_failure.map_or(failed, |f| f.max(failed)))
                }
            }
        }
        Some(lookahead_failure.unwrap_or(sum / p.variants.len() as f64))
    }

    /// [`Self::rollout`] at one variant, `sim` at its kept state: `Ok(mean frame cost)`,
    /// `Err(cost)` for a failure in the look-ahead, `None` for one in the window.
    fn rollout_variant(
        &self,
        sim: &mut Simulation,
        variant: &Variant,
        curves: &[crate::anim::DenseSamples],
        mut end: Option<&mut Vec<Snapshot>>,
    ) -> Option<Result<f64, f64>> {
        let p = &self.problem;
        let reference = &variant.reference;
        let first = self.window * p.window_frames;
        let window_end = (first + p.window_frames).min(p.frames);
        let last = (window_end + p.lookahead_frames).min(p.frames);
        let (mut poses, mut before) = (Vec::new(), Vec::new());
        sim.poses_into(&mut before);
        let mut sum = 0.0f64;
        for k in first..last {
            let stepped = p.step_corrected(sim, curves);
            let mut failed = stepped.is_err() || sim.fall_time().is_some();
            let mut e = super::error::FrameError::default();
            if !failed {
                sim.poses_into(&mut poses);
                let s = sim.sensors();
                let com = [(s.com, s.com_velocity), reference.com_at(k)];
                e = self.layout.frame_error(&poses, reference.at(k), com);
                e.slip = p.slip(&self.layout, reference, k, &poses, &before);
                failed = e.root_horizontal > LOST_DISTANCE || e.root_rotation > LOST_ROTATION;
                std::mem::swap(&mut poses, &mut before);
            }
            if failed {
                // In the window: a dead end. In the look-ahead: kept only when nothing
                // survives longer (the later the failure, the cheaper).
                return (k >= window_end).then(|| Err(LOOKAHEAD_FAILURE + (last - k) as f64));
            }
            sum += e.cost() as f64;
            if k + 1 == window_end {
                if let Some(out) = end.as_mut() {
                    out.push(sim.snapshot());
                }
            }
        }
        Some(Ok(sum / (last - first).max(1) as f64))
    }

    /// Keep the best samples of the window by `costs` (one per sample, in order; ties go to
    /// the earlier sample), replay them on `sim` to go on from, and propose the next
    /// window's. When every sample failed the search stops there, keeping what it had.
    pub fn advance(&mut self, sim: &mut Simulation, costs: &[f64]) -> Result<TrackProgress, Error> {
        if self.done() {
            return Ok(self.progress());
        }
        if costs.len() != self.samples.len() {
            return Err(Error::invalid(
                "costs",
                format!(
                    "one per sample: {} samples, {} costs",
                    self.samples.len(),
                    costs.len()
                ),
            ));
        }
        self.rollouts += costs.len() as u64;
        let mut order: Vec<usize> = (0..costs.len()).filter(|&i| costs[i].is_finite()).collect();
        order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]).then(a.cmp(&b)));
        order.truncate(self.problem.options.keep);
        if order.is_empty() && self.backtrack() {
            return Ok(self.progress());
        }
        if order.is_empty() {
            let p = &self.problem;
            let t0 = self.tracked_seconds();
            let t1 = ((self.window + 1) * p.window_frames).min(p.frames) as f32 / p.anim_hz;
            let retried = match self.backtracks {
                0 => String::new(),
                n => format!(", with {n} of {MAX_BACKTRACKS} dead ends already retried"),
            };
            self.stopped = Some(format!(
                "every one of the {} samples of window {} ({t0:.2} to {t1:.2} s) fell or lost \
                 the clip (pelvis over {LOST_DISTANCE} m or {LOST_ROTATION} rad from it){retried}",
                costs.len(),
                self.window + 1,
            ));
            self.samples.clear();
            return Ok(self.progress());
        }
        let mut beam = Vec::with_capacity(order.len());
        for &i in &order {
            let s = &self.samples[i];
            let mut end = Vec::new();
            let replayed = self.rollout(sim, s, Some(&mut end));
            self.rollouts += 1;
            if replayed != Some(costs[i]) {
                return Err(Error::invalid(
                    "tracking",
                    format!(
                        "sample {i} of window {} replayed to cost {replayed:?}, not {}: the \
                         rollouts are not deterministic",
                        self.window + 1,
                        costs[i]
                    ),
                ));
            }
            let parent = &self.beam[s.parent];
            let mut boundaries = parent.boundaries.clone();
            boundaries.push(s.end.clone());
            debug_assert_eq!(
                end.len(),
                self.problem.variants.len(),
                "a replay that matched reached the window's end at every variant"
            );
            beam.push(Branch {
                snapshots: end,
                boundaries,
                total: parent.total + costs[i],
            });
        }
        self.best_cost = costs[order[0]];
        let old = std::mem::replace(&mut self.beam, beam);
        self.history.push_back((self.window, old));
        if self.history.len() > HISTORY {
            self.history.pop_front();
        }
        self.window += 1;
        if self.retrying.is_some_and(|(w, _)| self.window > w) {
            self.retrying = None;
        }
        self.propose();
        Ok(self.progress())
    }

    /// After a dead end in the current window (every sample failed): go back to a
    /// remembered window and propose again from its kept states, if the retries and the
    /// budget allow. False when the search has to stop here.
    fn backtrack(&mut self) -> bool {
        let p = &self.problem;
        let dead_end = self.window;
        let again = match self.retrying {
            Some((w, k)) if w == dead_end => k + 1,
            _ => 1,
        };
        let back = BACKTRACK_WINDOWS * again as usize;
        // The history ends at the window before the dead end, so only an empty one (a dead
        // end in the first window) has nothing to go back to.
        let Some(at) = self.history.iter().position(|(w, _)| *w + back >= dead_end) else {
            return false;
        };
        let windows = (dead_end - self.history[at].0 + 1) as u64;
        let cost = windows * (2 * p.samples_per_window() + p.options.keep) as u64;
        let affordable = p.options.budget.is_none_or(|b| self.rollouts + cost <= b);
        if self.backtracks >= MAX_BACKTRACKS || !affordable {
            return false;
        }
        let (window, beam) = self.history[at].clone();
        self.history.truncate(at);
        self.beam = beam;
        self.window = window;
        self.backtracks += 1;
        self.retrying = Some((dead_end, again));
        self.propose();
        true
    }

    /// Dead ends retried so far.
    pub fn backtracks(&self) -> u32 {
        self.backtracks
    }

    /// The corrections of the best kept state (lowest total cost): one value per corrected
    /// channel at each window boundary, the last held to the clip's end.
    pub fn best_corrections(&self) -> Vec<Vec<f32>> {
        let best = self
            .beam
            .iter()
            .min_by(|a, b| a.total.total_cmp(&b.total))
            .expect("the beam is never empty");
        let mut b = best.boundaries.clone();
        let last = b.last().cloned().expect("one boundary");
        b.resize(self.problem.windows + 1, last);
        b
    }

    pub fn rollouts(&self) -> u64 {
        self.rollouts
    }
}
