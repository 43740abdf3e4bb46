//! The rapier world: ground, stepping, external pushes, sensors.

pub mod anchor;
pub mod measure;
pub mod push;
pub mod sensors;
pub mod world;

pub use push::Push;
pub use sensors::{FootContact, Sensors};
pub use world::{PhysicsSettings, World};
