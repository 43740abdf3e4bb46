//! Forward kinematics of a BVH skeleton: world rotation and position of every joint, in the
//! file's own axes and units.
//!
//! A joint's transform is `T(offset, with any position channels replacing their component)
//! * R(c1) * R(c2) * ...` for its rotation channels in the order listed (degrees), below its
//! parent's. Position channels replace the offset's component (the usual reading: a root
//! with position channels is placed by them, its OFFSET ignored), they are not added to it.

use serde::Serialize;

use super::parse::{parse, Bvh};
use crate::error::Error;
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

/// One joint of [`WorldPoses`]: its name and its parent's index (`None` for the root).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointName {
    pub name: String,
    pub parent: Option<usize>,
}

/// A BVH file read to world poses: what a reader of the file needs without the channels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorldPoses {
    pub joints: Vec<JointName>,
    pub frame_time: f32,
    pub frames: usize,
    /// `frames * joints * 7` values: for every frame, for every joint in file order, its
    /// world position (file units) and rotation quaternion `x, y, z, w`.
    #[serde(skip)]
    pub poses: Vec<f32>,
}

impl WorldPoses {
    /// `{"frame_time", "frames", "joints": [{"name", "parent"}]}` (the poses left out).
    pub fn header_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}

/// Parse a BVH text and run forward kinematics on every frame (see [`pose`]).
pub fn world_poses(text: &str) -> Result<WorldPoses, Error> {
    let bvh = parse(text)?;
    let n = bvh.joints.len();
    let mut poses = Vec::with_capacity(bvh.frames * n * 7);
    for k in 0..bvh.frames {
        let p = pose(&bvh, Some(k));
        for j in 0..n {
            let (t, q) = (p.position[j], p.rotation[j]);
            poses.extend_from_slice(&[t.x, t.y, t.z, q.x, q.y, q.z, q.w]);
        }
    }
    Ok(WorldPoses {
        joints: bvh
            .joints
            .iter()
            .map(|j| JointName {
                name: j.name.clone(),
                parent: j.parent,
            })
            .collect(),
        frame_time: bvh.frame_time,
        frames: bvh.frames,
        poses,
    })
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

    #[test]
    fn world_poses_of_every_frame_with_position_channels_replacing_the_offset() {
        let text = "HIERARCHY\nROOT Hips\n{\n OFFSET 5 5 5\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.0166667\n1 2 3 0 0 0 0 0 0\n0 100 0 90 0 0 0 0 90\n";
        let w = world_poses(text).unwrap();
        assert_eq!(w.frames, 2);
        assert!((w.frame_time - 0.0166667).abs() < 1e-9);
        assert_eq!(
            w.header_json(),
            r#"{"joints":[{"name":"Hips","parent":null},{"name":"Spine","parent":0}],"frame_time":0.0166667,"frames":2}"#
        );
        assert_eq!(w.poses.len(), 2 * 2 * 7);
        let near = |got: &[f32], want: &[f32]| {
            assert!(
                got.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-5),
                "{got:?} != {want:?}"
            )
        };
        // Frame 1: the root at its position channels (its OFFSET 5 5 5 ignored), unrotated.
        near(&w.poses[0..7], &[1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0]);
        near(&w.poses[7..14], &[1.0, 12.0, 3.0, 0.0, 0.0, 0.0, 1.0]);
        // Frame 2: the root turned 90 degrees about z takes the spine's offset +y to -x.
        let h = std::f32::consts::FRAC_1_SQRT_2;
        near(&w.poses[14..21], &[0.0, 100.0, 0.0, 0.0, 0.0, h, h]);
        let spine =
            Quat::from_rotation_z(90f32.to_radians()) * Quat::from_rotation_x(90f32.to_radians());
        near(
            &w.poses[21..28],
            &[-10.0, 100.0, 0.0, spine.x, spine.y, spine.z, spine.w],
        );
    }

    #[test]
    fn world_poses_errors_name_the_line() {
        let e = world_poses("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n").unwrap_err();
        assert!(e.to_string().starts_with("BVH line 4: "), "{e}");
        let e = world_poses("hello").unwrap_err();
        assert!(
            e.to_string().starts_with("BVH line 1: expected HIERARCHY"),
            "{e}"
        );
    }
}
