//! Vec3 helpers: compose, split and mirror.

use super::{spec, Configured, Frame, Kernel as Any};
use crate::graph::catalog::{NodeSpec, ParamSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;

pub(crate) fn specs() -> Vec<NodeSpec> {
    vec![
        spec(
            "compose",
            "vector",
            "builds a vec3 from x, y, z (unconnected components are 0)",
            vec![
                PortSpec::scalar("x", "x component").optional(0.0),
                PortSpec::scalar("y", "y component").optional(0.0),
                PortSpec::scalar("z", "z component").optional(0.0),
            ],
            vec![PortSpec::vec3("out", "the vector")],
            vec![],
        ),
        spec(
            "split",
            "vector",
            "splits a vec3 into x, y, z",
            vec![PortSpec::vec3("in", "the vector")],
            vec![PortSpec::scalar("x", "x component"), PortSpec::scalar("y", "y component"), PortSpec::scalar("z", "z component")],
            vec![],
        ),
        spec(
            "mirror",
            "vector",
            "mirrors a vec3 across the sagittal plane: a position negates x, a rotation negates y and z",
            vec![PortSpec::vec3("in", "the vector")],
            vec![PortSpec::vec3("out", "the mirrored vector")],
            vec![ParamSpec::choice("of", "position", &["position", "rotation"], "what the vector is")],
        ),
    ]
}

pub(crate) fn configure(type_name: &str, p: &mut Params) -> Option<Configured> {
    let w = |k: Kernel| Any::Vector(k);
    let c = match type_name {
        "compose" => Configured::simple(move |io| {
            w(Kernel::Compose {
                x: io.one(0),
                y: io.one(1),
                z: io.one(2),
                out: io.out(0),
            })
        }),
        "split" => Configured::simple(move |io| {
            w(Kernel::Split {
                input: io.one(0),
                outs: [io.out(0), io.out(1), io.out(2)],
            })
        }),
        "mirror" => {
            let sign = if p.choice("of") == "rotation" {
                [1.0, -1.0, -1.0]
            } else {
                [-1.0, 1.0, 1.0]
            };
            Configured::simple(move |io| {
                w(Kernel::Scale {
                    input: io.one(0),
                    sign,
                    out: io.out(0),
                })
            })
        }
        _ => return None,
    };
    Some(c)
}

/// Compiled vector helpers.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    Compose {
        x: Slot,
        y: Slot,
        z: Slot,
        out: Slot,
    },
    Split {
        input: Slot,
        outs: [Slot; 3],
    },
    Scale {
        input: Slot,
        sign: [f32; 3],
        out: Slot,
    },
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        let v = &mut *f.v;
        match self {
            Kernel::Compose { x, y, z, out } => {
                let o = *out as usize;
                v[o] = v[*x as usize];
                v[o + 1] = v[*y as usize];
                v[o + 2] = v[*z as usize];
            }
            Kernel::Split { input, outs } => {
                for (k, o) in outs.iter().enumerate() {
                    v[*o as usize] = v[*input as usize + k];
                }
            }
            Kernel::Scale { input, sign, out } => {
                for k in 0..3 {
                    v[*out as usize + k] = sign[k] * v[*input as usize + k];
                }
            }
        }
    }
}
