//! The physics module's controllers: PD tracking (local or heading frame), and later
//! virtual forces, gravity compensation and the torso torque.

pub mod balance;
pub mod chain;
pub mod effectors;
pub mod gravity;
pub mod heading;
pub mod pd;
pub mod root_force;
pub mod targets;

pub use targets::{
    ControlTargets, EffectorTarget, JointTarget, Limb, TargetFrame, VirtualForceGains,
};
