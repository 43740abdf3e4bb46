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
//!
//! A problem with several variants (the step heights) is searched once per variant, in
//! turn: each pass is a search of the whole clip with the same seed, so the passes agree
//! until the lifted steps come into view, and a later pass takes the first pass's search up
//! there instead of repeating it ([`Fork`]). From there a later pass draws its corrections
//! around the pass before it instead of around zero: each height is the one before it
//! edited and re-balanced, not the clip tracked anew (passes searched independently
//! re-corrected the lifted leg as they liked, and on the CMU clip one step came out lower
//! at 10 cm than at 0; drawn around the first pass's, one came out lower at 10 cm than at
//! 5). And a later pass's lifted feet cost where they are below the pass before it had them
//! at the same frame, so a higher step is not traded for a steadier one. One set of
//! corrections for all of them does not hold either: the heights' states part after the
//! first lifted step, and a joint search, a sample kept only if it held at every height,
//! lost one height 2 s later (docs/mocap.md).

use std::sync::Arc;

use serde::Serialize;

use super::error::ErrorLayout;
use super::problem::TrackProblem;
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

/// One kept state: where the simulation is at the current window's start and the
/// corrections that led there (one value per corrected channel at each window boundary).
#[derive(Clone)]
struct Branch {
    snapshot: Snapshot,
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
    /// Dead ends retried from an earlier window so far (all passes).
    pub backtracks: u32,
    /// The pass (0-based) of `passes`: one per step height tracked, else one.
    pub pass: usize,
    pub passes: usize,
    /// The step height this pass tracks (m), with the step-height edit.
    pub step_height: Option<f32>,
    pub done: bool,
    /// Why the search stopped before the clip's end, if it did (each pass that did).
    pub stopped: Option<String>,
}

/// The mutable state of one search, made from a [`TrackProblem`].
pub struct Tracker {
    problem: Arc<TrackProblem>,
    layout: ErrorLayout,
    /// The simulation at time 0, each pass starting from it.
    start: Snapshot,
    /// The variant searched now, and the best corrections of the passes before it.
    pass: usize,
    passed: Vec<Vec<Vec<f32>>>,
    /// From the second pass on, the previous pass's feet heights per frame (its corrections
    /// replayed): a lifted foot below them costs ([`super::error::FrameError::under`]).
    floor: Vec<[f32; 2]>,
    /// Why each pass so far stopped before the clip's end, if it did.
    stops: Vec<String>,
    beam: Vec<Branch>,
    window: usize,
    samples: Vec<Sample>,
    rollouts: u64,
    best_cost: f64,
    stopped: Option<String>,
    /// The beams at the start of the last `HISTORY` windows (oldest first), to retry from.
    history: std::collections::VecDeque<(usize, Vec<Branch>)>,
    /// Dead ends retried in this pass, and in the passes before it.
    backtracks: u32,
    backtracks_before: u32,
    /// The dead end being retried (window index) and how many times it has been.
    retrying: Option<(usize, u32)>,
    /// The first pass's search on first reaching the window where the lifted steps come
    /// into view, for the later passes to go on from.
    fork: Option<Fork>,
}

/// Where the search was, with all it remembers, on first reaching a window. Until the lifted
/// steps come into view every pass is the same search (same seed, same motion), so a later
/// pass goes on from the first pass's state there instead of searching those windows again:
/// the same result, each later pass in 57 % of the first's rollouts on the CMU clip (it
/// takes up the search at 3.6 s of 8.28).
#[derive(Clone)]
struct Fork {
    window: usize,
    beam: Vec<Branch>,
    history: std::collections::VecDeque<(usize, Vec<Branch>)>,
    backtracks: u32,
    retrying: Option<(usize, u32)>,
    best_cost: f64,
}

