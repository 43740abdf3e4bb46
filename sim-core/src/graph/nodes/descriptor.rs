//! Motion descriptors (paper section 7): running measures of the motion since reset, read
//! at the end of a rollout by the sampler (and live by the editor). Each node remembers
//! the state of its first frame in its memory (NaN until then), so "since the start" means
//! since the first frame the node was evaluated.

use super::{spec, write_tracked_bool, Configured, Frame, Kernel as Any};
use crate::graph::catalog::{NodeSpec, ParamSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;
use crate::physics::Sensors;

pub(crate) fn specs() -> Vec<NodeSpec> {
    vec![
        spec(
            "travel",
            "descriptor",
            "how far and how fast the COM moved since the start, in the starting heading frame",
            vec![],
            vec![
                PortSpec::scalar("distance", "horizontal distance from the start (m)"),
                PortSpec::scalar("forward", "displacement along the starting heading (m)"),
                PortSpec::scalar("lateral", "displacement to the starting left (m)"),
                PortSpec::scalar("speed", "distance / elapsed time (m/s)"),
                PortSpec::scalar("turn", "heading change since the start (radians, left +)"),
            ],
            vec![],
        ),
        spec(
            "jump",
            "descriptor",
            "jump measures: how far the feet moved forward, how high the COM rose, time in the air",
            vec![],
            vec![
                PortSpec::scalar(
                    "distance",
                    "forward displacement of the feet midpoint since the start (m)",
                ),
                PortSpec::scalar("height", "highest rise of the COM above its start (m)"),
                PortSpec::scalar(
                    "air_time",
                    "time with no foot on the ground: each airborne frame adds the time since the frame before (s)",
                ),
                PortSpec::boolean("airborne", "no foot touches the ground now"),
            ],
            vec![],
        ),
        spec(
            "step_height",
            "descriptor",
            "highest lift of either foot above its starting height so far",
            vec![],
            vec![PortSpec::scalar("max", "highest foot lift (m)")],
            vec![],
        ),
        spec(
            "effort",
            "descriptor",
            "tracking effort: the total joint torque per frame, averaged and summed since the start",
            vec![],
            vec![
                PortSpec::scalar("mean", "mean total joint torque per frame (N m)"),
                PortSpec::scalar("total", "integral of the total joint torque (N m s)"),
            ],
            vec![],
        ),
        spec(
            "balanced",
            "descriptor",
            "statically balanced: both feet down, the COM slow and above the middle of the feet",
            vec![],
            vec![
                PortSpec::boolean("out", "balanced now"),
                PortSpec::scalar(
                    "offset",
                    "horizontal distance from the COM to the feet midpoint (m)",
                ),
                PortSpec::scalar("speed", "horizontal COM speed (m/s)"),
            ],
            vec![
                ParamSpec::number(
                    "max_offset",
                    0.13,
                    0.0,
                    10.0,
                    "largest COM-to-feet distance that counts as balanced (m)",
                ),
                ParamSpec::number(
                    "max_speed",
                    0.2,
                    0.0,
                    100.0,
                    "largest horizontal COM speed that counts as balanced (m/s)",
                ),
            ],
        ),
        spec(
            "ever",
            "descriptor",
            "latch: true from the first frame its input was true (e.g. a bad contact happened)",
            vec![PortSpec::boolean("in", "the condition")],
            vec![PortSpec::boolean("out", "the input has been true at some frame")],
            vec![],
        ),
    ]
}

pub(crate) fn configure(type_name: &str, p: &mut Params) -> Option<Configured> {
    let d = |k: Kernel| Any::Descriptor(k);
    let c = match type_name {
        "travel" => Configured::simple(move |io| {
            d(Kernel::Travel {
                outs: [io.out(0), io.out(1), io.out(2), io.out(3), io.out(4)],
                mem: io.mem,
            })
        })
        .with_memory(4),
        "jump" => Configured::simple(move |io| {
            d(Kernel::Jump {
                outs: [io.out(0), io.out(1), io.out(2), io.out(3)],
                mem: io.mem,
            })
        })
        .with_memory(8),
        "step_height" => Configured::simple(move |io| {
            d(Kernel::StepHeight {
                out: io.out(0),
                mem: io.mem,
            })
        })
        .with_memory(4),
        "effort" => Configured::simple(move |io| {
            d(Kernel::Effort {
                outs: [io.out(0), io.out(1)],
                mem: io.mem,
            })
        })
        .with_memory(4),
        "balanced" => {
            let (max_offset, max_speed) = (p.number("max_offset"), p.number("max_speed"));
            Configured::simple(move |io| {
                d(Kernel::Balanced {
                    outs: [io.out(0), io.out(1), io.out(2)],
                    max_offset,
                    max_speed,
                    mem: io.mem,
                })
            })
            .with_memory(1)
        }
        "ever" => Configured::simple(move |io| {
            d(Kernel::Ever {
                input: io.one(0),
                out: io.out(0),
                mem: io.mem,
            })
        })
        .with_memory(2),
        _ => return None,
    };
    Some(c)
}

/// Compiled descriptors. `mem` is the first of the node's memory slots.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    /// mem: start COM x, z, start heading, start time.
    Travel { outs: [Slot; 5], mem: Slot },
    /// mem: start feet x, z, start COM y, heading, max rise, air time, last time, airborne.
    Jump { outs: [Slot; 4], mem: Slot },
    /// mem: start height of foot 0 and 1, highest lift, started flag.
    StepHeight { out: Slot, mem: Slot },
    /// mem: torque sum, frame count, last time, integral.
    Effort { outs: [Slot; 2], mem: Slot },
    Balanced {
        outs: [Slot; 3],
        max_offset: f32,
        max_speed: f32,
        mem: Slot,
    },
    /// mem: latched value, tracked-bool memory.
    Ever { input: Slot, out: Slot, mem: Slot },
}

