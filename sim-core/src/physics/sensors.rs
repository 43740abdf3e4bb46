//! What the simulation measures every physics step. Feedback nodes of the graph read the
//! values of the previous step from here.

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
    /// Sum of the magnitudes of all joint torques applied in the step (N m).
    pub total_torque: f32,
    /// Pelvis (root) height above the ground (m).
    pub root_height: f32,
}