impl Tracker {
    /// The search at the clip's start, its first window's samples proposed. `sim` is a
    /// simulation of the problem (see [`TrackProblem::simulation`]) at time 0; it is left
    /// there.
    pub fn new(problem: Arc<TrackProblem>, sim: &mut Simulation) -> Self {
        let mut t = Tracker {
            layout: ErrorLayout::new(&problem.def),
            start: sim.snapshot(),
            problem,
            pass: 0,
            passed: Vec::new(),
            floor: Vec::new(),
            stops: Vec::new(),
            beam: Vec::new(),
            window: 0,
            samples: Vec::new(),
            rollouts: 0,
            best_cost: 0.0,
            stopped: None,
            history: Default::default(),
            backtracks: 0,
            backtracks_before: 0,
            retrying: None,
            fork: None,
        };
        t.begin_pass(sim);
        t
    }

    /// Start pass `self.pass` at the clip's start, its first window's samples proposed;
    /// `sim` is left at time 0.
    fn begin_pass(&mut self, sim: &mut Simulation) {
        sim.restore(&self.start);
        self.problem.variants[self.pass]
            .start(sim)
            .expect("the step height is within the input's range");
        self.beam = vec![Branch {
            snapshot: sim.snapshot(),
            boundaries: vec![vec![0.0; self.problem.corrected.len()]],
            total: 0.0,
        }];
        sim.restore(&self.start);
        self.window = 0;
        self.best_cost = 0.0;
        self.stopped = None;
        self.history.clear();
        self.backtracks_before += self.backtracks;
        self.backtracks = 0;
        self.retrying = None;
        self.floor = self.previous_feet(sim);
        if self.pass > 0 {
            if let Some(fork) = self.fork.clone() {
                self.go_on_from(sim, fork);
            }
        }
        self.propose();
    }

    /// The feet heights per frame of the previous pass's best corrections, replayed at its
    /// variant until the clip's end or a fall (empty in the first pass); `sim` is left at
    /// time 0.
    fn previous_feet(&self, sim: &mut Simulation) -> Vec<[f32; 2]> {
        let (p, Some(corrections)) = (&self.problem, self.passed.last()) else {
            return Vec::new();
        };
        sim.restore(&self.start);
        p.variants[self.pass - 1]
            .start(sim)
            .expect("the step height is within the input's range");
        let curves = p.correction_curves(corrections, None);
        let (mut feet, mut poses) = (Vec::with_capacity(p.frames), Vec::new());
        for _ in 0..p.frames {
            if p.step_corrected(sim, &curves).is_err() || sim.fall_time().is_some() {
                break;
            }
            sim.poses_into(&mut poses);
            feet.push(self.layout.feet_heights(&poses));
        }
        sim.restore(&self.start);
        feet
    }

    /// Take up the first pass's search at `fork`, its states set to this pass's variant.
    fn go_on_from(&mut self, sim: &mut Simulation, fork: Fork) {
        let variant = &self.problem.variants[self.pass];
        let mut to_variant = |beam: &mut Vec<Branch>| {
            for b in beam {
                sim.restore(&b.snapshot);
                variant
                    .start(sim)
                    .expect("the step height is within the input's range");
                b.snapshot = sim.snapshot();
            }
        };
        let Fork {
            window,
            mut beam,
            mut history,
            backtracks,
            retrying,
            best_cost,
        } = fork;
        to_variant(&mut beam);
        for (_, b) in history.iter_mut() {
            to_variant(b);
        }
        sim.restore(&self.start);
        (self.window, self.beam, self.history) = (window, beam, history);
        (self.backtracks, self.retrying, self.best_cost) = (backtracks, retrying, best_cost);
    }

    /// In the first pass of several, on first reaching the window where the lifted steps
    /// come into view, keep the search's state for the later passes.
    fn remember_fork(&mut self) {
        let p = &self.problem;
        if self.pass > 0 || p.variants.len() < 2 || self.fork.is_some() {
            return;
        }
        if p.first_lifted_window() == Some(self.window) {
            self.fork = Some(Fork {
                window: self.window,
                beam: self.beam.clone(),
                history: self.history.clone(),
                backtracks: self.backtracks,
                retrying: self.retrying,
                best_cost: self.best_cost,
            });
        }
    }

