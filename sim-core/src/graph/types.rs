//! Port types and port values.

use serde::Serialize;

/// The type of a node port. Values live in `f32` slots: a scalar takes one, a vec3 three,
/// a boolean three (value 0/1, start and end of the current interval in controller time;
/// see docs/graph-format.md "Timing").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, ts_rs::TS)]
#[serde(rename_all = "lowercase")]
pub enum PortType {
    /// One number.
    Scalar,
    /// A boolean / step signal (true = high). Accepted wherever a scalar is (as 0 or 1).
    Bool,
    /// Three numbers (x, y, z).
    Vec3,
    /// Only on the output node's input: the type of the channels it drives.
    Any,
}

impl PortType {
    /// Number of `f32` slots a value of this type occupies.
    pub fn slots(self) -> usize {
        match self {
            PortType::Scalar => 1,
            PortType::Bool | PortType::Vec3 => 3,
            PortType::Any => 0,
        }
    }

    /// Whether an input of this type accepts a value of type `from`.
    pub fn accepts(self, from: PortType) -> bool {
        self == from
            || self == PortType::Any
            || (self == PortType::Scalar && from == PortType::Bool)
    }

    /// Lower-case name, as in the catalog.
    pub fn name(self) -> &'static str {
        match self {
            PortType::Scalar => "scalar",
            PortType::Bool => "bool",
            PortType::Vec3 => "vec3",
            PortType::Any => "any",
        }
    }
}

/// The current value of one port, for the editor's live view.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
#[serde(untagged)]
pub enum PortValue {
    Scalar(f32),
    Bool(bool),
    Vec3([f32; 3]),
}

/// Index of a value slot inside a [`super::PlanState`].
pub(crate) type Slot = u32;
