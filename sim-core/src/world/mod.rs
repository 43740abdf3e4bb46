//! Worlds (`mnet-world/1`): the static terrain a character walks on, as data. A world is
//! boxes and heightfields on top of the ground plane y = 0, each with its friction; the
//! character starts at the origin facing +z. This module is the file format alone (the
//! model, strict parsing with errors naming their place, the limits, the shipped worlds and
//! how a graph names or embeds one); `physics::terrain` builds it into shapes for rapier and
//! the terrain sensors. See docs/world-format.md.

mod limits;
mod model;
mod parse;
mod shipped;
mod source;

pub use limits::{
    MAX_BOXES, MAX_COORDINATE, MAX_EXTENT, MAX_FRICTION, MAX_HEIGHT, MAX_HEIGHTFIELDS,
    MAX_HEIGHTFIELD_CELLS, MAX_HEIGHTFIELD_SIDE, MAX_NAME_BYTES, MAX_WORLD_BYTES, MIN_EXTENT,
};
pub use model::{BoxDef, HeightfieldDef, WorldDef, DEFAULT_GROUND_FRICTION, FORMAT};
pub use parse::{from_value, load};
pub use shipped::{shipped, shipped_list_json, shipped_names, SHIPPED};
pub use source::{resolve, WorldRef};
