//! Node types, one family per file. Each family declares its catalog specs, turns a node's
//! params into a [`Configured`] node, and evaluates its compiled [`Kernel`]s.

pub(crate) mod arith;
pub(crate) mod body;
pub(crate) mod constant;
pub(crate) mod descriptor;
pub(crate) mod feedback;
pub(crate) mod input;
pub(crate) mod logic;
pub(crate) mod output;
pub(crate) mod terrain;
pub(crate) mod timing;
pub(crate) mod trajectory;
pub(crate) mod vector;

use crate::character::CharacterDef;
use crate::control::ControlTargets;
use crate::physics::Sensors;

use super::catalog::{NodeSpec, ParamKind, ParamSpec, PortSpec};
use super::channels::Channel;
use super::params::Params;
use super::types::{PortType, Slot};

/// What one evaluation step reads and writes.
pub(crate) struct Frame<'a> {
    /// Port values (see [`PortType::slots`]).
    pub v: &'a mut [f32],
    /// Private node memory (previous values, edge times).
    pub mem: &'a mut [f32],
    /// Controller time of this frame (seconds since reset).
    pub time: f32,
    /// Current values of the graph's inputs (see [`input`]).
    pub inputs: &'a [f32],
    pub sensors: &'a Sensors,
    pub targets: &'a mut ControlTargets,
}

/// Where one node instance reads and writes, resolved at compile time.
#[derive(Debug, Clone, Default)]
pub(crate) struct Io {
    /// Per input port (catalog order): the source slots (defaults already filled in).
    pub inputs: Vec<Vec<Slot>>,
    /// Per output port (catalog order): the first slot.
    pub outputs: Vec<Slot>,
    /// First memory slot of this instance.
    pub mem: Slot,
    /// Context slots `[start, length, phase]` when the instance runs inside a modulation
    /// interval; `None` in controller time.
    pub ctx: Option<Slot>,
    /// Modulation only: context slots it drives for its high and low inputs.
    pub contexts: [Option<Slot>; 2],
    /// Modulation only: interval length to assume for high and low before one is measured.
    pub natural: [f32; 2],
    /// Input node only: its place in the plan's list of inputs.
    pub input: u32,
}

impl Io {
    /// The single source of input `port`.
    pub fn one(&self, port: usize) -> Slot {
        self.inputs
            .get(port)
            .and_then(|s| s.first())
            .copied()
            .unwrap_or(0)
    }
    /// All sources of input `port`.
    pub fn all(&self, port: usize) -> Box<[Slot]> {
        self.inputs
            .get(port)
            .cloned()
            .unwrap_or_default()
            .into_boxed_slice()
    }
    /// First slot of output `port`.
    pub fn out(&self, port: usize) -> Slot {
        self.outputs.get(port).copied().unwrap_or(0)
    }
}

/// Builds an instance's kernels from its slots.
pub(crate) type Builder = Box<dyn Fn(&Io) -> Vec<Kernel>>;

/// A node whose params have been read and checked.
pub(crate) struct Configured {
    /// Makes the kernels of one instance (modulation makes two: its clock and its select).
    pub build: Builder,
    /// Memory slots per instance.
    pub memory: usize,
    /// Output node: the type its `in` port takes (from its channels).
    pub input_type: Option<PortType>,
    /// Trajectories: their duration (for a modulation's first interval guess).
    pub duration: Option<f32>,
    /// Output node: the channels it drives.
    pub channels: Vec<Channel>,
    /// Input node: its name, range and default.
    pub input: Option<input::InputDef>,
}

impl Configured {
    /// A stateless node with one kernel.
    pub fn simple(build: impl Fn(&Io) -> Kernel + 'static) -> Self {
        Self::kernels(move |io| vec![build(io)])
    }
    /// A stateless node with several kernels (one per output, say).
    pub fn kernels(build: impl Fn(&Io) -> Vec<Kernel> + 'static) -> Self {
        Self {
            build: Box::new(build),
            memory: 0,
            input_type: None,
            duration: None,
            channels: Vec::new(),
            input: None,
        }
    }
    /// A node with `memory` private slots.
    pub fn with_memory(mut self, memory: usize) -> Self {
        self.memory = memory;
        self
    }
}

