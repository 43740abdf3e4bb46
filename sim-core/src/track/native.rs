//! The search on this machine's cores (rayon): each window's samples are split into one
//! contiguous share per worker, each worker with its own simulation to restore into.

use std::sync::{Arc, Mutex};
use std::time::Instant;

use rayon::prelude::*;

use super::output;
use super::problem::TrackProblem;
use super::report::{replay, replay_step_heights, TrackReport};
use super::search::{TrackProgress, Tracker};
use crate::error::Error;

/// The tracked graph file and what its replay and the search measured.
pub struct Tracked {
    pub graph: String,
    pub report: TrackReport,
}

/// Search the whole clip with `workers` threads (the result does not depend on how many),
/// calling `progress` after each window, then replay the graph it writes.
pub fn track(
    problem: TrackProblem,
    workers: usize,
    mut progress: impl FnMut(&TrackProgress),
) -> Result<Tracked, Error> {
    let t0 = Instant::now();
    let workers = workers.max(1);
    let problem = Arc::new(problem);
    let sims: Vec<Mutex<_>> = (0..workers)
        .map(|_| problem.simulation().map(Mutex::new))
        .collect::<Result<_, _>>()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(workers)
        .build()
        .map_err(|e| Error::invalid("workers", e.to_string()))?;
    let mut tracker = {
        let mut sim = sims[0].lock().expect("not poisoned");
        Tracker::new(problem.clone(), &mut sim)
    };
    let mut simulated_frames = 0u64;
    while !tracker.done() {
        let n = tracker.samples().len();
        let share = n.div_ceil(workers);
        let t = &tracker;
        let costs: Vec<f64> = pool.install(|| {
            (0..workers)
                .into_par_iter()
                .map(|w| {
                    let mut sim = sims[w].lock().expect("not poisoned");
                    (w * share..((w + 1) * share).min(n))
                        .map(|i| t.cost(&mut sim, i))
                        .collect::<Vec<f64>>()
                })
                .collect::<Vec<_>>()
                .concat()
        });
        let kept = problem.options.keep.min(n) as u64;
        let span = (problem.window_frames + problem.lookahead_frames) as u64;
        simulated_frames += (n as u64 + kept) * span;
        let mut sim = sims[0].lock().expect("not poisoned");
        let p = tracker.advance(&mut sim, &costs)?;
        progress(&p);
    }
    let graph = output::graph_json(&problem, &tracker.best_corrections())?;
    let replayed = replay(&problem, &graph)?;
    let step_heights = replay_step_heights(&problem, &graph)?;
    let wall = t0.elapsed().as_secs_f64();
    let simulated = simulated_frames as f64 / problem.anim_hz as f64;
    let progress = tracker.progress();
    Ok(Tracked {
        graph,
        report: TrackReport {
            replay: replayed,
            windows: problem.windows,
            windows_tracked: progress.window,
            samples_per_window: problem.samples_per_window(),
            kept_per_window: problem.options.keep,
            rollouts: tracker.rollouts(),
            backtracks: tracker.backtracks(),
            simulated_seconds: simulated,
            wall_seconds: wall,
            simulated_seconds_per_wall_second: simulated / wall.max(1e-9),
            workers,
            seed: problem.options.seed,
            stopped: progress.stopped,
            step_heights,
        },
    })
}
