//! Time nodes (paper section 6.1): modulation and switch, plus the clock and a smoother.

use super::{spec, Configured, Frame, Io, Kernel as Any};
use crate::graph::catalog::{NodeSpec, ParamSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;

/// Type name of the modulation node (the compiler gives it time contexts).
pub(crate) const MODULATION: &str = "modulation";
/// Input port indices of the modulation node.
pub(crate) const MOD_STEP: usize = 0;
pub(crate) const MOD_HIGH: usize = 1;
pub(crate) const MOD_LOW: usize = 2;

pub(crate) fn specs() -> Vec<NodeSpec> {
    let mut modulation = spec(
        MODULATION,
        "timing",
        "time-scales input high to fill each high step of the step input, and input low each low step",
        vec![
            PortSpec::boolean("step", "the step function whose intervals are filled"),
            PortSpec::scalar("high", "played across each high interval"),
            PortSpec::scalar("low", "played across each low interval (unconnected: 0)").optional(0.0),
        ],
        vec![
            PortSpec::scalar("out", "high's value in high steps, low's in low steps"),
            PortSpec::scalar("phase", "how far through the current interval, 0 to 1"),
        ],
        vec![],
    );
    modulation.time_dependent = true;
    let mut clock = spec(
        "clock",
        "timing",
        "controller time and phase; inside a modulation interval: time since the interval began and its phase",
        vec![],
        vec![PortSpec::scalar("time", "seconds"), PortSpec::scalar("phase", "0 to 1: time / period (wrapped), or the interval's phase")],
        vec![ParamSpec::number("period", 1.0, 0.001, 3600.0, "period of the phase in controller time (s)")],
    );
    clock.time_dependent = true;
    vec![
        modulation,
        spec(
            "switch",
            "timing",
            "outputs high while the step is high, low otherwise",
            vec![
                PortSpec::boolean("step", "selects the input"),
                PortSpec::scalar("high", "value while the step is high"),
                PortSpec::scalar("low", "value while the step is low (unconnected: 0)")
                    .optional(0.0),
            ],
            vec![PortSpec::scalar("out", "the selected value")],
            vec![],
        ),
        clock,
        spec(
            "smooth",
            "timing",
            "first-order low-pass filter of its input (keeps its value across hot swaps)",
            vec![PortSpec::scalar("in", "the value to smooth")],
            vec![PortSpec::scalar("out", "the smoothed value")],
            vec![ParamSpec::number(
                "time_constant",
                0.1,
                0.0,
                60.0,
                "seconds to cover 63% of a step (0: no smoothing)",
            )],
        ),
        spec(
            "integrate",
            "timing",
            "running integral of its input over controller time, clamped, or wrapped round like an angle (e.g. a COM error into a posture offset, a turn rate into a heading; keeps its value across hot swaps)",
            vec![PortSpec::scalar("in", "the rate to integrate (per second)")],
            vec![PortSpec::scalar("out", "the integral")],
            vec![
                ParamSpec::number("min", -1.0, -1e6, 1e6, "lower bound of the integral"),
                ParamSpec::number("max", 1.0, -1e6, 1e6, "upper bound of the integral"),
                ParamSpec::boolean(
                    "wrap",
                    false,
                    "wrap round from max to min (an angle: min -3.14159, max 3.14159) instead of stopping at the bounds",
                ),
            ],
        ),
    ]
}

pub(crate) fn configure(type_name: &str, p: &mut Params) -> Option<Configured> {
    let t = |k: Kernel| Any::Timing(k);
    let c = match type_name {
        MODULATION => Configured {
            build: Box::new(move |io: &Io| {
                vec![
                    t(Kernel::ModulationClock {
                        step: io.one(MOD_STEP),
                        mem: io.mem,
                        contexts: io.contexts,
                        natural: io.natural,
                        phase_out: io.out(1),
                    }),
                    t(Kernel::Switch {
                        step: io.one(MOD_STEP),
                        high: io.one(MOD_HIGH),
                        low: io.one(MOD_LOW),
                        out: io.out(0),
                    }),
                ]
            }),
            memory: 4,
            input_type: None,
            duration: None,
            channels: Vec::new(),
            input: None,
        },
        "switch" => Configured::simple(move |io| {
            t(Kernel::Switch {
                step: io.one(0),
                high: io.one(1),
                low: io.one(2),
                out: io.out(0),
            })
        }),
        "clock" => {
            let period = p.number("period");
            Configured::simple(move |io| {
                t(Kernel::Clock {
                    ctx: io.ctx,
                    period,
                    time: io.out(0),
                    phase: io.out(1),
                })
            })
        }
        "smooth" => {
            let tau = p.number("time_constant");
            Configured::simple(move |io| {
                t(Kernel::Smooth {
                    input: io.one(0),
                    tau,
                    out: io.out(0),
                    mem: io.mem,
                })
            })
            .with_memory(1)
        }
        "integrate" => {
            let (lo, hi, wrap) = (p.number("min"), p.number("max"), p.boolean("wrap"));
            if lo > hi {
                p.fail("min", format!("min ({lo}) must not exceed max ({hi})"));
            }
            if wrap && lo >= hi {
                p.fail(
                    "wrap",
                    format!("wrapping needs min ({lo}) below max ({hi})"),
                );
            }
            Configured::simple(move |io| {
                t(Kernel::Integrate {
                    input: io.one(0),
                    bounds: [lo, hi.max(lo)],
                    wrap: wrap && lo < hi,
                    out: io.out(0),
                    mem: io.mem,
                })
            })
            .with_memory(1)
        }
        _ => return None,
    };
    Some(c)
}

/// Compiled time nodes.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    /// Runs before the modulation's inputs: measures the step's interval and sets the
    /// contexts `[start, length, phase]` of the side that is active.
    /// Memory: `[previous value, previous start, measured high length, measured low length]`.
    ModulationClock {
        step: Slot,
        mem: Slot,
        contexts: [Option<Slot>; 2],
        natural: [f32; 2],
        phase_out: Slot,
    },
    /// Selects `high` or `low` by the step (the modulation's second half, and the switch).
    Switch {
        step: Slot,
        high: Slot,
        low: Slot,
        out: Slot,
    },
    Clock {
        ctx: Option<Slot>,
        period: f32,
        time: Slot,
        phase: Slot,
    },
    /// Memory: `[time of the previous frame]`.
    Smooth {
        input: Slot,
        tau: f32,
        out: Slot,
        mem: Slot,
    },
    /// Memory: `[time of the previous frame]`; the integral lives in the output slot.
    Integrate {
        input: Slot,
        bounds: [f32; 2],
        /// Wrap round within `bounds` (an angle) instead of clamping.
        wrap: bool,
        out: Slot,
        mem: Slot,
    },
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        match self {
            Kernel::ModulationClock {
                step,
                mem,
                contexts,
                natural,
                phase_out,
            } => {
                let (s, m) = (*step as usize, *mem as usize);
                let high = f.v[s] > 0.5;
                let (start, end) = (f.v[s + 1], f.v[s + 2]);
                let value = if high { 1.0 } else { 0.0 };
                let prev = f.mem[m];
                if prev.is_nan() {
                    f.mem[m] = value;
                    f.mem[m + 1] = start;
                } else if prev != value {
                    let measured = start - f.mem[m + 1];
                    if measured > 0.0 {
                        f.mem[m + 2 + if prev > 0.5 { 0 } else { 1 }] = measured;
                    }
                    f.mem[m] = value;
                    f.mem[m + 1] = start;
                }
                let side = if high { 0 } else { 1 };
                let length = if end.is_finite() && end > start {
                    end - start
                } else {
                    let measured = f.mem[m + 2 + side];
                    if measured > 0.0 {
                        measured
                    } else {
                        natural[side]
                    }
                };
                let phase = ((f.time - start) / length).clamp(0.0, 1.0);
                let phase = if phase.is_nan() { 0.0 } else { phase };
                if let Some(c) = contexts[side] {
                    let c = c as usize;
                    f.v[c] = start;
                    f.v[c + 1] = length;
                    f.v[c + 2] = phase;
                }
                f.v[*phase_out as usize] = phase;
            }
            Kernel::Switch {
                step,
                high,
                low,
                out,
            } => {
                let src = if f.v[*step as usize] > 0.5 { high } else { low };
                f.v[*out as usize] = f.v[*src as usize];
            }
            Kernel::Clock {
                ctx,
                period,
                time,
                phase,
            } => {
                let (t, p) = match ctx {
                    None => (f.time, crate::anim::cycle_phase(f.time, *period)),
                    Some(c) => {
                        let c = *c as usize;
                        let p = f.v[c + 2];
                        (p * f.v[c + 1], p)
                    }
                };
                f.v[*time as usize] = t;
                f.v[*phase as usize] = p;
            }
            Kernel::Smooth {
                input,
                tau,
                out,
                mem,
            } => {
                let (x, o, m) = (f.v[*input as usize], *out as usize, *mem as usize);
                let last = f.mem[m];
                let y = if last.is_nan() || *tau <= 0.0 {
                    x
                } else {
                    let dt = (f.time - last).max(0.0);
                    let a = 1.0 - libm::expf(-dt / tau);
                    let y = f.v[o] + (x - f.v[o]) * a;
                    if y.is_finite() {
                        y
                    } else {
                        x
                    }
                };
                f.v[o] = y;
                f.mem[m] = f.time;
            }
            Kernel::Integrate {
                input,
                bounds,
                wrap,
                out,
                mem,
            } => {
                let (x, o, m) = (f.v[*input as usize], *out as usize, *mem as usize);
                let last = f.mem[m];
                let dt = if last.is_nan() {
                    0.0
                } else {
                    (f.time - last).max(0.0)
                };
                let y = f.v[o] + if x.is_finite() { x * dt } else { 0.0 };
                f.v[o] = if !y.is_finite() {
                    0.0
                } else if *wrap {
                    let span = bounds[1] - bounds[0];
                    y - span * libm::floorf((y - bounds[0]) / span)
                } else {
                    y.clamp(bounds[0], bounds[1])
                };
                f.mem[m] = f.time;
            }
        }
    }
}
