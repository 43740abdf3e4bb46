//! Forward kinematics of a BVH skeleton: world rotation and position of every joint, in the
//! file's own axes and units.
//!
//! A joint's transform is `T(offset, with any position channels replacing their component)
//! * R(c1) * R(c2) * ...` for its rotation channels in the order listed (degrees), below its
//! parent's.

use super::parse::Bvh;
use crate::math::{Quat, Vec3};

/// World pose of every joint of one frame (file axes and units).
#[derive(Debug, Clone, PartialEq)]
pub struct SkeletonPose {
    pub rotation: Vec<Quat>,
    pub position: Vec<Vec3>,
}

fn v(a: [f32; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

fn axis_rotation(axis: usize, degrees: f32) -> Quat {
    let r = degrees.to_radians();
    match axis {
        0 => Quat::from_rotation_x(r),
        1 => Quat::from_rotation_y(r),
        _ => Quat::from_rotation_z(r),
    }
}

/// Pose of frame `k`, or the rest pose (every channel zero, offsets only) for `None`.
pub fn pose(bvh: &Bvh, frame: Option<usize>) -> SkeletonPose {
    let n = bvh.joints.len();
    let mut rotation = vec![Quat::IDENTITY; n];
    let mut position = vec![Vec3::ZERO; n];
    let values = frame.map(|k| bvh.frame(k));
    // Parents come before children in file order.
    for (j, joint) in bvh.joints.iter().enumerate() {
        let mut local_t = v(joint.offset);
        let mut local_r = Quat::IDENTITY;
        if let Some(values) = values {
            for (c, ch) in joint.channels.iter().enumerate() {
                let value = values[joint.first_channel + c];
                match ch.axis() {
                    (axis, true) => local_r *= axis_rotation(axis, value),
                    (axis, false) => local_t[axis] = value,
                }
            }
        }
        let (pr, pp) = match joint.parent {
            Some(p) => (rotation[p], position[p]),
            None => (Quat::IDENTITY, Vec3::ZERO),
        };
        position[j] = pp + pr * local_t;
        rotation[j] = (pr * local_r).normalize();
    }
    SkeletonPose { rotation, position }
}

/// World position of joint `j`'s End Site in `pose`, if it has one.
pub fn end_site(bvh: &Bvh, pose: &SkeletonPose, j: usize) -> Option<Vec3> {
    bvh.joints[j]
        .end_site
        .map(|o| pose.position[j] + pose.rotation[j] * v(o))
}

/// Joints from `j` up to the root, `j` first.
pub fn ancestors(bvh: &Bvh, j: usize) -> Vec<usize> {
    let mut out = vec![j];
    let mut cur = j;
    while let Some(p) = bvh.joints[cur].parent {
        out.push(p);
        cur = p;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mocap::parse::parse;

    #[test]
    fn channel_order_is_applied_as_listed() {
        let text = "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 2 Zrotation Xrotation\n JOINT b\n {\n  OFFSET 0 1 0\n  CHANNELS 0\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n90 90\n";
        let bvh = parse(text).unwrap();
        let p = pose(&bvh, Some(0));
        // Rz(90) * Rx(90) applied to (0, 1, 0): Rx takes y to z, Rz leaves z.
        assert!((p.position[1] - Vec3::new(0.0, 0.0, 1.0)).length() < 1e-5);
        let e = end_site(&bvh, &p, 1).unwrap();
        assert!((e - Vec3::new(0.0, 0.0, 2.0)).length() < 1e-5);
    }
}
