//! Arithmetic operation nodes (paper section 6.1): addition and multiplication of any number
//! of inputs, and small helpers (subtract, angle_difference, gain, negate, abs, clamp, min, max,
//! mix).

use super::{spec, Configured, Frame, Kernel as Any};
use crate::graph::catalog::{NodeSpec, ParamSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;

const BIG: f64 = 1e6;

pub(crate) fn specs() -> Vec<NodeSpec> {
    let many = |doc| PortSpec::scalar("in", doc).multiple();
    let out = || vec![PortSpec::scalar("out", "the result")];
    let one = || vec![PortSpec::scalar("in", "the value")];
    vec![
        spec(
            "add",
            "operation",
            "adds any number of inputs",
            vec![many("values to add")],
            out(),
            vec![],
        ),
        spec(
            "multiply",
            "operation",
            "multiplies any number of inputs (e.g. a feedback value by a step)",
            vec![many("values to multiply")],
            out(),
            vec![],
        ),
        spec(
            "subtract",
            "operation",
            "a - b",
            vec![
                PortSpec::scalar("a", "minuend"),
                PortSpec::scalar("b", "subtrahend"),
            ],
            out(),
            vec![],
        ),
        spec(
            "angle_difference",
            "operation",
            "a - b as an angle: wrapped into -pi..pi (radians), the short way round (a heading error)",
            vec![
                PortSpec::scalar("a", "angle (radians), e.g. the desired heading"),
                PortSpec::scalar("b", "angle (radians), e.g. the heading"),
            ],
            out(),
            vec![],
        ),
        spec(
            "gain",
            "operation",
            "gain * in + offset (scale a trajectory or a feedback term)",
            one(),
            out(),
            vec![
                ParamSpec::number("gain", 1.0, -BIG, BIG, "factor"),
                ParamSpec::number("offset", 0.0, -BIG, BIG, "added after scaling"),
            ],
        ),
        spec(
            "negate",
            "operation",
            "-in (e.g. the right arm's inverted angle)",
            one(),
            out(),
            vec![],
        ),
        spec("abs", "operation", "|in|", one(), out(), vec![]),
        spec(
            "clamp",
            "operation",
            "limits in to [min, max]",
            one(),
            out(),
            vec![
                ParamSpec::number("min", -1.0, -BIG, BIG, "lower bound"),
                ParamSpec::number("max", 1.0, -BIG, BIG, "upper bound (>= min)"),
            ],
        ),
        spec(
            "min",
            "operation",
            "the smallest input",
            vec![many("values")],
            out(),
            vec![],
        ),
        spec(
            "max",
            "operation",
            "the largest input",
            vec![many("values")],
            out(),
            vec![],
        ),
        spec(
            "mix",
            "operation",
            "a (1 - t) + b t: blends a into b as t goes 0 to 1 (exactly a at 0, b at 1)",
            vec![
                PortSpec::scalar("a", "value at t = 0"),
                PortSpec::scalar("b", "value at t = 1"),
                PortSpec::scalar("t", "blend (bool: 0 or 1)"),
            ],
            out(),
            vec![],
        ),
    ]
}

pub(crate) fn configure(type_name: &str, p: &mut Params) -> Option<Configured> {
    let a = |k: Kernel| Any::Arith(k);
    let c = match type_name {
        "add" => Configured::simple(move |io| {
            a(Kernel::Sum {
                ins: io.all(0),
                out: io.out(0),
            })
        }),
        "multiply" => Configured::simple(move |io| {
            a(Kernel::Product {
                ins: io.all(0),
                out: io.out(0),
            })
        }),
        "min" => Configured::simple(move |io| {
            a(Kernel::Min {
                ins: io.all(0),
                out: io.out(0),
            })
        }),
        "max" => Configured::simple(move |io| {
            a(Kernel::Max {
                ins: io.all(0),
                out: io.out(0),
            })
        }),
        "subtract" => Configured::simple(move |io| {
            a(Kernel::Subtract {
                a: io.one(0),
                b: io.one(1),
                out: io.out(0),
            })
        }),
        "angle_difference" => Configured::simple(move |io| {
            a(Kernel::AngleDifference {
                a: io.one(0),
                b: io.one(1),
                out: io.out(0),
            })
        }),
        "gain" => {
            let (gain, offset) = (p.number("gain"), p.number("offset"));
            Configured::simple(move |io| {
                a(Kernel::Affine {
                    input: io.one(0),
                    gain,
                    offset,
                    out: io.out(0),
                })
            })
        }
        "negate" => Configured::simple(move |io| {
            a(Kernel::Affine {
                input: io.one(0),
                gain: -1.0,
                offset: 0.0,
                out: io.out(0),
            })
        }),
        "abs" => Configured::simple(move |io| {
            a(Kernel::Abs {
                input: io.one(0),
                out: io.out(0),
            })
        }),
        "clamp" => {
            let (lo, hi) = (p.number("min"), p.number("max"));
            if lo > hi {
                p.fail("max", format!("max ({hi}) is below min ({lo})"));
            }
            Configured::simple(move |io| {
                a(Kernel::Clamp {
                    input: io.one(0),
                    lo,
                    hi: hi.max(lo),
                    out: io.out(0),
                })
            })
        }
        "mix" => Configured::simple(move |io| {
            a(Kernel::Mix {
                a: io.one(0),
                b: io.one(1),
                t: io.one(2),
                out: io.out(0),
            })
        }),
        _ => return None,
    };
    Some(c)
}

/// Compiled arithmetic.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    Sum {
        ins: Box<[Slot]>,
        out: Slot,
    },
    Product {
        ins: Box<[Slot]>,
        out: Slot,
    },
    Min {
        ins: Box<[Slot]>,
        out: Slot,
    },
    Max {
        ins: Box<[Slot]>,
        out: Slot,
    },
    Subtract {
        a: Slot,
        b: Slot,
        out: Slot,
    },
    AngleDifference {
        a: Slot,
        b: Slot,
        out: Slot,
    },
    Affine {
        input: Slot,
        gain: f32,
        offset: f32,
        out: Slot,
    },
    Abs {
        input: Slot,
        out: Slot,
    },
    Clamp {
        input: Slot,
        lo: f32,
        hi: f32,
        out: Slot,
    },
    Mix {
        a: Slot,
        b: Slot,
        t: Slot,
        out: Slot,
    },
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        let v = &mut *f.v;
        let g = |s: &Slot| v[*s as usize];
        let (out, x) = match self {
            Kernel::Sum { ins, out } => (out, ins.iter().map(g).sum()),
            Kernel::Product { ins, out } => (out, ins.iter().map(g).product()),
            Kernel::Min { ins, out } => (out, ins.iter().map(g).fold(f32::INFINITY, f32::min)),
            Kernel::Max { ins, out } => (out, ins.iter().map(g).fold(f32::NEG_INFINITY, f32::max)),
            Kernel::Subtract { a, b, out } => (out, g(a) - g(b)),
            Kernel::AngleDifference { a, b, out } => (out, wrap_angle(g(a) - g(b))),
            Kernel::Affine {
                input,
                gain,
                offset,
                out,
            } => (out, gain * g(input) + offset),
            Kernel::Abs { input, out } => (out, g(input).abs()),
            Kernel::Clamp { input, lo, hi, out } => (out, g(input).clamp(*lo, *hi)),
            Kernel::Mix { a, b, t, out } => {
                // Not a + (b - a) t, which can miss b at t = 1 by a rounding: a blend of
                // tracked corrections must give each one exactly at its own setting.
                let (a, b, t) = (g(a), g(b), g(t));
                (out, a * (1.0 - t) + b * t)
            }
        };
        v[*out as usize] = x;
    }
}

/// `x` wrapped into `[-pi, pi)`; not finite stays not finite.
fn wrap_angle(x: f32) -> f32 {
    use core::f32::consts::{PI, TAU};
    x - TAU * libm::floorf((x + PI) / TAU)
}

#[cfg(test)]
mod tests {
    use super::wrap_angle;
    use core::f32::consts::PI;

    #[test]
    fn angles_wrap_the_short_way_round() {
        assert!((wrap_angle(0.3) - 0.3).abs() < 1e-6);
        assert!((wrap_angle(PI + 0.1) - (-PI + 0.1)).abs() < 1e-5);
        assert!((wrap_angle(-PI - 0.1) - (PI - 0.1)).abs() < 1e-5);
        assert!((wrap_angle(4.0 * PI + 0.2) - 0.2).abs() < 1e-5);
        assert!(wrap_angle(f32::NAN).is_nan());
    }
}
