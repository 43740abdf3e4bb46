//! The search (paper section 7) as a state machine that draws candidates and reads their
//! outcomes, with no simulation inside, so that the CLI (rayon) and the browser (a pool of
//! Web Workers) drive the same code.
//!
//! Round one draws every exposed value uniformly in `rest + scale * [lo, hi]`; after
//! `tries_per_level` tries without a success the scale grows by `step` (from `start` up to
//! `max`). Once the archive holds `round_one_successes`, round two picks a requested point
//! of the objective space in a cell no success covers yet, starts from the RBF
//! interpolation of the archive there and samples around it with the same growing bounds
//! until a rollout lands within the tolerance (or the bounds are exhausted); then the next
//! point. Candidates are drawn in batches and their outcomes read in candidate order, so
//! the archive depends only on the graph, the seed and the shard, not on the workers.
//!
//! The same interface drives the second strategy, CMA-ES over the same exposed points
//! (`strategy.rs`); the archive and the counts are kept here for both.

use serde::Serialize;

use super::archive::{Archive, Sample};
use super::controller::interpolate;
use super::coverage::Coverage;
use super::problem::Problem;
use super::rng::{stream_seed, Rng};
use super::rollout::Outcome;
use super::strategy::{CmaesSearch, Strategy};
use crate::error::Error;

/// One rollout to run.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct Candidate {
    /// Which try of this run it is (0-based).
    pub index: u64,
    pub params: Vec<f64>,
    pub round: u8,
    /// Bounds scale it was drawn at (0: the interpolation itself).
    pub level: f64,
    /// The search phase it belongs to; outcomes of an older phase only fill the archive.
    pub epoch: u64,
}

/// Where the search stands (what a progress line or the browser panel shows).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Progress {
    /// `random` or `cmaes`.
    pub strategy: &'static str,
    pub tried: u64,
    pub successes: u64,
    pub success_rate: f64,
    pub round: u8,
    /// Current bounds scale (CMA-ES: its step size in bound units).
    pub level: f64,
    /// Best and median cost of each round's successes.
    pub best_cost: [Option<f64>; 2],
    pub median_cost: [Option<f64>; 2],
    pub covered_cells: usize,
    pub cells: usize,
    /// The requested objective values round two (or CMA-ES) is after.
    pub target: Option<Vec<f64>>,
    /// CMA-ES: restarts so far.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub restarts: Option<u32>,
}

struct Target {
    values: Vec<f64>,
    center: Vec<f64>,
    tried_center: bool,
}

/// The sampler's state.
pub struct Search {
    problem: Problem,
    rng: Rng,
    archive: Archive,
    shard: u32,
    next_index: u64,
    level: u32,
    tries_at_level: u32,
    epoch: u64,
    target: Option<Target>,
    coverage: Coverage,
    /// Set for the CMA-ES strategy; the fields above that belong to random sampling
    /// (rng, level, tries, target) are then unused.
    cmaes: Option<CmaesSearch>,
}

impl Search {
    /// A search of `problem` from `seed`, as shard `shard = (i, n)` of a run when given,
    /// continuing `from` (an archive of the same problem) when given.
    pub fn new(
        problem: Problem,
        seed: u64,
        shard: Option<(u32, u32)>,
        from: Option<Archive>,
    ) -> Result<Search, Error> {
        Self::with_strategy(problem, seed, shard, from, &Strategy::Random)
    }

    /// [`Search::new`] with the strategy that draws the candidates.
    pub fn with_strategy(
        problem: Problem,
        seed: u64,
        shard: Option<(u32, u32)>,
        from: Option<Archive>,
        strategy: &Strategy,
    ) -> Result<Search, Error> {
        let stream = stream_seed(seed, shard.map_or(0, |s| s.0 as u64));
        let cmaes = match strategy {
            Strategy::Random => None,
            Strategy::Cmaes(o) => Some(CmaesSearch::new(&problem, stream, o)?),
        };
        let mut archive = Archive::empty(&problem, seed)?;
        if let Some(prev) = from {
            prev.check_same(&archive, "this graph")?;
            archive.samples = prev.samples;
            archive.stats = prev.stats;
        }
        archive.shard = shard.map(|(i, n)| [i, n]);
        let coverage = Coverage::new(&problem.objectives);
        let mut s = Search {
            rng: Rng::new(stream),
            shard: shard.map_or(0, |s| s.0),
            problem,
            archive,
            next_index: 0,
            level: 0,
            tries_at_level: 0,
            epoch: 0,
            target: None,
            coverage,
            cmaes,
        };
        for i in 0..s.archive.samples.len() {
            let p = s.problem.objective_point(&s.archive.samples[i].descriptors);
            s.coverage.occupy(&p);
        }
        Ok(s)
    }

    pub fn problem(&self) -> &Problem {
        &self.problem
    }
    pub fn archive(&self) -> &Archive {
        &self.archive
    }
    pub fn into_archive(self) -> Archive {
        self.archive
    }

