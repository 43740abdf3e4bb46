//! Motion Networks simulation core.
//!
//! The only place that knows what a node means: the character, the physics, the
//! controllers, the trajectories and the T-DAG graph. The wasm facade (`wasm`) and the
//! native `mnet` command line (`cli`: arguments, files and printing only) are thin layers
//! over the same code.

pub mod anim;
pub mod character;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod control;
pub mod error;
pub mod graph;
pub mod input;
pub mod math;
pub mod mocap;
pub mod physics;
pub mod robustness;
pub mod sampler;
pub mod sim;
pub mod track;
pub mod world;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::{Error, Issue};