/// Midpoint of the feet (world), or the COM's ground point for a character without feet.
fn feet_midpoint(s: &Sensors) -> [f32; 3] {
    if s.feet.is_empty() {
        return [s.com[0], 0.0, s.com[2]];
    }
    let n = s.feet.len() as f32;
    let mut m = [0.0f32; 3];
    for f in &s.feet {
        for (k, c) in m.iter_mut().enumerate() {
            *c += f.position[k] / n;
        }
    }
    m
}

/// World displacement `(dx, dz)` as (forward, left) in a frame with heading `h`.
fn in_heading(dx: f32, dz: f32, h: f32) -> (f32, f32) {
    let (s, c) = (libm::sinf(h), libm::cosf(h));
    (dx * s + dz * c, dx * c - dz * s)
}

/// Wrap an angle difference into (-pi, pi].
fn wrap(a: f32) -> f32 {
    let tau = std::f32::consts::TAU;
    let w = a - tau * (a / tau).round();
    if w <= -std::f32::consts::PI {
        w + tau
    } else {
        w
    }
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        let s = f.sensors;
        match *self {
            Kernel::Travel { outs, mem } => {
                let m = mem as usize;
                if f.mem[m].is_nan() {
                    f.mem[m..m + 4].copy_from_slice(&[s.com[0], s.com[2], s.heading, f.time]);
                }
                let (dx, dz) = (s.com[0] - f.mem[m], s.com[2] - f.mem[m + 1]);
                let distance = (dx * dx + dz * dz).sqrt();
                let (forward, lateral) = in_heading(dx, dz, f.mem[m + 2]);
                let elapsed = f.time - f.mem[m + 3];
                let speed = if elapsed > 0.0 {
                    distance / elapsed
                } else {
                    0.0
                };
                let turn = wrap(s.heading - f.mem[m + 2]);
                for (o, x) in outs.iter().zip([distance, forward, lateral, speed, turn]) {
                    f.v[*o as usize] = x;
                }
            }
            Kernel::Jump { outs, mem } => {
                let m = mem as usize;
                let mid = feet_midpoint(s);
                if f.mem[m].is_nan() {
                    f.mem[m..m + 8].copy_from_slice(&[
                        mid[0],
                        mid[2],
                        s.com[1],
                        s.heading,
                        0.0,
                        0.0,
                        f.time,
                        f32::NAN,
                    ]);
                }
                let airborne = !s.feet.is_empty() && s.feet.iter().all(|c| !c.in_contact);
                if airborne {
                    f.mem[m + 5] += (f.time - f.mem[m + 6]).max(0.0);
                }
                f.mem[m + 6] = f.time;
                f.mem[m + 4] = f.mem[m + 4].max(s.com[1] - f.mem[m + 2]);
                let (forward, _) =
                    in_heading(mid[0] - f.mem[m], mid[2] - f.mem[m + 1], f.mem[m + 3]);
                f.v[outs[0] as usize] = forward;
                f.v[outs[1] as usize] = f.mem[m + 4];
                f.v[outs[2] as usize] = f.mem[m + 5];
                write_tracked_bool(f, outs[3], mem + 7, airborne);
            }
            Kernel::StepHeight { out, mem } => {
                let m = mem as usize;
                let height = |k: usize| s.feet.get(k).map_or(0.0, |c| c.position[1]);
                if f.mem[m + 3].is_nan() {
                    f.mem[m..m + 4].copy_from_slice(&[height(0), height(1), 0.0, 1.0]);
                }
                let lift = (0..s.feet.len().min(2))
                    .map(|k| height(k) - f.mem[m + k])
                    .fold(0.0f32, f32::max);
                f.mem[m + 2] = f.mem[m + 2].max(lift);
                f.v[out as usize] = f.mem[m + 2];
            }
            Kernel::Effort { outs, mem } => {
                let m = mem as usize;
                if f.mem[m].is_nan() {
                    f.mem[m..m + 4].copy_from_slice(&[0.0, 0.0, f.time, 0.0]);
                }
                // The integral steps from the previous frame's time; the first frame adds 0.
                let dt = (f.time - f.mem[m + 2]).max(0.0);
                f.mem[m] += s.total_torque;
                f.mem[m + 1] += 1.0;
                f.mem[m + 2] = f.time;
                f.mem[m + 3] += s.total_torque * dt;
                f.v[outs[0] as usize] = f.mem[m] / f.mem[m + 1];
                f.v[outs[1] as usize] = f.mem[m + 3];
            }
            Kernel::Balanced {
                outs,
                max_offset,
                max_speed,
                mem,
            } => {
                let mid = feet_midpoint(s);
                let (ox, oz) = (s.com[0] - mid[0], s.com[2] - mid[2]);
                let offset = (ox * ox + oz * oz).sqrt();
                let (vx, vz) = (s.com_velocity[0], s.com_velocity[2]);
                let speed = (vx * vx + vz * vz).sqrt();
                let planted = !s.feet.is_empty() && s.feet.iter().all(|c| c.in_contact);
                let ok = planted && offset <= max_offset && speed <= max_speed;
                f.v[outs[1] as usize] = offset;
                f.v[outs[2] as usize] = speed;
                write_tracked_bool(f, outs[0], mem, ok);
            }
            Kernel::Ever { input, out, mem } => {
                let m = mem as usize;
                let now = f.v[input as usize] > 0.5;
                let latched = now || f.mem[m] == 1.0;
                f.mem[m] = if latched { 1.0 } else { 0.0 };
                write_tracked_bool(f, out, mem + 1, latched);
            }
        }
    }
}