    /// After a window: when this pass is over and another variant is left, keep this
    /// pass's corrections (and why it stopped, if it did) and begin the next.
    fn next_pass(&mut self, sim: &mut Simulation) {
        if !self.pass_done() || self.pass + 1 >= self.problem.variants.len() {
            return;
        }
        if let Some(why) = self.stopped.take() {
            self.stops.push(self.pass_stop(why));
        }
        self.passed.push(self.pass_corrections());
        self.pass += 1;
        self.begin_pass(sim);
    }

    /// `why` this pass stopped, naming its step height when there are several.
    fn pass_stop(&self, why: String) -> String {
        match self.problem.variants[self.pass].step_height {
            Some(h) if self.problem.variants.len() > 1 => format!("at step height {h} m: {why}"),
            _ => why,
        }
    }

    pub fn problem(&self) -> &TrackProblem {
        &self.problem
    }

    /// The current window's samples (empty once the search is over).
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// Every pass is over.
    pub fn done(&self) -> bool {
        self.pass_done() && self.pass + 1 >= self.problem.variants.len()
    }

    fn pass_done(&self) -> bool {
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
            backtracks: self.backtracks(),
            pass: self.pass,
            passes: self.problem.variants.len(),
            step_height: self.problem.variants[self.pass].step_height,
            done: self.done(),
            stopped: self.stopped_all(),
        }
    }

    /// Why each pass stopped early, the current one included.
    fn stopped_all(&self) -> Option<String> {
        let mut all = self.stops.clone();
        all.extend(self.stopped.clone().map(|w| self.pass_stop(w)));
        (!all.is_empty()).then(|| all.join("; "))
    }

    fn tracked_seconds(&self) -> f32 {
        let p = &self.problem;
        ((self.window * p.window_frames).min(p.frames) as f32 / p.anim_hz).min(p.clip_seconds)
    }

    /// Samples for the current window: each kept state in turn (best first), its
    /// corrections carried over in part plus a uniform draw within each channel's spread.
    fn propose(&mut self) {
        self.samples.clear();
        if self.pass_done() {
            return;
        }
        self.remember_fork();
        let p = &self.problem;
        // A retry draws from its own stream (the backtrack count), with twice the samples
        // up to the window that stopped it.
        let stream = self.window as u64 | (self.backtracks as u64) << 32;
        let mut rng = Rng::new(stream_seed(p.options.seed, stream));
        let n = match self.retrying {
            Some((w, _)) if self.window <= w => 2 * p.samples_per_window(),
            _ => p.samples_per_window(),
        };
        // What the corrections are drawn around and decay to: zero, or in a later pass
        // once the lifted steps are in view, the previous pass's at this window's start, end.
        let around = match (self.passed.last(), p.first_lifted_window()) {
            (Some(first), Some(w)) if self.window >= w => {
                Some((&first[self.window], &first[self.window + 1]))
            }
            _ => None,
        };
        for j in 0..n {
            let parent = j % self.beam.len();
            let last = self.beam[parent].boundaries.last().expect("one boundary");
            let end = p
                .corrected
                .iter()
                .enumerate()
                .zip(last)
                .map(|((d, c), &prev)| {
                    let s = (c.spread * p.options.spread) as f64;
                    let drift = match around {
                        Some((from, to)) => to[d] + CARRY * (prev - from[d]),
                        None => CARRY * prev,
                    };
                    let v = drift + rng.uniform(-s, s) as f32;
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

    /// Simulate `s` from its kept state over the window and the look-ahead (the window's
    /// end corrections held), at this pass's variant, storing the state at the window's end
    /// in `end`: the mean frame cost, a look-ahead failure's cost, or `None` for a failure
    /// in the window. The look-ahead is what lets a 0.1 s window see a fall coming (a
    /// sample that is fine at the window's end but doomed after it costs more).
    fn rollout(
        &self,
        sim: &mut Simulation,
        s: &Sample,
        mut end: Option<&mut Option<Snapshot>>,
    ) -> Option<f64> {
        let p = &self.problem;
        let branch = &self.beam[s.parent];
        let curves = p.correction_curves(&branch.boundaries, Some(&s.end));
        sim.restore(&branch.snapshot);
        let reference = &p.variants[self.pass].reference;
        let first = self.window * p.window_frames;
        let window_end = (first + p.window_frames).min(p.frames);
        let last = (window_end + p.lookahead_frames).min(p.frames);
        let (mut poses, mut before) = (Vec::new(), Vec::new());
        sim.poses_into(&mut before);
        let mut sum = 0.0f64;
        for k in first..last {
            let stepped = p.step_corrected(sim, &curves);
            let mut failed = stepped.is_err() || sim.fall_time().is_some();
            let mut e = super::error::FrameError::default();
            if !failed {
                sim.poses_into(&mut poses);
                let s = sim.sensors();
                let com = [(s.com, s.com_velocity), reference.com_at(k)];
                e = self.layout.frame_error(&poses, reference.at(k), com);
                e.slip = p.slip(&self.layout, reference, k, &poses, &before);
                e.lift = p.lift(&self.layout, reference, k, &poses);
                e.under = p.under(&self.layout, &self.floor, k, &poses);
                failed = e.root_horizontal > LOST_DISTANCE || e.root_rotation > LOST_ROTATION;
                std::mem::swap(&mut poses, &mut before);
            }
            if failed {
                // In the window: a dead end. In the look-ahead: kept only when nothing
                // survives longer (the later the failure, the cheaper).
                return (k >= window_end).then(|| LOOKAHEAD_FAILURE + (last - k) as f64);
            }
            sum += e.cost() as f64;
            if k + 1 == window_end {
                if let Some(out) = end.as_mut() {
                    **out = Some(sim.snapshot());
                }
            }
        }
        Some(sum / (last - first).max(1) as f64)
    }

    /// Keep the best samples of the window by `costs` (one per sample, in order; ties go to
    /// the earlier sample), replay them on `sim` to go on from, and propose the next
    /// window's. When every sample failed the pass stops there, keeping what it had. A pass
    /// that is over begins the next, if there is one.
    pub fn advance(&mut self, sim: &mut Simulation, costs: &[f64]) -> Result<TrackProgress, Error> {
        if self.done() {
            return Ok(self.progress());
        }
        self.advance_pass(sim, costs)?;
        self.next_pass(sim);
        Ok(self.progress())
    }

    fn advance_pass(&mut self, sim: &mut Simulation, costs: &[f64]) -> Result<(), Error> {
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
            return Ok(());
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
            return Ok(());
        }
        let mut beam = Vec::with_capacity(order.len());
        for &i in &order {
            let s = &self.samples[i];
            let mut end = None;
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
            beam.push(Branch {
                snapshot: end.expect("a replay that matched reached the window's end"),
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
        Ok(())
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

    /// Dead ends retried so far, in every pass.
    pub fn backtracks(&self) -> u32 {
        self.backtracks_before + self.backtracks
    }

    /// The best corrections of each pass so far, one per variant of the problem (the
    /// current pass's from its best kept state; a pass not begun yet has none).
    pub fn best_corrections(&self) -> Vec<Vec<Vec<f32>>> {
        let mut all = self.passed.clone();
        all.push(self.pass_corrections());
        all
    }

    /// This pass's best kept state's corrections (lowest total cost): one value per
    /// corrected channel at each window boundary, the last held to the clip's end.
    fn pass_corrections(&self) -> Vec<Vec<f32>> {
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
