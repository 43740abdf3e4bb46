//! The search strategies behind [`super::Search`]'s draw/report interface: the paper's
//! random sampling (in `search.rs`) and CMA-ES over the same exposed points (here).
//!
//! CMA-ES searches the exposed points in bound units: dimension `i` is
//! `rest_i + u_i * (hi_i - lo_i) / 2`, so `u = 0` is the rest controller and `u = +-1` the
//! offset bounds at scale 1 (for symmetric bounds). Points are kept inside the largest box
//! random sampling reaches (`search.max` times the bounds) and the clamped point is what
//! is run and what CMA-ES is told. It starts at the rest values with step size
//! [`SIGMA0`] and restarts there (a new stream) when it has converged ([`TOL_X`]). One
//! batch is one generation of `lambda` candidates; a generation is told once all its
//! outcomes are in, whatever order they arrive in. Candidates drawn while a generation is
//! still out come from the same distribution and only fill the archive.
//!
//! What CMA-ES minimizes is [`cmaes_cost`]: ranked tiers (CMA-ES only uses the ranking),
//! best first: a success within the tolerance of the requested objective values (graded
//! by the sampling cost), a success elsewhere, a rollout that stood but failed the
//! `success` port or the cost limit (both graded by the distance of the objective
//! descriptors to the request beyond its tolerance), a fall (graded by how early), an error.

use serde::Serialize;

use super::cmaes::Cmaes;
use super::problem::Problem;
use super::rng::stream_seed;
use super::rollout::Outcome;
use crate::error::Error;

/// Initial CMA-ES step size in bound units (the bounds at scale 1 are about +-3 sigma).
pub const SIGMA0: f64 = 0.3;
/// CMA-ES restarts once every coordinate's standard deviation is below this (bound units).
pub const TOL_X: f64 = 1e-3;
/// The names `--strategy` takes.
pub const STRATEGIES: [&str; 2] = ["random", "cmaes"];
/// Spacing of the cost tiers (CMA-ES ranks; the values within a tier are kept below it).
const TIER: f64 = 1e9;

/// CMA-ES settings.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct CmaesOptions {
    /// The requested objective values (problem order); default: the middle of each range.
    pub target: Option<Vec<f64>>,
    /// Candidates per generation (default `4 + floor(3 ln n)`).
    pub popsize: Option<usize>,
    /// Initial step size in bound units (default [`SIGMA0`]).
    pub sigma: Option<f64>,
}

/// How a [`super::Search`] draws its candidates.
#[derive(Debug, Clone, Default, PartialEq)]
pub enum Strategy {
    /// The paper's two rounds of random sampling (docs/sampler.md).
    #[default]
    Random,
    Cmaes(CmaesOptions),
}

impl Strategy {
    pub fn name(&self) -> &'static str {
        match self {
            Strategy::Random => "random",
            Strategy::Cmaes(_) => "cmaes",
        }
    }

    /// The strategy called `name` with its settings (only CMA-ES has any).
    pub fn parse(name: &str, options: CmaesOptions) -> Result<Strategy, Error> {
        match name {
            "random" => {
                if options != CmaesOptions::default() {
                    return Err(Error::invalid(
                        "strategy",
                        "a target, popsize or sigma is for the cmaes strategy only",
                    ));
                }
                Ok(Strategy::Random)
            }
            "cmaes" => Ok(Strategy::Cmaes(options)),
            other => Err(Error::invalid(
                "strategy",
                format!(
                    "unknown strategy \"{other}\"; the strategies are {}",
                    STRATEGIES.join(", ")
                ),
            )),
        }
    }
}

/// What CMA-ES minimizes for outcome `o` of `problem` with requested objective values
/// `target`; see the module text. Lower is better.
pub fn cmaes_cost(problem: &Problem, target: &[f64], o: &Outcome) -> f64 {
    let cap = |x: f64| {
        if x.is_nan() {
            TIER / 4.0
        } else {
            x.clamp(-TIER / 4.0, TIER / 4.0)
        }
    };
    // Distance to the request beyond its tolerance, each axis in objective ranges.
    let miss: f64 = problem
        .objectives
        .iter()
        .zip(target)
        .map(|(ob, want)| {
            let x = o
                .descriptors
                .get(ob.descriptor)
                .copied()
                .unwrap_or(f64::NAN);
            ((x - want).abs() - ob.tolerance).max(0.0) / (ob.max - ob.min)
        })
        .sum();
    let tier = |k: f64, g: f64| k * TIER + cap(g);
    if o.error.is_some() {
        return tier(4.0, 0.0);
    }
    if o.fell {
        return tier(3.0, 1.0 - o.seconds / problem.seconds);
    }
    if !problem.accepts(o) {
        let stood = o.success && o.cost.is_finite() && problem.max_cost.is_none_or(|m| o.cost <= m);
        return tier(if stood { 1.0 } else { 2.0 }, miss);
    }
    if miss > 0.0 {
        tier(1.0, miss)
    } else {
        tier(0.0, o.cost)
    }
}

