//! The graph file (`mnet-graph/2`): serde model and loader. See docs/graph-format.md.

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use super::editor::{self, EditorData};
use super::limits::{MAX_FILE_BYTES, MAX_STRING_BYTES};
use super::migrate;
use crate::error::Error;

/// The format tag of the current version.
pub const FORMAT: &str = "mnet-graph/2";

/// A whole graph file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraphFile {
    /// Always [`FORMAT`] after [`load`] (older versions are migrated).
    pub format: String,
    /// Display name.
    #[serde(default)]
    pub name: String,
    /// Free text.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Rates and solver settings.
    #[serde(default)]
    pub settings: Settings,
    /// The nodes of the top-level graph.
    #[serde(default)]
    pub nodes: Vec<NodeDef>,
    /// Connections `"node.port" -> "node.port"`.
    #[serde(default)]
    pub edges: Vec<EdgeDef>,
    /// The character it drives: a shipped character's name or an embedded
    /// `mnet-character/1` object (docs/character-format.md); without one, the humanoid.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub character: Option<crate::character::CharacterRef>,
    /// The world it runs in: a shipped world's name or an embedded `mnet-world/1` object
    /// (docs/world-format.md); without one, the flat ground.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub world: Option<crate::world::WorldRef>,
    /// Reusable node groups, instantiated by nodes of type `template`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub templates: Vec<TemplateDef>,
    /// Controllers in sequence (templates of this file) and when to switch between them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sequence: Option<super::sequence::SequenceDef>,
    /// What the sampler may vary and how it judges a rollout (docs/sampler.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sampling: Option<crate::sampler::SamplingDef>,
    /// Editor-only data (frames, notes, collapsed nodes, reroutes, and anything else an
    /// editor keeps): checked and kept, meaningless to the core (see `editor.rs`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub editor: Option<EditorData>,
}

/// Simulation rates and solver settings carried by the graph file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Physics steps per second (default 1200). Must be a whole multiple of `anim_hz`.
    pub physics_hz: f32,
    /// Animation frames (graph evaluations) per second (default 60).
    pub anim_hz: f32,
    /// Rapier solver iterations per physics step (default 4).
    pub solver_iterations: usize,
    /// Mocap playback: pose the character by forward kinematics from its targets every frame,
    /// with no dynamics (default false: simulate). See docs/physics.md.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub kinematic: bool,
    /// The pose at time 0 has the pelvis at the `root/rotation` goal of time 0 instead of
    /// upright (default false), so a tracked clip starts in the clip's first pose.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub start_at_root_rotation: bool,
    /// The pelvis below this height (m above the ground) counts as a fall (default 0.5, as
    /// in SIMBICON-style push tests). A motion that crouches lower (a tracked squat) sets it
    /// lower.
    #[serde(skip_serializing_if = "is_default_fall_height")]
    pub fall_height: f32,
}

/// The fall rule's pelvis height unless a graph says otherwise (m).
pub const DEFAULT_FALL_HEIGHT: f32 = 0.5;

fn is_default_fall_height(h: &f32) -> bool {
    *h == DEFAULT_FALL_HEIGHT
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            physics_hz: 1200.0,
            anim_hz: 60.0,
            solver_iterations: 4,
            kinematic: false,
            start_at_root_rotation: false,
            fall_height: DEFAULT_FALL_HEIGHT,
        }
    }
}

impl Settings {
    /// Physics steps per animation frame (`physics_hz / anim_hz`, rounded).
    pub fn steps_per_frame(&self) -> usize {
        (self.physics_hz / self.anim_hz).round().max(1.0) as usize
    }
}

/// One node. `params` depend on the type (see the catalog); `position` and `label` are for
/// the editor only.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeDef {
    /// Unique within its graph (or template); letters, digits, `_` and `-`.
    pub id: String,
    /// Node type name from the catalog (or `template`).
    #[serde(rename = "type")]
    pub node_type: String,
    /// Parameters of the node type; missing ones take their defaults.
    #[serde(default, skip_serializing_if = "Map::is_empty")]
    pub params: Map<String, Value>,
    /// Editor position (x, y); ignored by the core.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<[f64; 2]>,
    /// Editor label; ignored by the core.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

/// A connection from an output port to an input port, each written `"node.port"`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EdgeDef {
    pub from: String,
    pub to: String,
}

/// A named group of nodes with exposed inputs and outputs (paper section 6.1: a network
/// "saved as a template to be used for other controllers or duplicated for other channels").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TemplateDef {
    /// Name used by instances (`"params": {"template": "<id>"}`).
    pub id: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Exposed inputs: each forwards to one or more inner input ports.
    #[serde(default)]
    pub inputs: Vec<TemplateInput>,
    /// Exposed outputs: each reads one inner output port.
    #[serde(default)]
    pub outputs: Vec<TemplateOutput>,
    pub nodes: Vec<NodeDef>,
    #[serde(default)]
    pub edges: Vec<EdgeDef>,
}

