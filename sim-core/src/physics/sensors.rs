//! What the simulation measures every physics step. Feedback nodes of the graph read the
//! values of the previous step from here. The terrain readings come from vertical rays
//! against the static terrain (`physics::terrain`).

use serde::Serialize;

/// Contact state of one foot.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, ts_rs::TS)]
pub struct FootContact {
    pub in_contact: bool,
    /// Total normal force from the ground (newtons).
    pub normal_force: f32,
    /// Centre of pressure in world coordinates (valid while in contact).
    pub center_of_pressure: [f32; 3],
    /// Centre of the foot body in world coordinates (step height, jump distance).
    pub position: [f32; 3],
    /// Friction coefficient of the surface it touches (rapier's combined one; 0 in the air).
    pub friction: f32,
    /// Height of the ground the foot stands on (m, world y; 0 on the ground plane): where its
    /// sole touches while it is on the ground (on a step's edge its centre can be over the
    /// lower tread), else the terrain under its centre.
    pub ground_height: f32,
    /// The terrain's upward normal under its centre, in the character frame.
    pub ground_normal: [f32; 3],
}

/// Sensor readings at the end of a physics step.
#[derive(Debug, Clone, PartialEq, Default, Serialize, ts_rs::TS)]
pub struct Sensors {
    /// Controller time (seconds since reset).
    pub time: f32,
    pub com: [f32; 3],
    pub com_velocity: [f32; 3],
    /// COM velocity in the character (heading) frame: x lateral (left +), y up, z forward.
    pub com_velocity_local: [f32; 3],
    /// COM minus the stance foot (ankle-projected) position, in the character frame.
    pub com_from_stance_local: [f32; 3],
    /// Heading angle of the character (rotation about +y, radians; 0 faces +z).
    pub heading: f32,
    /// Feet in the character file's `feet` order (left, right for the humanoid).
    pub feet: Vec<FootContact>,
    /// A body that is not a foot touches the ground.
    pub bad_contact: bool,
    /// The character has fallen (the fall rule held at some step since the last reset: the
    /// pelvis below 0.5 m or a bad contact). Stays true until a reset.
    pub fallen: bool,
    /// Sum of the magnitudes of all joint torques applied in the step (N m).
    pub total_torque: f32,
    /// Pelvis (root) height above the terrain under it (m).
    pub root_height: f32,
    /// The stance foot the controller named for the step: the left one when true.
    pub stance_left: bool,
    /// Height of the terrain under the pelvis (m, world y; 0 on the ground plane): the
    /// height of the character frame's origin.
    pub ground_height: f32,
    /// The terrain's upward normal under the pelvis, in the character frame.
    pub ground_normal: [f32; 3],
    /// Height of the terrain [`LOOK_AHEAD`] m along the heading ahead of the swing foot or of
    /// the pelvis, whichever is further forward.
    pub ahead_height: f32,
    /// The terrain's upward normal there, in the character frame.
    pub ahead_normal: [f32; 3],
}

/// How far ahead of the swing foot's centre (or of the pelvis, while the swing foot trails
/// it) the terrain is probed (m): about where the foot lands.
pub const LOOK_AHEAD: f32 = 0.3;