/// CMA-ES's state inside a [`super::Search`].
pub(crate) struct CmaesSearch {
    es: Cmaes,
    seed: u64,
    restarts: u32,
    target: Vec<f64>,
    sigma0: f64,
    popsize: Option<usize>,
    rest: Vec<f64>,
    half: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// Id of the current generation (the candidates' `epoch`) and its first try index.
    generation: u64,
    first_index: u64,
    /// The current generation in bound units, how many were drawn, their costs so far.
    points: Vec<Vec<f64>>,
    drawn: usize,
    costs: Vec<Option<f64>>,
}

impl CmaesSearch {
    pub fn new(problem: &Problem, seed: u64, options: &CmaesOptions) -> Result<CmaesSearch, Error> {
        let target = match &options.target {
            Some(t) => {
                if t.len() != problem.objectives.len() {
                    return Err(Error::invalid(
                        "target",
                        format!(
                            "needs {} values, one per objective",
                            problem.objectives.len()
                        ),
                    ));
                }
                for (ob, x) in problem.objectives.iter().zip(t) {
                    if !(x.is_finite() && *x >= ob.min && *x <= ob.max) {
                        return Err(Error::invalid(
                            format!("target {}", ob.name),
                            format!(
                                "{x} is outside the objective range [{}, {}]",
                                ob.min, ob.max
                            ),
                        ));
                    }
                }
                t.clone()
            }
            None => problem
                .objectives
                .iter()
                .map(|o| 0.5 * (o.min + o.max))
                .collect(),
        };
        let sigma0 = options.sigma.unwrap_or(SIGMA0);
        if !(sigma0.is_finite() && sigma0 > 0.0 && sigma0 <= 10.0) {
            return Err(Error::invalid(
                "sigma",
                format!("must be more than 0 and at most 10 (bound units), found {sigma0}"),
            ));
        }
        if let Some(p) = options.popsize {
            if !(2..=4096).contains(&p) {
                return Err(Error::invalid(
                    "popsize",
                    format!("must be from 2 to 4096, found {p}"),
                ));
            }
        }
        let max = problem.search.max;
        let half: Vec<f64> = problem.dims.iter().map(|d| 0.5 * (d.hi - d.lo)).collect();
        let (lo, hi) = problem
            .dims
            .iter()
            .zip(&half)
            .map(|(d, h)| {
                if *h > 0.0 {
                    (max * d.lo / h, max * d.hi / h)
                } else {
                    (0.0, 0.0)
                }
            })
            .unzip();
        let n = problem.dims.len();
        Ok(CmaesSearch {
            es: Cmaes::new(&vec![0.0; n], sigma0, options.popsize, stream_seed(seed, 0)),
            seed,
            restarts: 0,
            target,
            sigma0,
            popsize: options.popsize,
            rest: problem.rest(),
            half,
            lo,
            hi,
            generation: 0,
            first_index: 0,
            points: Vec::new(),
            drawn: 0,
            costs: Vec::new(),
        })
    }

    pub fn lambda(&self) -> usize {
        self.es.lambda()
    }
    pub fn sigma(&self) -> f64 {
        self.es.sigma()
    }
    pub fn target(&self) -> &[f64] {
        &self.target
    }
    pub fn restarts(&self) -> u32 {
        self.restarts
    }

    fn clamp(&self, u: Vec<f64>) -> Vec<f64> {
        u.into_iter()
            .enumerate()
            .map(|(i, x)| x.clamp(self.lo[i], self.hi[i]))
            .collect()
    }

    fn values(&self, u: &[f64]) -> Vec<f64> {
        u.iter()
            .enumerate()
            .map(|(i, x)| self.rest[i] + x * self.half[i])
            .collect()
    }

    /// The next candidate, as try `index`: its values, step size and generation.
    pub fn draw(&mut self, index: u64) -> (Vec<f64>, f64, u64) {
        if self.points.is_empty() {
            if self.es.stop(TOL_X).is_some() {
                self.restarts += 1;
                let n = self.rest.len();
                self.es = Cmaes::new(
                    &vec![0.0; n],
                    self.sigma0,
                    self.popsize,
                    stream_seed(self.seed, self.restarts as u64),
                );
            }
            let points: Vec<Vec<f64>> = self.es.ask().into_iter().map(|u| self.clamp(u)).collect();
            self.costs = vec![None; points.len()];
            self.points = points;
            self.drawn = 0;
            self.generation += 1;
            self.first_index = index;
        }
        let sigma = self.es.sigma();
        let u = if self.drawn < self.points.len() {
            self.drawn += 1;
            self.points[self.drawn - 1].clone()
        } else {
            let u = self.es.sample();
            self.clamp(u)
        };
        (self.values(&u), sigma, self.generation)
    }

    /// Read the outcome of try `index` of generation `epoch`.
    pub fn report(&mut self, problem: &Problem, index: u64, epoch: u64, o: &Outcome) {
        if epoch != self.generation || index < self.first_index {
            return;
        }
        let slot = (index - self.first_index) as usize;
        if slot >= self.points.len() || self.costs[slot].is_some() {
            return;
        }
        self.costs[slot] = Some(cmaes_cost(problem, &self.target, o));
        if self.costs.iter().all(Option::is_some) {
            let fs: Vec<f64> = self.costs.iter().flatten().copied().collect();
            self.es.tell(&self.points, &fs);
            self.points.clear();
        }
    }
}
