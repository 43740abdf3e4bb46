//! The shipped worlds (`worlds/*.json` at the repository root, made by
//! `scripts/build-worlds.mjs`), compiled in like the humanoid, so the wasm build and the
//! container's static `mnet` have them without any file.

use super::model::WorldDef;
use super::parse::load;

macro_rules! shipped_worlds {
    ($($name:literal),* $(,)?) => {
        /// Every shipped world: its name (the file's stem) and its text.
        pub const SHIPPED: &[(&str, &str)] = &[
            $(($name, include_str!(concat!("../../../worlds/", $name, ".json")))),*
        ];
    };
}

shipped_worlds!(
    "slope-up-5",
    "slope-down-5",
    "slope-up-10",
    "slope-down-10",
    "stairs-up-10cm",
    "stairs-down-10cm",
    "stairs-up-15cm",
    "stairs-down-15cm",
    "rubble",
    "beam",
    "ice",
);

/// The names of the shipped worlds, in the order above.
pub fn shipped_names() -> Vec<&'static str> {
    SHIPPED.iter().map(|(n, _)| *n).collect()
}

/// A shipped world by name (`None` for an unknown name).
pub fn shipped(name: &str) -> Option<WorldDef> {
    let (_, text) = SHIPPED.iter().find(|(n, _)| *n == name)?;
    Some(load(text).expect("the shipped worlds are valid (tests/it/world.rs)"))
}

/// The shipped worlds as JSON `[{"name", "description"}]` (the editor's world picker).
pub fn shipped_list_json() -> String {
    let list: Vec<serde_json::Value> = SHIPPED
        .iter()
        .filter_map(|(name, _)| shipped(name))
        .map(|w| serde_json::json!({ "name": w.name, "description": w.description }))
        .collect();
    serde_json::Value::Array(list).to_string()
}
