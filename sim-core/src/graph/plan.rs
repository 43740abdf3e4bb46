//! The compiled graph ([`Plan`], immutable) and everything that changes while it runs
//! ([`PlanState`]).

use std::collections::HashMap;
use std::ops::Range;
use std::sync::Arc;

use serde::Serialize;

use super::format::Settings;
use super::nodes::input::{check_value, InputDef};
use super::nodes::{Frame, Kernel};
use super::sequence::{ActiveController, Sequence, SequenceState};
use super::types::{PortType, PortValue, Slot};
use crate::control::ControlTargets;
use crate::error::{Error, Issue};
use crate::physics::Sensors;
use crate::world::WorldDef;

/// A compiled graph: kernels in evaluation order, all indices resolved. Never changes.
#[derive(Debug, Clone)]
pub struct Plan {
    settings: Settings,
    /// The world of the file (resolved: a shipped one read, an embedded one checked).
    world: Arc<WorldDef>,
    ops: Vec<Kernel>,
    initial_values: Vec<f32>,
    memory_len: usize,
    instances: Vec<InstanceInfo>,
    watch: Vec<WatchedPort>,
    channels: Vec<String>,
    warnings: Vec<Issue>,
    node_count: usize,
    /// Trajectory nodes and the memory slot where they note their local time.
    clocks: Vec<(String, usize)>,
    /// The document's inputs: the top-level graph's in node order, then those only its
    /// controllers have; [`PlanState`] holds their values in this order.
    inputs: Vec<InputDef>,
    /// Controllers in sequence, when the file has them.
    sequence: Option<Arc<Sequence>>,
}

/// Node types whose instances note the local time they read their curve at (first memory slot).
const CLOCKED_TYPES: [&str; 3] = ["spline", "samples", "step"];

/// Everything that changes while a plan runs: port values and node memory (previous
/// values, interval starts, filter states). Clone it to save and restore.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanState {
    pub(super) values: Vec<f32>,
    memory: Vec<f32>,
    /// Current value of each of [`Plan::inputs`].
    pub(super) inputs: Vec<f32>,
    /// The sequence's state, when the plan has one.
    sequence: Option<Box<SequenceState>>,
}

/// Where one node instance keeps its values, for hot swaps.
#[derive(Debug, Clone)]
pub(crate) struct InstanceInfo {
    /// Node id plus its time context (`id@mod.high`).
    pub key: String,
    pub node_type: String,
    pub values: Range<usize>,
    pub memory: Range<usize>,
}

/// One output port the editor can watch.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct WatchedPort {
    /// Node id (`instance/inner` inside templates; a template instance for its outputs).
    pub node: String,
    pub port: String,
    #[serde(rename = "type")]
    pub port_type: PortType,
    #[serde(skip)]
    pub(crate) slot: Slot,
}

/// The current value of one node output.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct NodeValue {
    pub node: String,
    pub port: String,
    pub value: PortValue,
}

