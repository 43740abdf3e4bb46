//! The T-DAG (paper section 6): graph file format, node catalog, validation, compile and
//! evaluation.
//!
//! ```text
//! load(text) -> GraphFile --compile(file, character)--> Plan (immutable)
//!                                                        + PlanState (values, memory)
//! every 60 Hz frame: plan.evaluate(&mut state, time, &sensors, &mut targets)
//! ```
//! The file format, the channel syntax and the timing rules are written down in
//! docs/graph-format.md (JSON Schema: docs/graph.schema.json).

mod build;
mod catalog;
mod channels;
mod compile;
mod edge_check;
mod editor;
mod format;
mod input_defaults;
pub mod limits;
mod migrate;
mod nodes;
mod params;
mod period;
mod plan;
mod sample;
mod sequence;
mod size;
mod template;
mod types;
mod validation;

pub use catalog::{
    catalog, catalog_json, character_summary, editor_catalog, Catalog, ChannelSpec,
    CharacterSummary, EditorCatalog, JointSummary, NodeSpec, ParamKind, ParamSpec, PortSpec,
    PrefixSpec,
};
pub use channels::{channel_names, first_non_finite};
pub use compile::compile;
pub use edge_check::check_edge;
pub use editor::{editor_warnings, EditorData, FrameDef, NoteDef, RerouteDef};
pub use format::{
    load, with_character, with_world, EdgeDef, GraphFile, NodeDef, Settings, TemplateDef,
    TemplateInput, TemplateOutput, DEFAULT_FALL_HEIGHT, FORMAT,
};
pub use input_defaults::{with_input_defaults, with_input_text};
pub use migrate::readable_formats;
pub use nodes::input::{check_value as check_input_value, InputDef};
pub use period::{stance_period, StancePeriod};
pub use plan::{NodeValue, Plan, PlanState, WatchedPort};
pub use sample::{sample_trajectory, MAX_SAMPLES};
pub use sequence::{
    ActiveController, ControllerDef, SequenceDef, TransitionDef, MAX_BLEND_SECONDS,
    MAX_CONTROLLERS, MAX_TRANSITIONS,
};
pub use types::{PortType, PortValue};
pub use validation::{unreadable_report, validation_report, ValidationReport, Verdict};

#[cfg(test)]
mod tests;
