//! One sampling job from the graph to the archive, as `mnet sample` runs it: build the
//! search (seed, shard, a previous archive, the strategy), run its rollouts on worker
//! threads, and report the run with what the archive now holds. Native only (rayon).

use serde::Serialize;

use super::archive::Archive;
use super::problem::Problem;
use super::run::{run, Summary};
use super::search::{Progress, Search};
use super::strategy::Strategy;
use crate::error::Error;

/// What to sample.
pub struct SampleJob {
    pub problem: Problem,
    pub seed: u64,
    /// Shard `i` of `n` (`(i, n)`, `0 <= i < n`): a deterministic search of its own.
    pub shard: Option<(u32, u32)>,
    /// Continue from this archive (round two, or more of round one).
    pub from: Option<Archive>,
    pub strategy: Strategy,
    /// Rollouts to try at most (fewer when the objective range is covered first).
    pub budget: u64,
    pub workers: usize,
}

/// The run's [`Summary`] and the archive's state after it.
#[derive(Debug, Clone, Serialize)]
pub struct SampleReport {
    #[serde(flatten)]
    pub summary: Summary,
    /// Successes in the archive (from earlier runs too).
    pub archive_samples: usize,
    pub seed: u64,
    /// `"i/n"`, or null.
    pub shard: Option<String>,
    /// CMA-ES only: what it searched for and how.
    #[serde(flatten)]
    pub cmaes: Option<CmaesReport>,
}

/// The CMA-ES part of a [`SampleReport`].
#[derive(Debug, Clone, Serialize)]
pub struct CmaesReport {
    /// The objective values it was after.
    pub target: Option<Vec<f64>>,
    pub restarts: Option<u32>,
    /// Rollouts per generation.
    pub popsize: usize,
}

/// Run `job`, calling `progress` after every batch; the archive and the report. An error
/// names what cannot be searched (a previous archive that does not fit, CMA-ES options).
pub fn sample(
    job: SampleJob,
    progress: impl FnMut(&Progress),
) -> Result<(Archive, SampleReport), Error> {
    let mut search =
        Search::with_strategy(job.problem, job.seed, job.shard, job.from, &job.strategy)?;
    let summary = run(&mut search, job.budget, job.workers, progress);
    let (after, popsize) = (search.progress(), search.batch_size());
    let archive = search.into_archive();
    let report = SampleReport {
        summary,
        archive_samples: archive.samples.len(),
        seed: job.seed,
        shard: job.shard.map(|(i, n)| format!("{i}/{n}")),
        cmaes: matches!(job.strategy, Strategy::Cmaes(_)).then(|| CmaesReport {
            target: after.target,
            restarts: after.restarts,
            popsize,
        }),
    };
    Ok((archive, report))
}
