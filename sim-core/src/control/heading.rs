//! The character (heading) frame of section 4.1: the root's orientation with its tilt
//! removed, so front/back/left/right mean the same whatever the lean.

use crate::math::{heading_of, Quat, Vec3};

/// The heading frame: origin under the root on the ground (y = 0 here; [`HeadingFrame::at_height`]
/// puts it on the terrain), rotation = root yaw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadingFrame {
    pub rotation: Quat,
    pub origin: Vec3,
}

impl HeadingFrame {
    /// From the root body's world pose.
    pub fn from_root(root_rotation: Quat, root_position: Vec3) -> Self {
        Self {
            rotation: heading_of(root_rotation),
            origin: Vec3::new(root_position.x, 0.0, root_position.z),
        }
    }

    /// A world vector expressed in the heading frame (x lateral/left, y up, z forward).
    pub fn to_local(&self, v: Vec3) -> Vec3 {
        self.rotation.inverse() * v
    }

    /// A heading-frame vector expressed in the world.
    pub fn to_world(&self, v: Vec3) -> Vec3 {
        self.rotation * v
    }

    /// The same frame with its origin at `height` (the terrain under the root).
    pub fn at_height(self, height: f32) -> Self {
        Self {
            origin: Vec3::new(self.origin.x, height, self.origin.z),
            ..self
        }
    }

    /// A heading-frame point expressed in world coordinates.
    pub fn point_to_world(&self, p: Vec3) -> Vec3 {
        self.origin + self.rotation * p
    }
}
