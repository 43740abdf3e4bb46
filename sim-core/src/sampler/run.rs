//! Driving a [`Search`] with rollouts on worker threads (native builds: rayon). The
//! browser drives the same `Search` from a pool of Web Workers instead.

use serde::Serialize;

#[cfg(not(target_arch = "wasm32"))]
use super::rollout::{rollout, Outcome};
#[cfg(not(target_arch = "wasm32"))]
use super::search::{Candidate, Progress, Search};

/// What a run did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// `random` or `cmaes`.
    pub strategy: String,
    pub tried: u64,
    pub successes: u64,
    pub fell: u64,
    pub covered: bool,
    pub covered_cells: usize,
    pub cells: usize,
    pub seconds: f64,
    pub rollouts_per_second: f64,
    pub simulated_seconds: f64,
    pub workers: usize,
}

/// Run `f` over `items` on `workers` threads, results in item order.
#[cfg(not(target_arch = "wasm32"))]
fn map<T: Sync, R: Send>(
    pool: Option<&rayon::ThreadPool>,
    items: &[T],
    f: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    use rayon::prelude::*;
    match pool {
        Some(p) => p.install(|| items.par_iter().map(&f).collect()),
        None => items.iter().map(f).collect(),
    }
}

/// Sample until `budget` more rollouts were tried or the objective range is covered,
/// calling `progress` after every batch.
#[cfg(not(target_arch = "wasm32"))]
pub fn run(
    search: &mut Search,
    budget: u64,
    workers: usize,
    mut progress: impl FnMut(&Progress),
) -> Summary {
    let workers = workers.max(1);
    let pool = (workers > 1)
        .then(|| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(workers)
                .build()
                .ok()
        })
        .flatten();
    let t0 = std::time::Instant::now();
    let (tried0, succ0, fell0, sim0) = {
        let st = &search.archive().stats;
        (
            st.tried,
            search.archive().samples.len() as u64,
            st.fell,
            st.simulated_seconds,
        )
    };
    let mut done = 0u64;
    while done < budget && !search.covered() {
        let n = (search.batch_size() as u64).min(budget - done) as usize;
        let batch: Vec<Candidate> = search.next_batch(n);
        let problem = search.problem().clone();
        let outcomes: Vec<Outcome> = map(pool.as_ref(), &batch, |c| rollout(&problem, &c.params));
        for (c, o) in batch.iter().zip(&outcomes) {
            search.report(c, o);
        }
        done += n as u64;
        progress(&search.progress());
    }
    let seconds = t0.elapsed().as_secs_f64();
    let st = &search.archive().stats;
    let p = search.progress();
    Summary {
        strategy: search.strategy().into(),
        tried: st.tried - tried0,
        successes: search.archive().samples.len() as u64 - succ0,
        fell: st.fell - fell0,
        covered: search.covered(),
        covered_cells: p.covered_cells,
        cells: p.cells,
        seconds,
        rollouts_per_second: if seconds > 0.0 {
            (st.tried - tried0) as f64 / seconds
        } else {
            0.0
        },
        simulated_seconds: st.simulated_seconds - sim0,
        workers,
    }
}
