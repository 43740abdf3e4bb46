//! Controllers in sequence (the paper's "sequences of controllers" in a higher level
//! framework): one document holds several controllers, each a template run as a whole graph
//! with its own clock, and switches between them when a boolean of the graph turns true,
//! blending the targets of the old controller into the new one's. The top-level graph runs
//! all the time underneath (its channels are the base the active controller writes over).
//!
//! [`Sequence`] is the compiled, immutable part (inside a [`super::Plan`]);
//! [`SequenceState`] what changes (inside a [`super::PlanState`]).

mod blend;
mod compile;
mod format;
mod run;

pub use compile::compile;
pub use format::{ControllerDef, SequenceDef, TransitionDef};
pub use run::{ActiveController, SequenceState};

use super::plan::{Plan, WatchedPort};

/// Most controllers in one document.
pub const MAX_CONTROLLERS: usize = 64;
/// Most transitions in one document.
pub const MAX_TRANSITIONS: usize = 1024;
/// Longest blend, seconds.
pub const MAX_BLEND_SECONDS: f32 = 60.0;

/// The compiled sequence: each controller's plan and the transitions, indices resolved.
#[derive(Debug, Clone)]
pub struct Sequence {
    pub(super) controllers: Vec<Controller>,
    pub(super) transitions: Vec<Transition>,
    pub(super) start: usize,
}

#[derive(Debug, Clone)]
pub(super) struct Controller {
    pub(super) name: String,
    pub(super) plan: Plan,
    /// For each of the controller's inputs, its index in the document's inputs.
    pub(super) inputs: Vec<usize>,
}

#[derive(Debug, Clone)]
pub(super) struct Transition {
    /// The controller it leaves; `None`: any but `to`.
    pub(super) from: Option<usize>,
    pub(super) to: usize,
    pub(super) when: Condition,
    pub(super) blend: f32,
}

/// Where a transition's boolean is read.
#[derive(Debug, Clone)]
pub(super) enum Condition {
    /// An output of the `from` controller's own graph.
    Controller(WatchedPort),
    /// An output of the top-level graph.
    Top(WatchedPort),
}

/// Counts of the `sequence` section checked on the parsed JSON, before the typed file
/// (and its vectors) is made from it.
pub(crate) fn check_limits(file: &serde_json::Value) -> Result<(), crate::error::Error> {
    let Some(seq) = file.get("sequence") else {
        return Ok(());
    };
    for field in ["controllers", "transitions"] {
        if let Some(n) = seq.get(field).and_then(|v| v.as_array()).map(Vec::len) {
            within_limits(field, n)?;
        }
    }
    Ok(())
}

/// `n` entries of `sequence.<field>` within [`MAX_CONTROLLERS`] or [`MAX_TRANSITIONS`].
fn within_limits(field: &str, n: usize) -> Result<(), crate::error::Error> {
    let max = if field == "controllers" {
        MAX_CONTROLLERS
    } else {
        MAX_TRANSITIONS
    };
    if n <= max {
        return Ok(());
    }
    Err(crate::error::Error::too_large(
        format!("sequence.{field}"),
        format!("{n} {field} (limit {max})"),
    ))
}
