//! Where a graph's world comes from: its `world` field names a shipped world or embeds one;
//! without it the world is the flat ground.

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::{Map, Value};

use super::model::WorldDef;
use super::parse::from_value;
use super::shipped::{shipped, shipped_names};
use crate::error::Error;

/// A graph file's `world`: `"stairs-up-10cm"` or `{"format": "mnet-world/1", ...}`. The
/// embedded world is kept as written; [`resolve`] checks it (compile reports its issues).
#[derive(Debug, Clone, PartialEq)]
pub enum WorldRef {
    Shipped(String),
    Embedded(Map<String, Value>),
}

impl WorldRef {
    /// A world embedded as it serializes.
    pub fn embed(world: &WorldDef) -> Self {
        // A world always serializes to an object (its fields are plain numbers and lists).
        match serde_json::to_value(world) {
            Ok(Value::Object(map)) => WorldRef::Embedded(map),
            _ => WorldRef::Embedded(Map::new()),
        }
    }
}

impl Serialize for WorldRef {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            WorldRef::Shipped(name) => s.serialize_str(name),
            WorldRef::Embedded(map) => map.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for WorldRef {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        match Value::deserialize(d)? {
            Value::String(name) => Ok(WorldRef::Shipped(name)),
            Value::Object(map) => Ok(WorldRef::Embedded(map)),
            _ => Err(serde::de::Error::custom(
                "world: expected the name of a shipped world or a world object (mnet-world/1)",
            )),
        }
    }
}

/// The world a graph runs in: the shipped one it names, the one it embeds (checked, places
/// starting with `world.`), or the flat ground.
pub fn resolve(source: Option<&WorldRef>) -> Result<WorldDef, Error> {
    match source {
        None => Ok(WorldDef::flat()),
        Some(WorldRef::Shipped(name)) => shipped(name).ok_or_else(|| {
            Error::invalid(
                "world",
                format!(
                    "no shipped world \"{name}\"; the shipped worlds are {}",
                    shipped_names().join(", ")
                ),
            )
        }),
        Some(WorldRef::Embedded(map)) => from_value(&Value::Object(map.clone()), "world"),
    }
}
