//! One replica of a search with its own simulation to run rollouts in: what a browser worker
//! holds. Every replica made from the same clip and options, given the same costs, stays
//! in the same state, so a pool splits each window's samples and shares the costs.

use std::sync::Arc;

use super::output;
use super::problem::{TrackOptions, TrackProblem};
use super::search::{TrackProgress, Tracker};
use crate::character::CharacterDef;
use crate::error::Error;
use crate::sim::Simulation;

pub struct TrackSession {
    tracker: Tracker,
    sim: Simulation,
}

impl TrackSession {
    /// A search of `bvh` on the humanoid with `options` (JSON, every field optional).
    pub fn new(bvh: &str, name: &str, options_json: &str) -> Result<Self, Error> {
        let options: TrackOptions = serde_json::from_str(options_json)
            .map_err(|e| Error::invalid("tracking options", e.to_string()))?;
        let problem = Arc::new(TrackProblem::new(
            bvh,
            CharacterDef::humanoid(),
            name,
            options,
        )?);
        let mut sim = problem.simulation()?;
        let tracker = Tracker::new(problem, &mut sim);
        Ok(TrackSession { tracker, sim })
    }

    /// Samples of the current window (0 once done).
    pub fn sample_count(&self) -> usize {
        self.tracker.samples().len()
    }

    /// Costs of samples `from..to` of the current window.
    pub fn costs(&mut self, from: usize, to: usize) -> Vec<f64> {
        let to = to.min(self.sample_count());
        (from.min(to)..to)
            .map(|i| self.tracker.cost(&mut self.sim, i))
            .collect()
    }

    /// Take the whole window's costs and go on to the next window.
    pub fn advance(&mut self, costs: &[f64]) -> Result<TrackProgress, Error> {
        self.tracker.advance(&mut self.sim, costs)
    }

    pub fn progress(&self) -> TrackProgress {
        self.tracker.progress()
    }

    /// The tracked graph of the best kept state so far.
    pub fn graph_json(&self) -> Result<String, Error> {
        output::graph_json(self.tracker.problem(), &self.tracker.best_corrections())
    }

    /// The clip's kinematic playback: 7 floats per body per frame (the ghost).
    pub fn reference_poses(&self) -> Vec<f32> {
        self.tracker.problem().reference().flat()
    }

    pub fn anim_hz(&self) -> f32 {
        self.tracker.problem().anim_hz
    }
}
