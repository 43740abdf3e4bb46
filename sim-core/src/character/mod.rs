//! The humanoid as data: bodies (boxes), joints (hinge, universal, ball), limits and gains.
//! `CharacterDef` is immutable once loaded; `build` turns it into rapier bodies and joints.

mod build;
mod model;
pub mod pose;

pub use build::{BuiltCharacter, JointHandles, CHARACTER_GROUP, GROUND_GROUP};
pub use model::{BodyDef, CharacterDef, JointDef, JointKind, Side};
pub use pose::{forward_kinematics, lowest_corner, lowest_point, pose_tree, BodyPose};

/// The built-in humanoid shipped in `sim-core/characters/humanoid.json`.
pub const HUMANOID_JSON: &str = include_str!("../../characters/humanoid.json");