/// An exposed input of a template.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TemplateInput {
    /// Port name on instances.
    pub name: String,
    /// Inner input ports (`"node.port"`) that receive what is connected to it.
    pub to: Vec<String>,
}

/// An exposed output of a template.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TemplateOutput {
    /// Port name on instances.
    pub name: String,
    /// Inner output port (`"node.port"`) it reads.
    pub from: String,
}

/// Parse a graph file. `Error::Parse` (with line and column where the JSON is at fault) when
/// the text is not JSON, not a graph file, of an unknown version, or not shaped like a
/// graph; older versions are migrated to [`FORMAT`] first. Content (node types, params,
/// edges) is checked by [`super::compile`]. A leading UTF-8 byte order mark is skipped;
/// a file or a string over the limits (`super::limits`) is `Error::TooLarge`.
pub fn load(text: &str) -> Result<GraphFile, Error> {
    let text = crate::input::checked_text(text, "graph file", MAX_FILE_BYTES)?;
    let value: Value =
        serde_json::from_str(text).map_err(|e| Error::parse(format!("not valid JSON: {e}")))?;
    long_string(&value, &mut String::new())?;
    let version = match value.get("format") {
        Some(Value::String(f)) => f.clone(),
        Some(_) => {
            return Err(Error::parse(
                "not a graph file: \"format\" must be a string",
            ))
        }
        None => {
            return Err(Error::parse(
                "not a graph file: expected a JSON object with \"format\": \"mnet-graph/2\"",
            ))
        }
    };
    let parsed = if version == FORMAT {
        editor::check_limits(&value)?;
        super::sequence::check_limits(&value)?;
        // Parse the text again so that shape errors carry a line and column.
        serde_json::from_str::<GraphFile>(text)
    } else {
        let migrated = migrate::to_current(value)?;
        editor::check_limits(&migrated)?;
        serde_json::from_value::<GraphFile>(migrated).map_err(|e| {
            // A fault in what the migrations kept as it was: the text itself, parsed as it
            // is, gives the same error with its line and column.
            let said = e.to_string();
            serde_json::from_str::<GraphFile>(text)
                .err()
                .filter(|located| located.to_string().starts_with(&said))
                .unwrap_or(e)
        })
    };
    let file = parsed.map_err(|e| Error::parse(format!("graph file ({version}): {e}")))?;
    if let Some(data) = &file.editor {
        editor::check_shape(data)?;
    }
    Ok(file)
}

/// `Error::TooLarge` naming the first string (or key) longer than [`MAX_STRING_BYTES`] by
/// its JSON path (`nodes[3].label`). serde_json bounds the nesting at 128, so this recursion
/// is bounded too.
fn long_string(v: &Value, path: &mut String) -> Result<(), Error> {
    let too_long = |path: &str, len: usize| {
        Error::too_large(
            if path.is_empty() { "graph file" } else { path },
            format!("a string of {len} bytes is longer than the limit of {MAX_STRING_BYTES}"),
        )
    };
    match v {
        Value::String(s) if s.len() > MAX_STRING_BYTES => Err(too_long(path, s.len())),
        Value::Array(items) => {
            let nested = |v: &&Value| !(v.is_number() || v.is_boolean() || v.is_null());
            for (i, item) in items.iter().enumerate().filter(|(_, v)| nested(v)) {
                let len = path.len();
                path.push_str(&format!("[{i}]"));
                long_string(item, path)?;
                path.truncate(len);
            }
            Ok(())
        }
        Value::Object(map) => {
            for (k, item) in map {
                if k.len() > MAX_STRING_BYTES {
                    return Err(too_long(path, k.len()));
                }
                let len = path.len();
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(k);
                long_string(item, path)?;
                path.truncate(len);
            }
            Ok(())
        }
        _ => Ok(()),
    }
}

/// A graph file's text with `world` embedded in it in place of its own world (`mnet ...
/// --world`), as pretty JSON in the current format.
pub fn with_world(text: &str, world: &crate::world::WorldDef) -> Result<String, Error> {
    let mut file = load(text)?;
    file.world = Some(crate::world::WorldRef::embed(world));
    Ok(file.to_json())
}

/// A graph file's text with `character` embedded in it in place of its own character
/// (`mnet ... --character`), as pretty JSON in the current format.
pub fn with_character(
    text: &str,
    character: &crate::character::CharacterDef,
) -> Result<String, Error> {
    let mut file = load(text)?;
    file.character = Some(crate::character::CharacterRef::embed(character));
    Ok(file.to_json())
}

impl GraphFile {
    /// The character the file drives (see [`crate::character::resolve`]).
    pub fn character_def(&self) -> Result<crate::character::CharacterDef, Error> {
        crate::character::resolve(self.character.as_ref())
    }

    /// Pretty JSON of the file (current format).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
