//! Each body's rest fix-up (`body_bind`): the rigid motion that takes the placed skeleton's
//! segment of a body onto the body's rest segment. One placement cannot turn a T-pose's arms
//! down onto the hanging arm boxes; per body it can: a bone carried by the body is first
//! placed, then moved by its body's fix-up, so at rest the mesh takes the boxes' pose.

use serde::Serialize;

use super::super::rig::Rig;
use super::super::skeleton::SkeletonPose;
use super::bones::Placement;
use crate::character::CharacterDef;
use crate::math::{Quat, Vec3};

/// A placed point `p` (the character's rest frame) of a bone the body carries lies at
/// `rotation * (p - from) + to` once fixed up: `from` is the placed file joint where the
/// body's segment starts, `to` the character's joint there, and `rotation` the shortest arc
/// from the placed segment's direction to the body's.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct BodyBind {
    pub body: String,
    pub from: [f32; 3],
    pub to: [f32; 3],
    /// Quaternion `x, y, z, w`.
    pub rotation: [f32; 4],
}

impl BodyBind {
    pub fn apply(&self, p: Vec3) -> Vec3 {
        let [x, y, z, w] = self.rotation;
        Quat::from_xyzw(x, y, z, w) * (p - Vec3::from(self.from)) + Vec3::from(self.to)
    }
}

/// One body's segment: where it starts and which way it points, in the placed file and in
/// the character.
#[derive(Clone, Copy)]
struct Segment {
    from: Vec3,
    file_dir: Vec3,
    to: Vec3,
    body_dir: Vec3,
}

/// The shortest arc from `a` to `b`; none (the identity) where either has no length.
fn arc(a: Vec3, b: Vec3) -> Quat {
    let (la, lb) = (a.length(), b.length());
    if !(la > 1e-9 && lb > 1e-9) {
        return Quat::IDENTITY;
    }
    Quat::from_rotation_arc(a / la, b / lb)
}

fn anchor(def: &CharacterDef, joint: &str) -> Vec3 {
    Vec3::from(def.joints[def.joint_index(joint).expect("humanoid joint")].anchor)
}

/// Every body's fix-up, in the character's body order. The trunk boxes turn the placed hips
/// to neck onto the character's (upright); the head the neck to the head joint onto up; the
/// legs and arms each segment (hip to knee, knee to ankle, shoulder to elbow, elbow to
/// wrist) onto the character's (the forearm box hangs straight down from the elbow); the
/// foot moves with its ankle, unturned (the layout keeps the file's foot as it is).
pub fn body_bind(
    rig: &Rig,
    rest: &SkeletonPose,
    neck_joint: usize,
    place: &Placement,
    def: &CharacterDef,
) -> Vec<BodyBind> {
    let at = |j: usize| place.apply(rest.position[j]);
    let file_hips = 0.5 * (at(rig.legs[0].upper.top()) + at(rig.legs[1].upper.top()));
    let hips = 0.5 * (anchor(def, "left_hip") + anchor(def, "right_hip"));
    let neck = anchor(def, "neck");
    let trunk = Segment {
        from: file_hips,
        file_dir: at(neck_joint) - file_hips,
        to: hips,
        body_dir: neck - hips,
    };
    def.bodies
        .iter()
        .map(|b| {
            let (side, part) = match b.name.split_once('_') {
                Some(("left", p)) => (0, p),
                Some(("right", p)) => (1, p),
                _ => (0, b.name.as_str()),
            };
            let prefix = ["left_", "right_"][side];
            let ours = |j: &str| anchor(def, &format!("{prefix}{j}"));
            let (leg, arm) = (&rig.legs[side], &rig.arms[side]);
            let seg = |a: usize, b: usize, ja: &str, jb: Option<&str>| {
                let to = ours(ja);
                Segment {
                    from: at(a),
                    file_dir: at(b) - at(a),
                    to,
                    body_dir: jb.map_or(Vec3::new(0.0, -1.0, 0.0), |jb| ours(jb) - to),
                }
            };
            let s = match part {
                "upper_leg" => seg(leg.upper.top(), leg.mid.top(), "hip", Some("knee")),
                "lower_leg" => seg(leg.mid.top(), leg.end.top(), "knee", Some("ankle")),
                "foot" => Segment {
                    from: at(leg.end.top()),
                    file_dir: Vec3::ZERO,
                    to: ours("ankle"),
                    body_dir: Vec3::ZERO,
                },
                "upper_arm" => seg(arm.upper.top(), arm.mid.top(), "shoulder", Some("elbow")),
                "lower_arm" => seg(arm.mid.top(), arm.end.top(), "elbow", None),
                "head" => Segment {
                    from: at(neck_joint),
                    file_dir: at(rig.head) - at(neck_joint),
                    to: neck,
                    body_dir: Vec3::new(0.0, 1.0, 0.0),
                },
                // pelvis, lowerback, torso
                _ => trunk,
            };
            let r = arc(s.file_dir, s.body_dir);
            BodyBind {
                body: b.name.clone(),
                from: s.from.into(),
                to: s.to.into(),
                rotation: [r.x, r.y, r.z, r.w],
            }
        })
        .collect()
}