impl Plan {
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        settings: Settings,
        ops: Vec<Kernel>,
        initial_values: Vec<f32>,
        memory_len: usize,
        instances: Vec<InstanceInfo>,
        watch: Vec<WatchedPort>,
        channels: Vec<String>,
        warnings: Vec<Issue>,
        node_count: usize,
    ) -> Self {
        let clocks = clock_slots(&instances);
        Self {
            clocks,
            settings,
            world: Arc::new(WorldDef::flat()),
            ops,
            initial_values,
            memory_len,
            instances,
            watch,
            channels,
            warnings,
            node_count,
            inputs: Vec::new(),
            sequence: None,
        }
    }

    /// The plan running `sequence` over this top-level graph, with the document's inputs.
    pub(crate) fn with_sequence(mut self, sequence: Sequence, inputs: Vec<InputDef>) -> Self {
        self.sequence = Some(Arc::new(sequence));
        self.inputs = inputs;
        self
    }

    /// The controller running at the last frame evaluated at controller time `time`.
    pub fn active_controller(&self, state: &PlanState, time: f32) -> Option<ActiveController> {
        match (&self.sequence, &state.sequence) {
            (Some(q), Some(s)) if self.owns(state) => Some(q.active(s, time)),
            _ => None,
        }
    }

    /// Back to time 0 in place (no allocation): every input at its default.
    pub(super) fn reset_state(&self, state: &mut PlanState) {
        state.values.clone_from(&self.initial_values);
        state.memory.fill(f32::NAN);
        for (v, d) in state.inputs.iter_mut().zip(&self.inputs) {
            *v = d.default;
        }
    }

    /// The plan with its graph's inputs.
    pub(crate) fn with_inputs(mut self, inputs: Vec<InputDef>) -> Self {
        self.inputs = inputs;
        self
    }

    /// A fresh state, as at controller time 0: every input at its default.
    pub fn new_state(&self) -> PlanState {
        let inputs: Vec<f32> = self.inputs.iter().map(|d| d.default).collect();
        PlanState {
            values: self.initial_values.clone(),
            memory: vec![f32::NAN; self.memory_len],
            sequence: self
                .sequence
                .as_ref()
                .map(|q| Box::new(q.new_state(&inputs))),
            inputs,
        }
    }

    /// The document's inputs (name, range, default): the top-level graph's in node order,
    /// then those only its controllers have.
    pub fn inputs(&self) -> &[InputDef] {
        &self.inputs
    }

    /// Set input `name` to `value` from the next frame on. An unknown name, or a value
    /// that is NaN or outside the input's range, is an error naming the input (and range).
    pub fn set_input(&self, state: &mut PlanState, name: &str, value: f32) -> Result<(), Error> {
        let k = self.input_index(name)?;
        check_value(&self.inputs[k], value)
            .map_err(|m| Error::invalid(format!("input \"{name}\""), m))?;
        if !self.owns(state) {
            *state = self.new_state();
        }
        state.inputs[k] = value;
        if let (Some(q), Some(s)) = (&self.sequence, &mut state.sequence) {
            q.set_input(s, k, value);
        }
        Ok(())
    }

    /// Where input `name` is in [`Plan::inputs`]; an unknown name is an error naming it
    /// and the inputs there are.
    pub fn input_index(&self, name: &str) -> Result<usize, Error> {
        self.inputs
            .iter()
            .position(|d| d.name == name)
            .ok_or_else(|| {
                let names: Vec<&str> = self.inputs.iter().map(|d| d.name.as_str()).collect();
                let have = if names.is_empty() {
                    "the graph has no inputs".to_string()
                } else {
                    format!("the graph's inputs are {}", names.join(", "))
                };
                Error::invalid(
                    format!("input \"{}\"", name.escape_debug()),
                    format!("no such input; {have}"),
                )
            })
    }

    /// Current value of each of [`Plan::inputs`] (defaults for a state of another plan).
    pub fn input_values(&self, state: &PlanState) -> Vec<f32> {
        if self.owns(state) {
            state.inputs.clone()
        } else {
            self.inputs.iter().map(|d| d.default).collect()
        }
    }

    /// Whether `state` was made for this plan (its sizes match).
    fn owns(&self, state: &PlanState) -> bool {
        state.values.len() == self.initial_values.len()
            && state.memory.len() == self.memory_len
            && state.inputs.len() == self.inputs.len()
            && state.sequence.is_some() == self.sequence.is_some()
    }

    /// Evaluate one animation frame at controller time `time` (seconds since reset; frames
    /// are `1 / anim_hz` apart), reading `sensors` (the state at the end of the previous
    /// physics step) and writing the driven channels into `targets` (which the caller
    /// resets to the rest targets before each frame). Allocates nothing. A state that does
    /// not belong to this plan is replaced by a fresh one.
    pub fn evaluate(
        &self,
        state: &mut PlanState,
        time: f32,
        sensors: &Sensors,
        targets: &mut ControlTargets,
    ) {
        if !self.owns(state) {
            *state = self.new_state();
        }
        let time = if time.is_finite() { time } else { 0.0 };
        let mut frame = Frame {
            v: &mut state.values,
            mem: &mut state.memory,
            inputs: &state.inputs,
            time,
            sensors,
            targets,
        };
        for op in &self.ops {
            op.eval(&mut frame);
        }
        if let (Some(q), Some(s)) = (&self.sequence, &mut state.sequence) {
            q.evaluate(s, &state.values, &state.inputs, time, sensors, targets);
        }
    }

    /// Hot swap: a state for this plan that keeps the values and memory of every node
    /// instance that also exists in `old` (same id, same time context, same type), and the
    /// value of every input that still exists (same name) where its new range holds it.
    pub fn carry_over(&self, old: &Plan, old_state: &PlanState) -> PlanState {
        let mut state = self.carry_over_graph(old, old_state);
        if let Some(q) = &self.sequence {
            let s = match (&old.sequence, &old_state.sequence) {
                (Some(old_q), Some(old_s)) if old.owns(old_state) => {
                    q.carry_over(old_q, old_s, &state.inputs)
                }
                _ => q.new_state(&state.inputs),
            };
            state.sequence = Some(Box::new(s));
        }
        state
    }

    /// [`Plan::carry_over`] of the top-level graph's nodes and the inputs.
    fn carry_over_graph(&self, old: &Plan, old_state: &PlanState) -> PlanState {
        let mut state = self.new_state();
        if !old.owns(old_state) {
            return state;
        }
        for (k, def) in self.inputs.iter().enumerate() {
            let Some(j) = old.inputs.iter().position(|d| d.name == def.name) else {
                continue;
            };
            let v = old_state.inputs[j];
            if check_value(def, v).is_ok() {
                state.inputs[k] = v;
            }
        }
        let by_key: HashMap<&str, &InstanceInfo> =
            old.instances.iter().map(|i| (i.key.as_str(), i)).collect();
        for inst in &self.instances {
            let Some(prev) = by_key.get(inst.key.as_str()) else {
                continue;
            };
            if prev.node_type != inst.node_type
                || prev.values.len() != inst.values.len()
                || prev.memory.len() != inst.memory.len()
            {
                continue;
            }
            state.values[inst.values.clone()]
                .copy_from_slice(&old_state.values[prev.values.clone()]);
            state.memory[inst.memory.clone()]
                .copy_from_slice(&old_state.memory[prev.memory.clone()]);
        }
        state
    }

    /// Current value of every watchable node output (for the editor's live values).
    pub fn output_values(&self, state: &PlanState) -> Vec<NodeValue> {
        self.watch
            .iter()
            .map(|w| NodeValue {
                node: w.node.clone(),
                port: w.port.clone(),
                value: read(&state.values, w.slot, w.port_type),
            })
            .collect()
    }

    /// The watchable output `port` of `node`, if the plan has it (the sampler reads its
    /// cost, success and descriptors through these).
    pub fn port(&self, node: &str, port: &str) -> Option<&WatchedPort> {
        self.watch.iter().find(|w| w.node == node && w.port == port)
    }

    /// Current value of a port of [`Plan::port`].
    pub fn value(&self, state: &PlanState, port: &WatchedPort) -> PortValue {
        read(&state.values, port.slot, port.port_type)
    }

    /// The watchable ports, in the order of [`Plan::watch_values`].
    pub fn watch_list(&self) -> &[WatchedPort] {
        &self.watch
    }

    /// Values of [`Plan::watch_list`] appended to `out` as f32 (bool 0/1, vec3 three
    /// numbers), without allocating when `out` has room: for streaming to the editor.
    pub fn watch_values(&self, state: &PlanState, out: &mut Vec<f32>) {
        for w in &self.watch {
            let s = w.slot as usize;
            match w.port_type {
                PortType::Vec3 => {
                    out.extend_from_slice(state.values.get(s..s + 3).unwrap_or(&[0.0; 3]))
                }
                _ => out.push(state.values.get(s).copied().unwrap_or(0.0)),
            }
        }
    }

    /// Trajectory nodes whose local time [`Plan::clock_values`] reports, in that order.
    pub fn clock_nodes(&self) -> impl Iterator<Item = &str> {
        self.clocks.iter().map(|(n, _)| n.as_str())
    }

    /// The local time each trajectory of [`Plan::clock_nodes`] read its curve at in the
    /// last frame (NaN while it rests or before the first frame), appended to `out`: the
    /// curve editor's playhead. Inside a modulation it is the phase times the duration.
    pub fn clock_values(&self, state: &PlanState, out: &mut Vec<f32>) {
        for (_, m) in &self.clocks {
            out.push(state.memory.get(*m).copied().unwrap_or(f32::NAN));
        }
    }

    /// The world the file runs in.
    pub fn world(&self) -> &Arc<WorldDef> {
        &self.world
    }

    pub(crate) fn set_world(&mut self, world: WorldDef) {
        self.world = Arc::new(world);
    }

    /// Rates and solver settings of the file.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Channel names the graph drives, as written (with prefixes).
    pub fn channels(&self) -> &[String] {
        &self.channels
    }

    /// Valid but suspicious things found while compiling.
    pub fn warnings(&self) -> &[Issue] {
        &self.warnings
    }

    /// Nodes after template expansion.
    pub fn node_count(&self) -> usize {
        self.node_count
    }

    /// Kernels run per frame (modulation contexts can instantiate nodes more than once).
    pub fn op_count(&self) -> usize {
        self.ops.len()
    }
}

