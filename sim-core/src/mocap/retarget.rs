//! One BVH frame → our character's joint angles (`q = Rz·Ry·Rx`, facing +z, left +x, y up).
//!
//! Each of our bodies gets a world orientation from the BVH, then each joint's angles are its
//! child's orientation relative to its parent's:
//! * pelvis, lower back, torso, head: the world rotation of the BVH joint standing for them
//!   (rest poses are upright in both skeletons, so no rest correction is needed);
//! * thighs and upper arms: their direction is the BVH bone's (hip → knee), and their twist
//!   puts the knee's (elbow's) bending plane where the BVH's is; while the limb is nearly
//!   straight the twist follows the BVH joint's rotation, corrected by the rotation between
//!   the two rest poses' bone directions (a T-pose arm, a splayed CMU leg);
//! * knees and elbows (hinges): the angle between the two bones;
//! * feet: the BVH ankle's rotation, corrected by the rest feet's heading difference (a rest
//!   foot counts as flat in both skeletons).

use super::axes::Axes;
use super::parse::Bvh;
use super::rig::{Limb, Rig, Tip};
use super::skeleton::{end_site, SkeletonPose};
use crate::character::CharacterDef;
use crate::error::Error;
use crate::math::{angles_from_quat, Quat, Vec3};

/// Our joints the retargeting writes, by name in the character file.
const JOINTS: [&str; 13] = [
    "waist",
    "back",
    "neck",
    "left_hip",
    "left_knee",
    "left_ankle",
    "right_hip",
    "right_knee",
    "right_ankle",
    "left_shoulder",
    "left_elbow",
    "right_shoulder",
    "right_elbow",
];

/// Our joints in [`JOINTS`] order, with the rest-pose bone directions the retargeting needs.
#[derive(Debug, Clone)]
pub struct Target {
    pub joints: [usize; 13],
    /// Rest direction of thigh, shin (per leg) and upper arm, forearm (per arm).
    leg_dirs: [[Vec3; 2]; 2],
    arm_dirs: [[Vec3; 2]; 2],
    /// Leg length hip → knee → ankle (m).
    pub leg_length: f32,
}

fn anchor(def: &CharacterDef, joint: usize) -> Vec3 {
    Vec3::from(def.joints[joint].anchor)
}

impl Target {
    pub fn new(def: &CharacterDef) -> Result<Self, Error> {
        let mut joints = [0; 13];
        for (k, name) in JOINTS.iter().enumerate() {
            joints[k] = def.joint_index(name).ok_or_else(|| {
                Error::invalid(
                    "character",
                    format!("BVH retargeting needs a joint \"{name}\""),
                )
            })?;
        }
        let dir =
            |a: usize, b: usize| (anchor(def, joints[b]) - anchor(def, joints[a])).normalize();
        let forearm = |elbow: usize| {
            let child = &def.joints[joints[elbow]].child;
            let b = def.body_index(child).map(|i| &def.bodies[i]);
            let tip = b.map_or(Vec3::new(0.0, -1.0, 0.0), |b| {
                Vec3::new(b.center[0], b.center[1] - b.size[1] * 0.5, b.center[2])
            });
            (tip - anchor(def, joints[elbow])).normalize()
        };
        let leg_dirs = [[dir(3, 4), dir(4, 5)], [dir(6, 7), dir(7, 8)]];
        let arm_dirs = [[dir(9, 10), forearm(10)], [dir(11, 12), forearm(12)]];
        let len = |a: usize, b: usize| (anchor(def, joints[b]) - anchor(def, joints[a])).length();
        Ok(Target {
            joints,
            leg_dirs,
            arm_dirs,
            leg_length: len(3, 4) + len(4, 5),
        })
    }
}

/// Rest corrections of one rig against one target.
#[derive(Debug, Clone)]
pub struct Retarget {
    /// Thigh, foot per leg; upper arm per arm.
    thigh: [Quat; 2],
    foot: [Quat; 2],
    upper_arm: [Quat; 2],
}

fn arc(from: Vec3, to: Vec3) -> Quat {
    Quat::from_rotation_arc(from.normalize(), to.normalize())
}

fn tip_position(bvh: &Bvh, pose: &SkeletonPose, tip: &Tip) -> Option<Vec3> {
    match *tip {
        Tip::Joint { joint, .. } => Some(pose.position[joint]),
        Tip::EndSite { of } => end_site(bvh, pose, of),
    }
}

