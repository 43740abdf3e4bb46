//! Forward kinematics: body poses of the character for given joint rotations, standing on
//! the ground. Used to start a simulation in a graph's initial pose instead of the rest pose.

use crate::math::{Quat, Vec3};

use super::model::CharacterDef;

/// World pose of one body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPose {
    pub position: Vec3,
    pub rotation: Quat,
}

fn v(a: [f32; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

/// Body poses for parent-relative joint rotations `local` (one per joint), with the root
/// upright at its rest place, then lifted or lowered so the lowest box corner touches y = 0.
pub fn forward_kinematics(def: &CharacterDef, local: &[Quat]) -> Vec<BodyPose> {
    forward_kinematics_rooted(def, Quat::IDENTITY, local)
}

/// [`forward_kinematics`] with the root turned by `root_rotation` (world).
pub fn forward_kinematics_rooted(
    def: &CharacterDef,
    root_rotation: Quat,
    local: &[Quat],
) -> Vec<BodyPose> {
    let root = def.body_index(&def.root).expect("validated");
    let root_pose = BodyPose {
        position: v(def.bodies[root].center),
        rotation: root_rotation,
    };
    let mut out = pose_tree(def, root_pose, |j, _| {
        local.get(j).copied().unwrap_or(Quat::IDENTITY)
    });
    let lowest = lowest_point(def, &out);
    for p in &mut out {
        p.position.y -= lowest;
    }
    out
}

/// Body poses with the root at `root` and each joint's parent-relative rotation given by
/// `local(joint, parent's world rotation)`, parents placed before their children.
pub fn pose_tree(
    def: &CharacterDef,
    root: BodyPose,
    mut local: impl FnMut(usize, Quat) -> Quat,
) -> Vec<BodyPose> {
    let n = def.bodies.len();
    let mut poses: Vec<Option<BodyPose>> = vec![None; n];
    let root_index = def.body_index(&def.root).expect("validated");
    poses[root_index] = Some(root);
    // The file is a tree (validated); place children once their parent is placed.
    let mut placed = 1;
    while placed < n {
        let before = placed;
        for (j, joint) in def.joints.iter().enumerate() {
            let p = def.body_index(&joint.parent).expect("validated");
            let c = def.body_index(&joint.child).expect("validated");
            let (Some(parent), None) = (poses[p], poses[c]) else {
                continue;
            };
            let anchor = v(joint.anchor);
            let anchor_world =
                parent.position + parent.rotation * (anchor - v(def.bodies[p].center));
            let rotation = (parent.rotation * local(j, parent.rotation)).normalize();
            let position = anchor_world + rotation * (v(def.bodies[c].center) - anchor);
            poses[c] = Some(BodyPose { position, rotation });
            placed += 1;
        }
        if placed == before {
            break;
        }
    }
    poses
        .into_iter()
        .enumerate()
        .map(|(i, p)| {
            p.unwrap_or(BodyPose {
                position: v(def.bodies[i].center),
                rotation: Quat::IDENTITY,
            })
        })
        .collect()
}

/// Height of the lowest box corner of body `b` in pose `p`.
pub fn lowest_corner(def: &CharacterDef, b: usize, p: &BodyPose) -> f32 {
    let h = v(def.bodies[b].size) * 0.5;
    let mut lowest = f32::MAX;
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                let corner = p.position + p.rotation * Vec3::new(sx * h.x, sy * h.y, sz * h.z);
                lowest = lowest.min(corner.y);
            }
        }
    }
    lowest
}

/// Height of the lowest box corner of all bodies.
pub fn lowest_point(def: &CharacterDef, poses: &[BodyPose]) -> f32 {
    (0..poses.len().min(def.bodies.len()))
        .map(|b| lowest_corner(def, b, &poses[b]))
        .fold(f32::MAX, f32::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rest_rotations_give_the_rest_pose() {
        let def = CharacterDef::humanoid();
        let poses = forward_kinematics(&def, &vec![Quat::IDENTITY; def.joints.len()]);
        for (b, p) in def.bodies.iter().zip(&poses) {
            assert!((p.position - v(b.center)).length() < 1e-5, "{}", b.name);
        }
    }

    #[test]
    fn bent_knees_lower_the_pelvis_and_keep_feet_on_the_ground() {
        let def = CharacterDef::humanoid();
        let mut local = vec![Quat::IDENTITY; def.joints.len()];
        for (j, q) in [
            ("left_knee", 0.6),
            ("right_knee", 0.6),
            ("left_ankle", -0.6),
            ("right_ankle", -0.6),
        ] {
            local[def.joint_index(j).unwrap()] = Quat::from_rotation_x(q);
        }
        let poses = forward_kinematics(&def, &local);
        let pelvis = poses[def.body_index("pelvis").unwrap()];
        assert!(pelvis.position.y < 0.95);
        // The lower legs swing back, the flat feet end up behind the pelvis, on the ground.
        let foot = poses[def.body_index("left_foot").unwrap()];
        assert!(foot.position.z < pelvis.position.z);
        assert!(
            (foot.position.y - def.bodies[def.body_index("left_foot").unwrap()].size[1] * 0.5)
                .abs()
                < 1e-4
        );
    }
}
