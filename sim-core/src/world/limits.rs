//! Bounds on a world, checked before anything is allocated for it (the list of boxes, a
//! heightfield's cells): a world comes from anywhere (a share link, a download).

/// Bytes of a world file (a 1024 x 1024 heightfield written with 5 decimals is about 9 MB).
pub const MAX_WORLD_BYTES: usize = 16 << 20;
/// Boxes in one world (the rubble is 66; each box is one collider for rapier's broad phase).
pub const MAX_BOXES: usize = 10_000;
/// Heightfields in one world.
pub const MAX_HEIGHTFIELDS: usize = 64;
/// Rows or columns of one heightfield.
pub const MAX_HEIGHTFIELD_SIDE: usize = 1024;
/// Height samples of all heightfields together (4 MB of heights).
pub const MAX_HEIGHTFIELD_CELLS: usize = 1 << 20;
/// Largest coordinate of a position (m): far beyond any walk, and f32 keeps millimetres there.
pub const MAX_COORDINATE: f32 = 1000.0;
/// Largest size of a box or heightfield along one axis (m).
pub const MAX_EXTENT: f32 = 1000.0;
/// Smallest size along one axis (m): thinner boxes are not simulated reliably at 1200 Hz.
pub const MIN_EXTENT: f32 = 0.001;
/// Largest height of a heightfield sample above or below its position (m).
pub const MAX_HEIGHT: f32 = 100.0;
/// Largest friction coefficient (rubber on dry concrete is about 1).
pub const MAX_FRICTION: f32 = 10.0;
/// Bytes of a world's name and description.
pub const MAX_NAME_BYTES: usize = 1000;
