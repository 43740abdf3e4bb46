//! Trajectory sources (paper section 5): Hermite splines, dense samples, step functions.
//!
//! In controller time they follow their loop mode; inside a modulation interval they are
//! read at `phase * duration`, which time-scales them to fill the interval.

use std::sync::Arc;

use serde_json::json;

use super::{spec, Configured, Frame, Kernel as Any};
use crate::anim::{DenseSamples, HermiteSpline, Interpolation, LoopMode, StepFunction, Trajectory};
use crate::graph::catalog::{NodeSpec, ParamKind, ParamSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;

fn timing_params() -> Vec<ParamSpec> {
    vec![
        ParamSpec::number(
            "duration",
            1.0,
            0.001,
            3600.0,
            "length of the trajectory in seconds",
        ),
        ParamSpec::choice(
            "mode",
            "loop",
            &LoopMode::NAMES,
            "loop: repeat; once: play then rest at 0 (false); hold: play then hold the last value",
        ),
    ]
}

pub(crate) fn specs() -> Vec<NodeSpec> {
    let mut spline = timing_params();
    spline.push(ParamSpec::structured(
        "points",
        ParamKind::SplinePoints,
        json!([{"t": 0.0, "v": 0.0}, {"t": 1.0, "v": 0.0}]),
        "control points {t, v, in?, out?, tangent?}; t in [0, duration] increasing; in/out are slopes per second (missing: from tangent); tangent: auto (default), linear, flat or step (hold until the next key)",
    ));
    let mut samples = timing_params();
    samples.push(ParamSpec::structured(
        "values",
        ParamKind::Numbers,
        json!([0.0, 0.0]),
        "values evenly spaced from t = 0 to t = duration",
    ));
    samples.push(ParamSpec::choice(
        "interpolation",
        "linear",
        &Interpolation::NAMES,
        "linear: between the two nearest values; nearest: the nearest value, exactly (values recorded once per frame)",
    ));
    let mut step = timing_params();
    step.push(ParamSpec::structured(
        "points",
        ParamKind::StepPoints,
        json!([{"t": 0.0, "v": 1}, {"t": 0.5, "v": 0}]),
        "points {t, v: 0 | 1}: the value from t until the next point",
    ));
    let mut all = vec![
        spec(
            "spline",
            "trajectory",
            "a Hermite spline through control points with tangents",
            vec![],
            vec![PortSpec::scalar("out", "the value")],
            spline,
        ),
        spec(
            "samples",
            "trajectory",
            "dense samples (e.g. mocap), linearly interpolated or the nearest",
            vec![],
            vec![PortSpec::scalar("out", "the value")],
            samples,
        ),
        spec(
            "step",
            "trajectory",
            "a step function of 0/1 points (stance state, gait phase)",
            vec![],
            vec![PortSpec::boolean(
                "out",
                "true while high; carries the exact interval for modulation",
            )],
            step,
        ),
    ];
    for s in &mut all {
        s.time_dependent = true;
    }
    all
}

fn mode(p: &mut Params) -> LoopMode {
    LoopMode::from_name(p.choice("mode")).unwrap_or_default()
}

/// A trajectory node's curve, as its params describe it.
pub(crate) enum Shape {
    Curve(Trajectory),
    Step(StepFunction),
}

impl Shape {
    pub fn duration(&self) -> f32 {
        match self {
            Shape::Curve(c) => c.duration().unwrap_or(1.0),
            Shape::Step(s) => s.duration(),
        }
    }
}

/// Read a trajectory node's params into its curve (compile and the editor's sampler share
/// this); `None` for other node types, `Err` with the reason when the points are bad.
pub(crate) fn shape(type_name: &str, p: &mut Params) -> Option<Result<Shape, String>> {
    if !matches!(type_name, "spline" | "samples" | "step") {
        return None;
    }
    let (d, m) = (p.number("duration"), mode(p));
    Some(match type_name {
        "spline" => {
            let points = p.spline_points("points");
            HermiteSpline::new(d, m, &points).map(|s| Shape::Curve(Trajectory::Hermite(s)))
        }
        "samples" => {
            let values = p.numbers("values");
            let i = Interpolation::from_name(p.choice("interpolation")).unwrap_or_default();
            DenseSamples::new(d, m, values)
                .map(|s| Shape::Curve(Trajectory::Dense(s.with_interpolation(i))))
        }
        _ => {
            let points = p.step_points("points");
            StepFunction::new(d, m, &points).map(Shape::Step)
        }
    })
}

/// Local time memory slot: where each instance notes the time it read its curve at (the
/// editor's playhead), NaN while the trajectory rests.
const CLOCK_MEMORY: usize = 1;

pub(crate) fn configure(type_name: &str, p: &mut Params) -> Option<Configured> {
    let made = shape(type_name, p)?;
    let configured = match made {
        Ok(Shape::Curve(t)) => {
            let d = t.duration();
            let t = Arc::new(t);
            let mut c = Configured::simple(move |io| {
                Any::Trajectory(Kernel::Curve {
                    t: t.clone(),
                    ctx: io.ctx,
                    out: io.out(0),
                    mem: io.mem,
                })
            });
            c.duration = d;
            c
        }
        Ok(Shape::Step(s)) => {
            let d = s.duration();
            let s = Arc::new(s);
            let mut c = Configured::simple(move |io| {
                Any::Trajectory(Kernel::Step {
                    f: s.clone(),
                    ctx: io.ctx,
                    out: io.out(0),
                    mem: io.mem,
                })
            });
            c.duration = Some(d);
            c
        }
        Err(e) => {
            if p.issues.is_empty() {
                p.fail("points", e);
            }
            Configured::simple(|io| {
                Any::Trajectory(Kernel::Curve {
                    t: Arc::new(Trajectory::Constant(0.0)),
                    ctx: None,
                    out: io.out(0),
                    mem: io.mem,
                })
            })
        }
    };
    Some(configured.with_memory(CLOCK_MEMORY))
}

/// Compiled trajectories. `ctx`: context slots `[start, length, phase]` or controller time.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    Curve {
        t: Arc<Trajectory>,
        ctx: Option<Slot>,
        out: Slot,
        mem: Slot,
    },
    Step {
        f: Arc<StepFunction>,
        ctx: Option<Slot>,
        out: Slot,
        mem: Slot,
    },
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        match self {
            Kernel::Curve { t, ctx, out, mem } => {
                let (value, tau) = match ctx {
                    None => (t.at_time(f.time), t.local_time(f.time)),
                    Some(c) => {
                        let phase = f.v[*c as usize + 2];
                        (t.at_phase(phase), t.phase_time(phase))
                    }
                };
                f.v[*out as usize] = value;
                f.mem[*mem as usize] = tau.unwrap_or(f32::NAN);
            }
            Kernel::Step {
                f: step,
                ctx,
                out,
                mem,
            } => {
                let o = *out as usize;
                let d = step.duration();
                let (value, start, end, tau) = match ctx {
                    None => {
                        let i = step.interval_at_time(f.time);
                        let tau = step.mode().local_time(f.time, d);
                        (i.value, i.start, i.end, tau)
                    }
                    Some(c) => {
                        let c = *c as usize;
                        let (c0, len, phase) = (f.v[c], f.v[c + 1], f.v[c + 2]);
                        let i = step.interval_at_phase(phase);
                        let scale = len / d;
                        let p = if phase.is_finite() {
                            phase.clamp(0.0, 1.0)
                        } else {
                            0.0
                        };
                        (
                            i.value,
                            c0 + i.start * scale,
                            c0 + i.end * scale,
                            Some(p * d),
                        )
                    }
                };
                f.mem[*mem as usize] = tau.unwrap_or(f32::NAN);
                f.v[o] = if value { 1.0 } else { 0.0 };
                f.v[o + 1] = start;
                f.v[o + 2] = end;
            }
        }
    }
}