/// Per trajectory node, the memory slot of its primary instance (controller time if it has
/// one, else its first time context).
fn clock_slots(instances: &[InstanceInfo]) -> Vec<(String, usize)> {
    let mut out: Vec<(String, usize, bool)> = Vec::new();
    for inst in instances {
        if !CLOCKED_TYPES.contains(&inst.node_type.as_str()) || inst.memory.is_empty() {
            continue;
        }
        let (node, in_context) = match inst.key.split_once('@') {
            Some((n, _)) => (n, true),
            None => (inst.key.as_str(), false),
        };
        match out.iter_mut().find(|c| c.0 == node) {
            Some(c) if c.2 && !in_context => *c = (node.to_string(), inst.memory.start, false),
            Some(_) => {}
            None => out.push((node.to_string(), inst.memory.start, in_context)),
        }
    }
    out.into_iter().map(|(n, m, _)| (n, m)).collect()
}

/// A boolean port's value in `values` (false where the slot is missing).
pub(super) fn read_bool(values: &[f32], port: &WatchedPort) -> bool {
    values.get(port.slot as usize).is_some_and(|v| *v > 0.5)
}

fn read(values: &[f32], slot: Slot, t: PortType) -> PortValue {
    let s = slot as usize;
    let at = |k: usize| values.get(s + k).copied().unwrap_or(0.0);
    match t {
        PortType::Bool => PortValue::Bool(at(0) > 0.5),
        PortType::Vec3 => PortValue::Vec3([at(0), at(1), at(2)]),
        PortType::Scalar | PortType::Any => PortValue::Scalar(at(0)),
    }
}
