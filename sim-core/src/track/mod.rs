//! Motion-capture tracking by sampling (SAMCON: Liu et al. 2010, "Sampling-based
//! Contact-rich Motion Control"): the simulated character follows a clip because, window by
//! window (0.1 s), corrections of its PD targets are sampled, each sample is simulated from
//! the kept states at the window's start, and the best few are kept to go on from (several,
//! so that one dead end does not end the search). The result is an ordinary graph: the
//! clip's trajectories, one correction trajectory per corrected channel added to them, and
//! the balance feedback nodes; `mnet run` replays it.
//!
//! - [`problem`]: the immutable part (the clip's tracking graph, its kinematic reference,
//!   the corrected channels and the windows);
//! - [`reference`] and [`error`]: what "following the clip" is measured against;
//! - [`search`]: the window-by-window state ([`Tracker`]), one step per window, identical
//!   whatever runs its rollouts (rayon threads natively, a pool of Web Workers in the
//!   browser);
//! - [`output`]: the corrected graph file, with [`feedback`] on the clip and
//!   [`path_feedback`] on the tracked motion, and [`report`]: what its replay measures;
//! - [`step_height`]: the paper's step-height edit, tracked at several heights, one pass each.

pub mod error;
pub mod feedback;
#[cfg(not(target_arch = "wasm32"))]
pub mod native;
pub mod output;
pub mod path_feedback;
pub mod problem;
pub mod reference;
pub mod report;
pub mod search;
pub mod session;
pub mod step_height;

pub use problem::{TrackOptions, TrackProblem};
pub use report::TrackReport;
pub use search::{TrackProgress, Tracker};
pub use session::TrackSession;
