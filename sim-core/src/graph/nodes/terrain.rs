//! Terrain feedback: the ground under each foot (where a foot on the ground touches it),
//! ahead of the swing foot and under the pelvis, from vertical rays against the world's
//! static terrain after the previous physics step (`physics::terrain`). Heights are world
//! heights (0 on the ground plane) and `rise` is the same height above the ground under the
//! pelvis, the height of the character frame that effector and root goals are relative to;
//! normals are in the character frame.

use super::feedback::{foot_param, foot_spec};
use super::{spec, Configured, Frame, Kernel as Any};
use crate::character::CharacterDef;
use crate::graph::catalog::{NodeSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;

fn ground_outputs() -> Vec<PortSpec> {
    vec![
        PortSpec::scalar("height", "height of the ground there (m, world; 0 on the flat ground)"),
        PortSpec::scalar(
            "rise",
            "that height above the ground under the pelvis, where the character frame is (m)",
        ),
        PortSpec::vec3(
            "normal",
            "upward normal of the ground there, in the character frame (x lateral, left +; y up; z forward)",
        ),
    ]
}

pub(crate) fn specs() -> Vec<NodeSpec> {
    vec![
        spec(
            "ground_under_foot",
            "feedback",
            "the ground one foot stands on: height (where its sole touches, or a ray cast down from its centre in the air), rise and normal",
            vec![],
            ground_outputs(),
            vec![foot_spec()],
        ),
        spec(
            "ground_ahead",
            "feedback",
            "the ground 0.3 m ahead of the swing foot (or of the pelvis, while the swing foot trails it) along the heading: height, rise and normal",
            vec![],
            ground_outputs(),
            vec![],
        ),
        spec(
            "ground_slope",
            "feedback",
            "the slope of the ground under the pelvis: along the heading and across it",
            vec![],
            vec![
                PortSpec::scalar("along", "slope angle along the heading (rad, uphill +)"),
                PortSpec::scalar(
                    "across",
                    "slope angle across the heading (rad, rising to the left +)",
                ),
                PortSpec::scalar("height", "height of the ground under the pelvis (m, world)"),
                PortSpec::vec3("normal", "upward normal there, in the character frame"),
            ],
            vec![],
        ),
    ]
}

pub(crate) fn configure(
    type_name: &str,
    p: &mut Params,
    character: &CharacterDef,
) -> Option<Configured> {
    let t = |k: Kernel| Any::Terrain(k);
    let outs = |io: &super::Io| [io.out(0), io.out(1), io.out(2)];
    let c = match type_name {
        "ground_under_foot" => {
            let foot = foot_param(p, character);
            Configured::simple(move |io| {
                t(Kernel::UnderFoot {
                    foot,
                    outs: outs(io),
                })
            })
        }
        "ground_ahead" => Configured::simple(move |io| t(Kernel::Ahead { outs: outs(io) })),
        "ground_slope" => Configured::simple(move |io| {
            t(Kernel::Slope {
                outs: [io.out(0), io.out(1), io.out(2), io.out(3)],
            })
        }),
        _ => return None,
    };
    Some(c)
}

/// Compiled terrain reads. Ground outputs: `[height, rise, normal]`; slope:
/// `[along, across, height, normal]`.
#[derive(Debug, Clone)]
pub(crate) enum Kernel {
    UnderFoot { foot: usize, outs: [Slot; 3] },
    Ahead { outs: [Slot; 3] },
    Slope { outs: [Slot; 4] },
}

fn write_ground(f: &mut Frame, outs: &[Slot; 3], height: f32, normal: [f32; 3]) {
    f.v[outs[0] as usize] = height;
    f.v[outs[1] as usize] = height - f.sensors.ground_height;
    f.v[outs[2] as usize..outs[2] as usize + 3].copy_from_slice(&normal);
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        match self {
            Kernel::UnderFoot { foot, outs } => {
                let c = f.sensors.feet.get(*foot).copied().unwrap_or_default();
                write_ground(f, outs, c.ground_height, c.ground_normal);
            }
            Kernel::Ahead { outs } => {
                let (h, n) = (f.sensors.ahead_height, f.sensors.ahead_normal);
                write_ground(f, outs, h, n);
            }
            Kernel::Slope { outs } => {
                let n = f.sensors.ground_normal;
                // A plane with normal n rises by -n.z / n.y per metre forward.
                f.v[outs[0] as usize] = libm::atan2f(-n[2], n[1]);
                f.v[outs[1] as usize] = libm::atan2f(-n[0], n[1]);
                f.v[outs[2] as usize] = f.sensors.ground_height;
                f.v[outs[3] as usize..outs[3] as usize + 3].copy_from_slice(&n);
            }
        }
    }
}