/// Every compiled operation.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    Constant(constant::Kernel),
    Trajectory(trajectory::Kernel),
    Arith(arith::Kernel),
    Logic(logic::Kernel),
    Timing(timing::Kernel),
    Vector(vector::Kernel),
    Feedback(feedback::Kernel),
    Terrain(terrain::Kernel),
    Descriptor(descriptor::Kernel),
    Output(output::Kernel),
    Input(input::Kernel),
}

impl Kernel {
    /// Run one operation.
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        match self {
            Kernel::Constant(k) => k.eval(f),
            Kernel::Trajectory(k) => k.eval(f),
            Kernel::Arith(k) => k.eval(f),
            Kernel::Logic(k) => k.eval(f),
            Kernel::Timing(k) => k.eval(f),
            Kernel::Vector(k) => k.eval(f),
            Kernel::Feedback(k) => k.eval(f),
            Kernel::Terrain(k) => k.eval(f),
            Kernel::Descriptor(k) => k.eval(f),
            Kernel::Output(k) => k.eval(f),
            Kernel::Input(k) => k.eval(f),
        }
    }
}

/// The type name of template instances.
pub(crate) const TEMPLATE_TYPE: &str = "template";

/// Every node type of the catalog.
pub(crate) fn specs() -> Vec<NodeSpec> {
    let mut all = Vec::new();
    all.extend(constant::specs());
    all.extend(body::specs());
    all.extend(input::specs());
    all.extend(trajectory::specs());
    all.extend(arith::specs());
    all.extend(logic::specs());
    all.extend(timing::specs());
    all.extend(vector::specs());
    all.extend(feedback::specs());
    all.extend(terrain::specs());
    all.extend(descriptor::specs());
    all.extend(output::specs());
    all.push(spec(
        TEMPLATE_TYPE,
        "template",
        "an instance of a template of this file; its ports are the template's inputs and outputs",
        vec![],
        vec![],
        vec![ParamSpec::structured(
            "template",
            ParamKind::Text,
            serde_json::Value::Null,
            "id of the template in this file's \"templates\"",
        )],
    ));
    all
}

/// Read the params of a node of type `type_name`; `None` if the type is unknown.
pub(crate) fn configure(
    type_name: &str,
    p: &mut Params,
    character: &CharacterDef,
) -> Option<Configured> {
    constant::configure(type_name, p)
        .or_else(|| body::configure(type_name, character))
        .or_else(|| input::configure(type_name, p))
        .or_else(|| trajectory::configure(type_name, p))
        .or_else(|| arith::configure(type_name, p))
        .or_else(|| logic::configure(type_name, p))
        .or_else(|| timing::configure(type_name, p))
        .or_else(|| vector::configure(type_name, p))
        .or_else(|| feedback::configure(type_name, p, character))
        .or_else(|| terrain::configure(type_name, p, character))
        .or_else(|| descriptor::configure(type_name, p))
        .or_else(|| output::configure(type_name, p, character))
}

/// Shorthand for a spec.
pub(crate) fn spec(
    type_name: &'static str,
    category: &'static str,
    doc: &'static str,
    inputs: Vec<PortSpec>,
    outputs: Vec<PortSpec>,
    params: Vec<ParamSpec>,
) -> NodeSpec {
    NodeSpec {
        type_name,
        category,
        doc,
        inputs,
        outputs,
        params,
        time_dependent: false,
    }
}

/// Write a boolean whose interval start is the time it last changed (end unknown: +inf).
#[inline]
pub(crate) fn write_tracked_bool(f: &mut Frame, out: Slot, mem: Slot, value: bool) {
    let (o, m) = (out as usize, mem as usize);
    let x = if value { 1.0 } else { 0.0 };
    if f.mem[m] != x {
        // Also true on the first frame, when memory is NaN.
        f.mem[m] = x;
        f.v[o + 1] = f.time;
    }
    f.v[o] = x;
    f.v[o + 2] = f32::INFINITY;
}