    /// `random` or `cmaes`.
    pub fn strategy(&self) -> &'static str {
        match self.cmaes {
            Some(_) => "cmaes",
            None => "random",
        }
    }

    /// Candidates to draw before reading their outcomes: the graph's `search.batch`, or
    /// one CMA-ES generation.
    pub fn batch_size(&self) -> usize {
        match &self.cmaes {
            Some(c) => c.lambda(),
            None => self.problem.search.batch,
        }
    }

    fn scale(&self) -> f64 {
        let s = &self.problem.search;
        (s.start + s.step * self.level as f64).min(s.max)
    }

    fn round(&self) -> u8 {
        if self.cmaes.is_some() {
            return 1;
        }
        if self.archive.samples.len() >= self.problem.search.round_one_successes {
            2
        } else {
            1
        }
    }

    /// Every coverage cell of the objective space holds a success.
    pub fn covered(&self) -> bool {
        self.coverage.covered()
    }

    /// The controller the archive interpolates at objective values `target`.
    pub fn interpolate(&self, target: &[f64]) -> Vec<f64> {
        interpolate(&self.problem, &self.archive, target)
    }

    fn around(&mut self, center: &[f64]) -> Vec<f64> {
        let s = self.scale();
        let dims = &self.problem.dims;
        center
            .iter()
            .zip(dims)
            .map(|(c, d)| c + self.rng.uniform(s * d.lo, s * d.hi))
            .collect()
    }

    /// Draw the next `n` candidates.
    pub fn next_batch(&mut self, n: usize) -> Vec<Candidate> {
        let mut out = Vec::with_capacity(n);
        if let Some(cma) = &mut self.cmaes {
            for _ in 0..n {
                let (params, level, epoch) = cma.draw(self.next_index);
                out.push(Candidate {
                    index: self.next_index,
                    params,
                    round: 1,
                    level,
                    epoch,
                });
                self.next_index += 1;
            }
            return out;
        }
        for _ in 0..n {
            let round = self.round();
            let (params, level) = if round == 1 {
                let rest = self.problem.rest();
                (self.around(&rest), self.scale())
            } else {
                if self.target.is_none() {
                    let values = self.coverage.pick(&mut self.rng);
                    let center = self.interpolate(&values);
                    self.target = Some(Target {
                        values,
                        center,
                        tried_center: false,
                    });
                }
                let t = self.target.as_mut().expect("just set");
                if !t.tried_center {
                    t.tried_center = true;
                    (t.center.clone(), 0.0)
                } else {
                    let center = t.center.clone();
                    (self.around(&center), self.scale())
                }
            };
            out.push(Candidate {
                index: self.next_index,
                params,
                round,
                level,
                epoch: self.epoch,
            });
            self.next_index += 1;
        }
        out
    }

    fn new_phase(&mut self) {
        self.epoch += 1;
        self.level = 0;
        self.tries_at_level = 0;
        self.target = None;
    }

    /// Read the outcome of candidate `c` (in the order the candidates were drawn).
    pub fn report(&mut self, c: &Candidate, o: &Outcome) {
        let round_before = self.round();
        let st = &mut self.archive.stats;
        st.tried += 1;
        st.rounds[(c.round.clamp(1, 2) - 1) as usize].tried += 1;
        st.fell += o.fell as u64;
        st.errors += o.error.is_some() as u64;
        st.simulated_seconds += o.seconds;
        let accepted = self.problem.accepts(o);
        if accepted {
            let st = &mut self.archive.stats;
            st.rounds[(c.round.clamp(1, 2) - 1) as usize].successes += 1;
            if st.best_curve.last().is_none_or(|b| o.cost < b[1]) {
                st.best_curve.push([st.tried as f64, o.cost]);
            }
            self.archive.samples.push(Sample {
                params: c.params.clone(),
                descriptors: o.descriptors.clone(),
                cost: o.cost,
                round: c.round,
                level: c.level,
                index: c.index,
                shard: self.shard,
            });
            let p = self.problem.objective_point(&o.descriptors);
            self.coverage.occupy(&p);
        }
        if let Some(cma) = &mut self.cmaes {
            cma.report(&self.problem, c.index, c.epoch, o);
            return;
        }
        if c.epoch != self.epoch {
            return;
        }
        let met = match (&self.target, c.round) {
            (Some(t), 2) => {
                accepted
                    && self
                        .problem
                        .objectives
                        .iter()
                        .zip(&t.values)
                        .all(|(ob, want)| {
                            (o.descriptors[ob.descriptor] - want).abs() <= ob.tolerance
                        })
            }
            _ => accepted,
        };
        if met && c.round == 2 {
            self.new_phase();
        } else if met {
            self.tries_at_level = 0;
        } else {
            self.tries_at_level += 1;
            if self.tries_at_level >= self.problem.search.tries_per_level {
                self.tries_at_level = 0;
                if self.scale() < self.problem.search.max {
                    self.level += 1;
                } else if c.round == 2 {
                    // Bounds exhausted around this point: try another one.
                    self.new_phase();
                }
            }
        }
        if self.round() != round_before {
            self.new_phase();
        }
    }

    /// Where the search stands.
    pub fn progress(&self) -> Progress {
        let st = &self.archive.stats;
        let (b1, m1) = self.archive.cost_summary(1);
        let (b2, m2) = self.archive.cost_summary(2);
        let successes = self.archive.samples.len() as u64;
        Progress {
            strategy: self.strategy(),
            tried: st.tried,
            successes,
            success_rate: if st.tried > 0 {
                (st.rounds[0].successes + st.rounds[1].successes) as f64 / st.tried as f64
            } else {
                0.0
            },
            round: self.round(),
            level: self.cmaes.as_ref().map_or(self.scale(), |c| c.sigma()),
            best_cost: [b1, b2],
            median_cost: [m1, m2],
            covered_cells: self.coverage.count(),
            cells: self.coverage.cells(),
            target: match &self.cmaes {
                Some(c) => Some(c.target().to_vec()),
                None => self.target.as_ref().map(|t| t.values.clone()),
            },
            restarts: self.cmaes.as_ref().map(|c| c.restarts()),
        }
    }
}
