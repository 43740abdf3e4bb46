//! `body_scale`: the loaded character's size and mass relative to the shipped humanoid, as
//! factors a graph multiplies its heights, reaches and gains by, so one graph fits
//! characters of many sizes (see `character::BodyScale` for the rule). Fixed for a compiled
//! plan: a character swap recompiles the graph.

use super::{constant, spec, Configured, Kernel as Any};
use crate::character::{BodyScale, CharacterDef};
use crate::graph::catalog::{NodeSpec, PortSpec};

/// The node type.
pub(crate) const BODY_SCALE: &str = "body_scale";

/// Output ports, in catalog order, with the factor each reads.
const PORTS: [(&str, &str, fn(&BodyScale) -> f32); 9] = [
    (
        "length",
        "leg length over the humanoid's: multiply heights, offsets and reaches (m)",
        |s| s.length,
    ),
    ("mass", "total mass over the humanoid's", |s| s.mass),
    ("time", "sqrt(length): multiply durations (s)", |s| s.time),
    (
        "torque_gain",
        "mass x length: multiply stiffness in N m/rad (torso gains)",
        |s| s.torque_gain,
    ),
    (
        "torque_damping",
        "mass x length x time: multiply damping in N m s/rad",
        |s| s.torque_damping,
    ),
    (
        "force_gain",
        "mass / length: multiply stiffness in N/m (hand and foot forces)",
        |s| s.force_gain,
    ),
    (
        "force_damping",
        "mass / time: multiply damping in N s/m",
        |s| s.force_damping,
    ),
    (
        "accel_gain",
        "1 / length: multiply gains in 1/s^2 (COM and root force kp)",
        |s| s.accel_gain,
    ),
    (
        "accel_damping",
        "1 / time: multiply gains in 1/s (COM and root force kd)",
        |s| s.accel_damping,
    ),
];

pub(crate) fn specs() -> Vec<NodeSpec> {
    vec![spec(
        BODY_SCALE,
        "source",
        "the character's size and mass relative to the shipped humanoid (each factor is 1 for it): multiply a graph's heights, reaches and gains by these so it fits characters of other sizes (Froude scaling)",
        vec![],
        PORTS
            .iter()
            .map(|(name, doc, _)| PortSpec::scalar(name, doc))
            .collect(),
        vec![],
    )]
}

pub(crate) fn configure(type_name: &str, character: &CharacterDef) -> Option<Configured> {
    if type_name != BODY_SCALE {
        return None;
    }
    let scale = BodyScale::of(character);
    let values: Vec<f32> = PORTS.iter().map(|(_, _, read)| read(&scale)).collect();
    Some(Configured::kernels(move |io| {
        values
            .iter()
            .enumerate()
            .map(|(port, &value)| {
                Any::Constant(constant::Kernel::Scalar {
                    out: io.out(port),
                    value,
                })
            })
            .collect()
    }))
}
