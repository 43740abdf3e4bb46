//! Where the file's skeleton sits in the character: the similarity that maps the file's
//! world space onto the character at rest (`placement`), and for every joint the body whose
//! motion carries it (`bone_bodies`), so a skinned mesh can follow the simulated bodies.

use serde::Serialize;

use super::super::axes::Axes;
use super::super::parse::Bvh;
use super::super::rig::Rig;
use super::super::skeleton::{ancestors, SkeletonPose};
use crate::character::CharacterDef;
use crate::math::{Quat, Vec3};

/// A point `p` of the file's world space (file units; metres for glTF, after the node
/// transforms) lies at `rotation * (scale * p) + translation` in the character's rest frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct Placement {
    pub scale: f32,
    /// Quaternion `x, y, z, w`.
    pub rotation: [f32; 4],
    pub translation: [f32; 3],
}

impl Placement {
    pub fn apply(&self, p: Vec3) -> Vec3 {
        let [x, y, z, w] = self.rotation;
        Quat::from_xyzw(x, y, z, w) * (p * self.scale) + Vec3::from(self.translation)
    }
}

/// The file's joint `bone` (index `joint` among the file's joints: the skin's `joints` for
/// glTF, file order for BVH) moves with the character's body `body`.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct BoneBody {
    pub bone: String,
    pub joint: usize,
    pub body: String,
}

fn anchor(def: &CharacterDef, joint: &str) -> Vec3 {
    Vec3::from(def.joints[def.joint_index(joint).expect("humanoid joint")].anchor)
}

/// The file's axes turned onto ours, scaled, and shifted so the midpoint of the file's hips
/// lands on the midpoint of the character's hip joints.
pub fn placement(
    rig: &Rig,
    rest: &SkeletonPose,
    axes: &Axes,
    scale: f32,
    def: &CharacterDef,
) -> Placement {
    let file_hips =
        0.5 * (rest.position[rig.legs[0].upper.top()] + rest.position[rig.legs[1].upper.top()]);
    let ours = 0.5 * (anchor(def, "left_hip") + anchor(def, "right_hip"));
    let b = axes.basis;
    let t = ours - b * (file_hips * scale);
    Placement {
        scale,
        rotation: [b.x, b.y, b.z, b.w],
        translation: [t.x, t.y, t.z],
    }
}

/// Which body carries each joint: the legs' and arms' places their segment's body (the hand
/// and fingers the forearm's, whose box holds the hand; the toes the foot's), the head and
/// the neck above the chest the head, spine joints the trunk box that holds the middle of
/// their bone, the pelvis and everything above it the pelvis; any other joint (a twist
/// bone, a clavicle, a tail, hair) the body of its parent.
pub fn bone_bodies(
    bvh: &Bvh,
    file_joint: &[Option<usize>],
    rig: &Rig,
    rest: &SkeletonPose,
    neck_joint: usize,
    place: &Placement,
    def: &CharacterDef,
) -> Vec<BoneBody> {
    let n = bvh.joints.len();
    let mut body: Vec<Option<&'static str>> = vec![None; n];
    // The trunk: spine joints by the height of their bone's middle in the character.
    let (waist, back) = (anchor(def, "waist").y, anchor(def, "back").y);
    let spine = ancestors(bvh, rig.chest);
    let at_pelvis = spine
        .iter()
        .position(|&j| j == rig.pelvis)
        .unwrap_or(spine.len());
    for i in 1..at_pelvis {
        let (j, above) = (spine[i], spine[i - 1]);
        let mid = place
            .apply(0.5 * (rest.position[j] + rest.position[above]))
            .y;
        body[j] = Some(if mid < waist {
            "pelvis"
        } else if mid < back {
            "lowerback"
        } else {
            "torso"
        });
    }
    for &j in &spine[at_pelvis.min(spine.len())..] {
        body[j] = Some("pelvis");
    }
    body[rig.chest] = Some("torso");
    // The neck's base and everything up to the head move with the head; joints between the
    // chest and the neck's base (at the chest) with the torso.
    let mut head_side = true;
    for &j in &ancestors(bvh, rig.head) {
        if j == rig.chest {
            break;
        }
        body[j] = Some(if head_side { "head" } else { "torso" });
        if j == neck_joint {
            head_side = false;
        }
    }
    let limbs = [
        (
            &rig.legs[0],
            ["left_upper_leg", "left_lower_leg", "left_foot"],
        ),
        (
            &rig.legs[1],
            ["right_upper_leg", "right_lower_leg", "right_foot"],
        ),
        (
            &rig.arms[0],
            ["left_upper_arm", "left_lower_arm", "left_lower_arm"],
        ),
        (
            &rig.arms[1],
            ["right_upper_arm", "right_lower_arm", "right_lower_arm"],
        ),
    ];
    for (limb, bodies) in limbs {
        for (p, b) in [&limb.upper, &limb.mid, &limb.end].into_iter().zip(bodies) {
            for &j in &p.joints {
                body[j] = Some(b);
            }
        }
    }
    // Parents come first: everything else inherits.
    let mut out = Vec::new();
    for j in 0..n {
        if body[j].is_none() {
            body[j] = Some(
                bvh.joints[j]
                    .parent
                    .and_then(|p| body[p])
                    .unwrap_or("pelvis"),
            );
        }
        if let Some(k) = file_joint[j] {
            out.push(BoneBody {
                bone: bvh.joints[j].name.clone(),
                joint: k,
                body: body[j].unwrap_or("pelvis").to_string(),
            });
        }
    }
    out.sort_by_key(|b| b.joint);
    out
}
