//! Boolean nodes: invert (not), threshold, and, or.

use super::{spec, write_tracked_bool, Configured, Frame, Kernel as Any};
use crate::graph::catalog::{NodeSpec, ParamSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;

pub(crate) fn specs() -> Vec<NodeSpec> {
    let out = || vec![PortSpec::boolean("out", "the result")];
    vec![
        spec(
            "invert",
            "logic",
            "boolean not; keeps the interval, so a modulation of the inverted step stays exact",
            vec![PortSpec::boolean("in", "the step")],
            out(),
            vec![],
        ),
        spec(
            "threshold",
            "logic",
            "true while in > level (or in < level when below is set)",
            vec![PortSpec::scalar("in", "the value to test")],
            out(),
            vec![
                ParamSpec::number("level", 0.0, -1e6, 1e6, "the threshold"),
                ParamSpec::boolean("below", false, "true: test in < level instead"),
            ],
        ),
        spec(
            "and",
            "logic",
            "true while every input is true",
            vec![PortSpec::boolean("in", "the inputs").multiple()],
            out(),
            vec![],
        ),
        spec(
            "or",
            "logic",
            "true while any input is true",
            vec![PortSpec::boolean("in", "the inputs").multiple()],
            out(),
            vec![],
        ),
    ]
}

pub(crate) fn configure(type_name: &str, p: &mut Params) -> Option<Configured> {
    let l = |k: Kernel| Any::Logic(k);
    let c = match type_name {
        "invert" => Configured::simple(move |io| {
            l(Kernel::Invert {
                input: io.one(0),
                out: io.out(0),
            })
        }),
        "threshold" => {
            let (level, below) = (p.number("level"), p.boolean("below"));
            Configured::simple(move |io| {
                l(Kernel::Threshold {
                    input: io.one(0),
                    level,
                    below,
                    out: io.out(0),
                    mem: io.mem,
                })
            })
            .with_memory(1)
        }
        "and" => Configured::simple(move |io| {
            l(Kernel::All {
                ins: io.all(0),
                out: io.out(0),
                mem: io.mem,
            })
        })
        .with_memory(1),
        "or" => Configured::simple(move |io| {
            l(Kernel::AnyOf {
                ins: io.all(0),
                out: io.out(0),
                mem: io.mem,
            })
        })
        .with_memory(1),
        _ => return None,
    };
    Some(c)
}

/// Compiled boolean logic.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    Invert {
        input: Slot,
        out: Slot,
    },
    Threshold {
        input: Slot,
        level: f32,
        below: bool,
        out: Slot,
        mem: Slot,
    },
    All {
        ins: Box<[Slot]>,
        out: Slot,
        mem: Slot,
    },
    AnyOf {
        ins: Box<[Slot]>,
        out: Slot,
        mem: Slot,
    },
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        match self {
            Kernel::Invert { input, out } => {
                let (i, o) = (*input as usize, *out as usize);
                f.v[o] = if f.v[i] > 0.5 { 0.0 } else { 1.0 };
                f.v[o + 1] = f.v[i + 1];
                f.v[o + 2] = f.v[i + 2];
            }
            Kernel::Threshold {
                input,
                level,
                below,
                out,
                mem,
            } => {
                let x = f.v[*input as usize];
                let on = if *below { x < *level } else { x > *level };
                write_tracked_bool(f, *out, *mem, on);
            }
            Kernel::All { ins, out, mem } => {
                let on = ins.iter().all(|s| f.v[*s as usize] > 0.5);
                write_tracked_bool(f, *out, *mem, on);
            }
            Kernel::AnyOf { ins, out, mem } => {
                let on = ins.iter().any(|s| f.v[*s as usize] > 0.5);
                write_tracked_bool(f, *out, *mem, on);
            }
        }
    }
}