fn tip_carrier(tip: &Tip) -> usize {
    match *tip {
        Tip::Joint { carried_by, .. } => carried_by,
        Tip::EndSite { of } => of,
    }
}

impl Retarget {
    pub fn new(bvh: &Bvh, rig: &Rig, axes: &Axes, rest: &SkeletonPose, target: &Target) -> Self {
        let p = |j: usize| axes.direction(rest.position[j]);
        let bone = |l: &Limb| p(l.mid.top()) - p(l.upper.top());
        let foot = |k: usize| {
            let l = &rig.legs[k];
            let Some(tip) = l.tip.as_ref().and_then(|t| tip_position(bvh, rest, t)) else {
                return Quat::IDENTITY;
            };
            let d = axes.direction(tip) - p(l.end.top());
            let flat = Vec3::new(d.x, 0.0, d.z);
            if flat.length() < 1e-6 * d.length().max(1e-9) {
                Quat::IDENTITY
            } else {
                arc(Vec3::Z, flat)
            }
        };
        Retarget {
            thigh: [0, 1].map(|k| arc(target.leg_dirs[k][0], bone(&rig.legs[k]))),
            foot: [foot(0), foot(1)],
            upper_arm: [0, 1].map(|k| arc(target.arm_dirs[k][0], bone(&rig.arms[k]))),
        }
    }
}

/// What one frame gives: our joint angles, the pelvis, and the feet's points (metres, ours).
#[derive(Debug, Clone, PartialEq)]
pub struct FrameSample {
    /// Angles per joint in [`JOINTS`] order.
    pub angles: [[f32; 3]; 13],
    pub pelvis_rotation: Quat,
    pub pelvis_position: Vec3,
    /// Per foot: ankle, then the toe (when the skeleton has one).
    pub feet: [Vec<Vec3>; 2],
    /// World orientation of each shin and foot (the ankle angles are between them).
    pub shins: [Quat; 2],
    pub foot_rotations: [Quat; 2],
}

/// How far a foot in orientation `foot` points its toes down (radians; up is negative).
pub fn toe_pitch(foot: Quat) -> f32 {
    let d = foot * Vec3::Z;
    libm::asinf((-d.y).clamp(-1.0, 1.0))
}

/// Ankle angles (x, z) of a foot pitched back by `flat_pitch`: the pitch the foot has when
/// standing, so a standing foot is flat (the skeletons' rest feet need not be).
pub fn ankle_angles(shin: Quat, foot: Quat, flat_pitch: f32) -> [f32; 3] {
    let a = rel(shin, foot * Quat::from_rotation_x(-flat_pitch));
    [a[0], 0.0, a[2]]
}

/// Orientation of an upper link pointing along `d1` whose lower link points along `d2`:
/// x is the hinge axis of the bend (sign +1: the lower link swings back, a knee; -1: forward,
/// an elbow), or `x_ref` while the limb is straight. Also returns the hinge angle.
fn limb_frame(d1: Vec3, d2: Vec3, x_ref: Vec3, sign: f32) -> (Quat, f32) {
    let y = -d1.normalize();
    let d2 = d2.normalize();
    let mut x_ref = x_ref - y * x_ref.dot(y);
    if x_ref.length_squared() < 1e-8 {
        x_ref = y.any_orthonormal_vector();
    }
    let x_ref = x_ref.normalize();
    let n = d1.normalize().cross(d2) * sign;
    let bend = libm::acosf(d1.normalize().dot(d2).clamp(-1.0, 1.0));
    // A limb bent against its hinge (a hyperextended knee) counts as straight.
    let (x, angle) = if n.dot(x_ref) <= 0.0 {
        (x_ref, 0.0)
    } else {
        let w = ((n.length() - 0.1) / 0.2).clamp(0.0, 1.0);
        ((n.normalize() * w + x_ref * (1.0 - w)).normalize(), bend)
    };
    let z = x.cross(y).normalize();
    let x = y.cross(z);
    let q = Quat::from_mat3(&rapier3d::math::Matrix::from_cols(x, y, z)).normalize();
    (q, angle)
}

fn rel(parent: Quat, child: Quat) -> [f32; 3] {
    angles_from_quat(parent.inverse() * child)
}

