//! The world as data: what a world file says, checked (see `parse`), with every default
//! filled in. Serialized it is a valid world file again (the web app draws it from that).

use serde::Serialize;

/// The format tag of the current version.
pub const FORMAT: &str = "mnet-world/1";

/// Friction of the ground plane when a world does not say (and of the flat world).
pub const DEFAULT_GROUND_FRICTION: f32 = 0.9;

/// A whole world: the ground plane y = 0 and static boxes and heightfields on it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorldDef {
    pub format: String,
    pub name: String,
    #[serde(skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Friction coefficient of the ground plane.
    pub ground_friction: f32,
    pub boxes: Vec<BoxDef>,
    pub heightfields: Vec<HeightfieldDef>,
}

/// A static box.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoxDef {
    /// Full extents along the box's own x, y, z (m).
    pub size: [f32; 3],
    /// Centre (m, world frame).
    pub position: [f32; 3],
    /// A three.js `Euler` in 'XYZ' order (radians): the rotation `Rx * Ry * Rz`.
    pub rotation: [f32; 3],
    /// Friction coefficient (the file's or the world's `ground_friction`).
    pub friction: f32,
}

/// A static heightfield: a grid of heights over a rectangle of the x-z plane.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeightfieldDef {
    /// Full extents along x and z (m); the grid spans them evenly.
    pub size: [f32; 2],
    /// Centre of the rectangle (m); heights are added to its y.
    pub position: [f32; 3],
    /// Rows from -z to +z, each from -x to +x (m): at least 2 x 2, every row as long.
    pub heights: Vec<Vec<f32>>,
    pub friction: f32,
}

impl WorldDef {
    /// The world of a graph that names none: the ground plane alone.
    pub fn flat() -> Self {
        WorldDef {
            format: FORMAT.to_string(),
            name: "flat".to_string(),
            description: String::new(),
            ground_friction: DEFAULT_GROUND_FRICTION,
            boxes: Vec::new(),
            heightfields: Vec::new(),
        }
    }

    /// Nothing but the ground plane.
    pub fn is_flat(&self) -> bool {
        self.boxes.is_empty() && self.heightfields.is_empty()
    }

    /// The world file's JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}
