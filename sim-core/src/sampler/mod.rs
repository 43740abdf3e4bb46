//! Trajectory randomization (paper section 7): search a graph's exposed control points for
//! controllers that meet an objective, keep the successes in an archive, and turn the
//! archive into a parameterized controller by RBF interpolation. See docs/sampler.md.
//!
//! ```text
//! graph file (with "sampling") --Problem::new--> Problem
//! Search::new(problem, seed, shard, from) --next_batch--> candidates
//!     --rollout (worker threads / Web Workers)--> outcomes --report--> Search (archive)
//! interpolate(problem, archive, objective values) -> values -> Problem::graph_with
//! ```

mod archive;
mod check;
pub mod cmaes;
mod controller;
mod coverage;
mod exposable;
mod format;
#[cfg(not(target_arch = "wasm32"))]
mod job;
mod merge;
mod points;
mod problem;
mod rbf;
pub mod rng;
mod rollout;
mod run;
mod search;
mod strategy;

pub use archive::{
    Archive, DimInfo, Environment, ObjectiveInfo, RoundStats, Sample, Stats, ARCHIVE_FORMAT,
    MAX_ARCHIVE_BYTES,
};
pub use controller::{
    interpolated_graph, parse_objective_object, parse_objectives, run_interpolated, Interpolated,
    InterpolationReport,
};
pub use exposable::{exposable, ExposableSpec, EXPOSABLE};
pub use format::{DescriptorDef, ExposedPoint, ObjectiveDef, RolloutDef, SamplingDef, SearchDef};
#[cfg(not(target_arch = "wasm32"))]
pub use job::{sample, CmaesReport, SampleJob, SampleReport};
pub use merge::merge;
pub use points::{apply, Dim};
pub use problem::{Descriptor, Objective, PortRef, Problem};
pub use rng::{stream_seed, Rng};
pub use rollout::{measure, rollout, simulation, Outcome};
#[cfg(not(target_arch = "wasm32"))]
pub use run::run;
pub use run::Summary;
pub use search::{Candidate, Progress, Search};
pub use strategy::{cmaes_cost, CmaesOptions, Strategy, SIGMA0, STRATEGIES, TOL_X};
