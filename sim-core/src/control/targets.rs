//! `ControlTargets`: everything the animation side (the T-DAG) tells the physics side each
//! 60 Hz frame. The graph writes it through channels; the controllers read it every physics
//! step. Values not set by the graph keep the character's rest defaults.

use serde::Serialize;

/// Which frame a joint's target is expressed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TargetFrame {
    /// Relative to the parent body (the usual PD target).
    Local,
    /// Relative to the character's heading frame (root yaw only), as SIMBICON's torso and swing hip.
    Heading,
}

/// Per-joint target: angles about the joint's x, y, z axes (radians) plus an offset that is
/// added before tracking. The rotation is `q = Rz(z) * Ry(y) * Rx(x)` of angle + offset.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JointTarget {
    pub angle: [f32; 3],
    pub offset: [f32; 3],
    pub frame: TargetFrame,
    /// Per-joint stiffness multiplier (scales kp and kd).
    pub stiffness: f32,
}

impl Default for JointTarget {
    fn default() -> Self {
        Self {
            angle: [0.0; 3],
            offset: [0.0; 3],
            frame: TargetFrame::Local,
            stiffness: 1.0,
        }
    }
}

/// Which limb an end-effector goal belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Limb {
    LeftFoot,
    RightFoot,
    LeftHand,
    RightHand,
}

impl Limb {
    pub const ALL: [Limb; 4] = [
        Limb::LeftFoot,
        Limb::RightFoot,
        Limb::LeftHand,
        Limb::RightHand,
    ];
    pub fn name(self) -> &'static str {
        match self {
            Limb::LeftFoot => "left_foot",
            Limb::RightFoot => "right_foot",
            Limb::LeftHand => "left_hand",
            Limb::RightHand => "right_hand",
        }
    }
}

/// An end-effector goal in the character (heading) frame, solved by analytic IK; `None` fields
/// leave the limb's joint targets as they are.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct EffectorTarget {
    /// Position relative to the character frame origin (root projected on the ground), metres.
    pub position: Option<[f32; 3]>,
    /// Rotation (x, y, z angles, radians) of the end body in the character frame.
    pub rotation: Option<[f32; 3]>,
}

/// Gains of the virtual-force terms (section 4.2). Zero disables a term.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VirtualForceGains {
    /// COM position (over the support point) kp, kd per sagittal/coronal (N/m, N s/m).
    pub com_kp: f32,
    pub com_kd: f32,
    /// COM velocity tracking gain (N s/m).
    pub com_velocity: f32,
    /// Swing-foot position gains.
    pub swing_kp: f32,
    pub swing_kd: f32,
    /// Hand reach gains.
    pub hand_kp: f32,
    pub hand_kd: f32,
    /// Torso (root) orientation torque gains, distributed to the stance leg(s).
    pub torso_kp: f32,
    pub torso_kd: f32,
    /// Gravity compensation multiplier (0 off, 1 full) for the upper body.
    pub gravity_comp: f32,
    /// Root position virtual force kp, kd (1/s^2, 1/s; scaled by the mass), through the
    /// stance legs towards the root position goal.
    pub root_kp: f32,
    pub root_kd: f32,
}

impl VirtualForceGains {
    /// The gains' names (`gain/<name>` channels), in index order.
    pub const NAMES: [&'static str; 12] = [
        "com_kp",
        "com_kd",
        "com_velocity",
        "swing_kp",
        "swing_kd",
        "hand_kp",
        "hand_kd",
        "torso_kp",
        "torso_kd",
        "gravity_comp",
        "root_kp",
        "root_kd",
    ];

    /// The gain named `NAMES[i]` (the last one past the end).
    pub fn get(&self, i: usize) -> &f32 {
        match i {
            0 => &self.com_kp,
            1 => &self.com_kd,
            2 => &self.com_velocity,
            3 => &self.swing_kp,
            4 => &self.swing_kd,
            5 => &self.hand_kp,
            6 => &self.hand_kd,
            7 => &self.torso_kp,
            8 => &self.torso_kd,
            9 => &self.gravity_comp,
            10 => &self.root_kp,
            _ => &self.root_kd,
        }
    }

    /// The gain named `NAMES[i]`, to write (the last one past the end).
    pub fn get_mut(&mut self, i: usize) -> &mut f32 {
        match i {
            0 => &mut self.com_kp,
            1 => &mut self.com_kd,
            2 => &mut self.com_velocity,
            3 => &mut self.swing_kp,
            4 => &mut self.swing_kd,
            5 => &mut self.hand_kp,
            6 => &mut self.hand_kd,
            7 => &mut self.torso_kp,
            8 => &mut self.torso_kd,
            9 => &mut self.gravity_comp,
            10 => &mut self.root_kp,
            _ => &mut self.root_kd,
        }
    }
}

impl Default for VirtualForceGains {
    fn default() -> Self {
        Self {
            com_kp: 0.0,
            com_kd: 0.0,
            com_velocity: 0.0,
            swing_kp: 0.0,
            swing_kd: 0.0,
            hand_kp: 0.0,
            hand_kd: 0.0,
            torso_kp: 0.0,
            torso_kd: 0.0,
            gravity_comp: 0.0,
            root_kp: 0.0,
            root_kd: 0.0,
        }
    }
}

/// Everything one animation frame asks of the physics module.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ControlTargets {
    /// One entry per joint of the character, in the character file's order.
    pub joints: Vec<JointTarget>,
    /// Global stiffness multiplier (scales every joint's kp and kd).
    pub stiffness: f32,
    /// true: the left foot is the stance foot; false: the right.
    pub stance_left: bool,
    /// Both feet count as stance (double support).
    pub double_support: bool,
    /// Desired COM velocity in the character frame (x lateral, z forward), m/s.
    pub com_velocity: [f32; 3],
    /// 0 heel .. 1 toe: where along the foot the COM should be.
    pub toe_heel_ratio: f32,
    /// 0 centred between feet .. 1 outer edge of the stance foot.
    pub stance_swing_ratio: f32,
    /// End-effector goals, indexed by `Limb as usize`.
    pub effectors: [EffectorTarget; 4],
    /// Root (pelvis) orientation goal in the heading frame (x, y, z angles), if set.
    pub root_rotation: Option<[f32; 3]>,
    /// Root position goal in the character frame, if set (used with feet IK).
    pub root_position: Option<[f32; 3]>,
    pub gains: VirtualForceGains,
}

impl ControlTargets {
    /// Rest targets for a character with `joint_count` joints: zero angles, unit stiffness.
    pub fn rest(joint_count: usize) -> Self {
        Self {
            joints: vec![JointTarget::default(); joint_count],
            stiffness: 1.0,
            stance_left: true,
            double_support: true,
            com_velocity: [0.0; 3],
            toe_heel_ratio: 0.5,
            stance_swing_ratio: 0.0,
            effectors: [EffectorTarget::default(); 4],
            root_rotation: None,
            root_position: None,
            gains: VirtualForceGains::default(),
        }
    }
}
