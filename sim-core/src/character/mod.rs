//! The humanoid as data: bodies (boxes), joints (hinge, universal, ball), limits and gains.
//! `CharacterDef` is immutable once loaded; `build` turns it into rapier bodies and joints.

mod build;
mod gains;
mod model;
pub mod pose;
mod scale;
mod source;

pub use build::{BuiltCharacter, JointHandles, CHARACTER_GROUP, GROUND_GROUP};
pub use model::{
    BodyDef, CharacterDef, JointDef, JointKind, Side, MAX_BODIES, MAX_CHARACTER_BYTES,
};
pub use pose::{
    forward_kinematics, forward_kinematics_rooted, lowest_corner, lowest_point, pose_tree, BodyPose,
};
pub use scale::{leg_length, BodyScale};
pub use source::{resolve, shipped, shipped_list_json, shipped_names, CharacterRef};

/// The built-in humanoid shipped in `sim-core/characters/humanoid.json`.
pub const HUMANOID_JSON: &str = include_str!("../../characters/humanoid.json");
