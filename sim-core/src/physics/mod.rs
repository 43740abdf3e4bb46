//! The rapier world: ground, terrain, characters, stepping, external pushes, sensors.

pub mod anchor;
pub mod measure;
pub mod push;
pub mod sensors;
pub mod terrain;
pub mod view;
pub mod world;

pub use push::Push;
pub use sensors::{FootContact, Sensors};
pub use terrain::{GroundPoint, Terrain};
pub use view::{CharacterMut, CharacterRef};
pub use world::{PhysicsSettings, World};
