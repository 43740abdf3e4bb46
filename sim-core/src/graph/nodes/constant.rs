//! Constant sources: scalar, boolean and vec3 values set in the file.

use super::{spec, Configured, Frame, Kernel as Any};
use crate::graph::catalog::{NodeSpec, ParamKind, ParamSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;

/// Largest magnitude a constant may have.
pub(crate) const LIMIT: f64 = 1e6;

pub(crate) fn specs() -> Vec<NodeSpec> {
    vec![
        spec(
            "constant",
            "source",
            "a fixed number (gains, ratios, offsets, desired velocities)",
            vec![],
            vec![PortSpec::scalar("out", "the value")],
            vec![ParamSpec::number("value", 0.0, -LIMIT, LIMIT, "the value")],
        ),
        spec(
            "constant_bool",
            "source",
            "a fixed boolean (e.g. heading frame on, double support)",
            vec![],
            vec![PortSpec::boolean("out", "the value")],
            vec![ParamSpec::boolean("value", false, "the value")],
        ),
        spec(
            "constant_vec3",
            "source",
            "a fixed vector (x, y, z)",
            vec![],
            vec![PortSpec::vec3("out", "the vector")],
            vec![ParamSpec::structured(
                "value",
                ParamKind::Vec3,
                serde_json::json!([0.0, 0.0, 0.0]),
                "the vector",
            )],
        ),
    ]
}

pub(crate) fn configure(type_name: &str, p: &mut Params) -> Option<Configured> {
    let c = match type_name {
        "constant" => {
            let value = p.number("value");
            Configured::simple(move |io| {
                Any::Constant(Kernel::Scalar {
                    out: io.out(0),
                    value,
                })
            })
        }
        "constant_bool" => {
            let value = p.boolean("value");
            Configured::simple(move |io| {
                Any::Constant(Kernel::Bool {
                    out: io.out(0),
                    value,
                })
            })
        }
        "constant_vec3" => {
            let value = p.vec3("value");
            Configured::simple(move |io| {
                Any::Constant(Kernel::Vec3 {
                    out: io.out(0),
                    value,
                })
            })
        }
        _ => return None,
    };
    Some(c)
}

/// Compiled constants.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    Scalar { out: Slot, value: f32 },
    Bool { out: Slot, value: bool },
    Vec3 { out: Slot, value: [f32; 3] },
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        match *self {
            Kernel::Scalar { out, value } => f.v[out as usize] = value,
            Kernel::Bool { out, value } => {
                let o = out as usize;
                f.v[o] = if value { 1.0 } else { 0.0 };
                f.v[o + 1] = 0.0;
                f.v[o + 2] = f32::INFINITY;
            }
            Kernel::Vec3 { out, value } => {
                f.v[out as usize..out as usize + 3].copy_from_slice(&value)
            }
        }
    }
}