/// Retarget one frame.
pub fn frame(bvh: &Bvh, rig: &Rig, axes: &Axes, rt: &Retarget, pose: &SkeletonPose) -> FrameSample {
    let g = |j: usize| axes.rotation(pose.rotation[j]);
    let p = |j: usize| axes.point(pose.position[j]);
    let pelvis = g(rig.pelvis);
    let chest = g(rig.chest);
    let lower_back = rig.lower_back.map_or(pelvis.slerp(chest, 0.5), g);
    let head = g(rig.head);
    let mut angles = [[0.0f32; 3]; 13];
    angles[0] = rel(pelvis, lower_back);
    angles[1] = rel(lower_back, chest);
    angles[2] = rel(chest, head);
    let mut feet: [Vec<Vec3>; 2] = [Vec::new(), Vec::new()];
    let mut shins = [Quat::IDENTITY; 2];
    let mut foot_rotations = [Quat::IDENTITY; 2];
    for k in 0..2 {
        let l = &rig.legs[k];
        let (hip, knee, ankle) = (p(l.upper.top()), p(l.mid.top()), p(l.end.top()));
        let x_ref = g(l.upper.deepest()) * rt.thigh[k] * Vec3::X;
        let (thigh, bend) = limb_frame(knee - hip, ankle - knee, x_ref, 1.0);
        let shin = thigh * Quat::from_rotation_x(bend);
        let foot = match &l.tip {
            Some(t) => g(tip_carrier(t)) * rt.foot[k],
            None => shin,
        };
        let base = 3 + 3 * k;
        angles[base] = rel(pelvis, thigh);
        angles[base + 1] = [bend, 0.0, 0.0];
        angles[base + 2] = ankle_angles(shin, foot, 0.0);
        shins[k] = shin;
        foot_rotations[k] = foot;
        feet[k].push(ankle);
        if let Some(tp) = l.tip.as_ref().and_then(|t| tip_position(bvh, pose, t)) {
            feet[k].push(axes.point(tp));
        }
    }
    for k in 0..2 {
        let l = &rig.arms[k];
        let (sh, el, wr) = (p(l.upper.top()), p(l.mid.top()), p(l.end.top()));
        let x_ref = g(l.upper.deepest()) * rt.upper_arm[k] * Vec3::X;
        let (upper, bend) = limb_frame(el - sh, wr - el, x_ref, -1.0);
        angles[9 + 2 * k] = rel(chest, upper);
        angles[10 + 2 * k] = [-bend, 0.0, 0.0];
    }
    FrameSample {
        angles,
        pelvis_rotation: pelvis,
        pelvis_position: p(rig.pelvis),
        feet,
        shins,
        foot_rotations,
    }
}

/// Free axes of each joint in [`JOINTS`] order that the tracks carry (hinges: x; ankles: x, z).
pub fn channel_axes(k: usize) -> &'static [usize] {
    match JOINTS[k] {
        "left_knee" | "right_knee" | "left_elbow" | "right_elbow" => &[0],
        "left_ankle" | "right_ankle" => &[0, 2],
        _ => &[0, 1, 2],
    }
}

/// Name of joint `k` in [`JOINTS`] order.
pub fn joint_name(k: usize) -> &'static str {
    JOINTS[k]
}

/// Number of retargeted joints.
pub const JOINT_COUNT: usize = JOINTS.len();

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bent_knee_gives_its_angle_and_keeps_the_hinge_lateral() {
        let d1 = Vec3::new(0.0, -1.0, 0.0);
        let d2 = Vec3::new(0.0, -libm::cosf(0.5), -libm::sinf(0.5));
        let (q, a) = limb_frame(d1, d2, Vec3::X, 1.0);
        assert!((a - 0.5).abs() < 1e-5);
        assert!((q * Vec3::X - Vec3::X).length() < 1e-5);
        let shin = q * Quat::from_rotation_x(a) * Vec3::new(0.0, -1.0, 0.0);
        assert!((shin - d2).length() < 1e-5);
        // Bent the wrong way: straight, twist from the reference.
        let back = Vec3::new(0.0, -libm::cosf(0.5), libm::sinf(0.5));
        assert_eq!(limb_frame(d1, back, Vec3::X, 1.0).1, 0.0);
    }
}
