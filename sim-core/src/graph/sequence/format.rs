//! The `sequence` section of a graph file: controllers (templates of the file) and the
//! transitions between them. See docs/graph-format.md, "Sequences of controllers".

use serde::{Deserialize, Serialize};

/// Controllers in sequence: which runs first, what each is, when to switch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SequenceDef {
    /// The controller that runs from time 0 (a name of `controllers`).
    pub start: String,
    pub controllers: Vec<ControllerDef>,
    #[serde(default)]
    pub transitions: Vec<TransitionDef>,
}

/// One controller: a template of the file run as a whole graph with its own clock, which
/// starts at 0 each time the controller becomes active.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerDef {
    /// Unique; what transitions and the editor call it.
    pub name: String,
    /// The template it runs (an id of the file's `templates`).
    pub template: String,
}

/// A switch from one controller to another when a boolean of the graph turns true.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransitionDef {
    /// The controller it leaves (a name), or `*` for any other than `to`.
    pub from: String,
    /// The controller it starts.
    pub to: String,
    /// A boolean output `"node.port"` (or `"node"` for its `out`): a node of the `from`
    /// controller's template, or else of the top-level graph.
    pub when: String,
    /// Seconds over which the targets blend from the old controller to the new one.
    #[serde(default = "default_blend")]
    pub blend: f32,
}

/// Half a second: a weight shift, about one step of the walk.
fn default_blend() -> f32 {
    0.5
}
