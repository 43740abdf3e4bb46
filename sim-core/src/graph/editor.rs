//! The file's `editor` section (`mnet-graph/2`): frames, notes, collapsed nodes and reroute
//! points on wires, as the node editor draws them. The core reads them, checks their shape
//! and limits, and writes them back; it never interprets them. Frames and notes are not
//! nodes of the T-DAG and nothing here changes what the graph computes. See
//! docs/graph-format.md, *Editor data*.

use std::collections::{HashMap, HashSet};

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use super::format::{EdgeDef, GraphFile, NodeDef};
use super::limits::{
    MAX_FRAMES, MAX_FRAME_LABEL_CHARS, MAX_NODES, MAX_NOTES, MAX_NOTE_CHARS, MAX_NOTE_SIZE,
    MAX_REROUTE_POINTS,
};
use crate::error::{Error, Issue};

/// What the editor keeps beside the graph.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, ts_rs::TS)]
pub struct EditorData {
    /// Titled, coloured boxes around nodes (and notes) that move together.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[ts(as = "Option<Vec<FrameDef>>", optional)]
    pub frames: Vec<FrameDef>,
    /// Free text on the canvas.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[ts(as = "Option<Vec<NoteDef>>", optional)]
    pub notes: Vec<NoteDef>,
    /// Ids of the nodes drawn as their header only.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[ts(as = "Option<Vec<String>>", optional)]
    pub collapsed: Vec<String>,
    /// Points a wire is drawn through.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[ts(as = "Option<Vec<RerouteDef>>", optional)]
    pub reroutes: Vec<RerouteDef>,
    /// Anything else an editor keeps (a viewport, ...), verbatim.
    #[serde(flatten)]
    #[ts(skip)]
    pub other: Map<String, Value>,
}

/// A frame: its box is drawn around its members (Blender's frame with Shrink on).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(deny_unknown_fields)]
pub struct FrameDef {
    /// Unique among the frames; the same characters as a node id.
    pub id: String,
    /// The title.
    #[serde(default)]
    pub label: String,
    /// `#rrggbb`; the editor's default colour when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub color: Option<String>,
    /// The node ids it holds (a node is in one frame at most).
    #[serde(default)]
    pub nodes: Vec<String>,
    /// The note ids it holds.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[ts(as = "Option<Vec<String>>", optional)]
    pub notes: Vec<String>,
    /// Drawn as its header only, its members hidden; wires end at the header.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    #[ts(as = "Option<bool>", optional)]
    pub collapsed: bool,
}

/// A note: text in a box.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(deny_unknown_fields)]
pub struct NoteDef {
    /// Unique among the notes; the same characters as a node id.
    pub id: String,
    #[serde(default)]
    pub text: String,
    /// Top-left corner, in canvas units.
    pub position: [f64; 2],
    /// Width and height; the editor's default when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub size: Option<[f64; 2]>,
}

/// The points one wire (`from` -> `to`, as in `edges`) is drawn through, in order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(deny_unknown_fields)]
pub struct RerouteDef {
    pub from: String,
    pub to: String,
    pub points: Vec<[f64; 2]>,
}

/// The limits on the editor section, checked on the parsed JSON before the typed section
/// (and the editor's boxes for it) are built: counts first, then the lengths of texts,
/// naming the frame or note.
pub(crate) fn check_limits(file: &Value) -> Result<(), Error> {
    let Some(editor) = file.get("editor") else {
        return Ok(());
    };
    let list = |key: &str| editor.get(key).and_then(Value::as_array);
    let count = |key: &str, what: &str, max: usize| match list(key) {
        Some(items) if items.len() > max => Err(Error::too_large(
            format!("editor.{key}"),
            format!("{} {what} are more than the limit of {max}", items.len()),
        )),
        _ => Ok(()),
    };
    count("frames", "frames", MAX_FRAMES)?;
    count("notes", "notes", MAX_NOTES)?;
    count("collapsed", "collapsed nodes", MAX_NODES)?;
    for (i, frame) in list("frames").into_iter().flatten().enumerate() {
        let members = frame
            .get("nodes")
            .and_then(Value::as_array)
            .map_or(0, Vec::len);
        if members > MAX_NODES {
            return Err(Error::too_large(
                format!("editor.frames[{i}]"),
                format!(
                    "frame {}: {members} nodes are more than the limit of {MAX_NODES}",
                    id_of(frame)
                ),
            ));
        }
        text_limit(frame, "label", MAX_FRAME_LABEL_CHARS, || {
            (
                format!("editor.frames[{i}].label"),
                format!("frame {}", id_of(frame)),
            )
        })?;
    }
    for (i, note) in list("notes").into_iter().flatten().enumerate() {
        text_limit(note, "text", MAX_NOTE_CHARS, || {
            (
                format!("editor.notes[{i}].text"),
                format!("note {}", id_of(note)),
            )
        })?;
    }
    let points: usize = list("reroutes")
        .into_iter()
        .flatten()
        .map(|r| {
            r.get("points")
                .and_then(Value::as_array)
                .map_or(0, Vec::len)
        })
        .fold(0, usize::saturating_add);
    if points > MAX_REROUTE_POINTS {
        return Err(Error::too_large(
            "editor.reroutes",
            format!("{points} reroute points are more than the limit of {MAX_REROUTE_POINTS}"),
        ));
    }
    Ok(())
}

fn text_limit(
    item: &Value,
    key: &str,
    max: usize,
    place: impl Fn() -> (String, String),
) -> Result<(), Error> {
    let Some(text) = item.get(key).and_then(Value::as_str) else {
        return Ok(());
    };
    let chars = text.chars().count();
    if chars <= max {
        return Ok(());
    }
    let (place, what) = place();
    Err(Error::too_large(
        place,
        format!("{what}: {chars} characters are more than the limit of {max}"),
    ))
}

/// `"the_id"` of a frame or note in a message (short: the id limit is 100 characters).
fn id_of(item: &Value) -> String {
    match item.get("id").and_then(Value::as_str) {
        Some(id) => format!("\"{}\"", id.chars().take(100).collect::<String>()),
        None => "without an id".into(),
    }
}

fn valid_id(id: &str) -> bool {
    (1..=100).contains(&id.len())
        && id
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
}

fn valid_color(c: &str) -> bool {
    c.len() == 7 && c.starts_with('#') && c[1..].bytes().all(|b| b.is_ascii_hexdigit())
}

/// The rules the shape alone cannot say: ids well formed and unique, colours, sizes, a node
/// or note in one frame at most, one reroute entry per wire. Every problem at once, each
/// naming its frame, note or wire.
pub(crate) fn check_shape(data: &EditorData) -> Result<(), Error> {
    let mut issues = Vec::new();
    let mut frame_ids = HashSet::new();
    let mut framed_nodes: HashMap<&str, &str> = HashMap::new();
    let mut framed_notes: HashMap<&str, &str> = HashMap::new();
    for (i, f) in data.frames.iter().enumerate() {
        let place = format!("editor.frames[{i}]");
        if !valid_id(&f.id) {
            issues.push(Issue::new(
                &place,
                format!(
                    "frame id \"{}\" must be 1 to 100 of A-Z a-z 0-9 _ -",
                    short(&f.id)
                ),
            ));
        } else if !frame_ids.insert(f.id.as_str()) {
            issues.push(Issue::new(
                &place,
                format!("frame \"{}\" appears twice", f.id),
            ));
        }
        if let Some(c) = f.color.as_deref().filter(|c| !valid_color(c)) {
            issues.push(Issue::new(
                format!("{place}.color"),
                format!(
                    "frame \"{}\": colour \"{}\" is not #rrggbb",
                    short(&f.id),
                    short(c)
                ),
            ));
        }
        for (members, taken, what) in [
            (&f.nodes, &mut framed_nodes, "node"),
            (&f.notes, &mut framed_notes, "note"),
        ] {
            for m in members {
                if let Some(other) = taken.insert(m, &f.id) {
                    issues.push(Issue::new(
                        &place,
                        format!(
                            "frame \"{}\": {what} \"{}\" is already in frame \"{other}\"",
                            short(&f.id),
                            short(m)
                        ),
                    ));
                }
            }
        }
    }
    let mut note_ids = HashSet::new();
    for (i, n) in data.notes.iter().enumerate() {
        let place = format!("editor.notes[{i}]");
        if !valid_id(&n.id) {
            issues.push(Issue::new(
                &place,
                format!(
                    "note id \"{}\" must be 1 to 100 of A-Z a-z 0-9 _ -",
                    short(&n.id)
                ),
            ));
        } else if !note_ids.insert(n.id.as_str()) {
            issues.push(Issue::new(
                &place,
                format!("note \"{}\" appears twice", n.id),
            ));
        }
        if let Some([w, h]) = n.size {
            if !(1.0..=MAX_NOTE_SIZE).contains(&w) || !(1.0..=MAX_NOTE_SIZE).contains(&h) {
                issues.push(Issue::new(
                    format!("{place}.size"),
                    format!(
                        "note \"{}\": a size must be 1 to {MAX_NOTE_SIZE} wide and high",
                        short(&n.id)
                    ),
                ));
            }
        }
    }
    let mut wires = HashSet::new();
    for (i, r) in data.reroutes.iter().enumerate() {
        if !wires.insert((r.from.as_str(), r.to.as_str())) {
            issues.push(Issue::new(
                format!("editor.reroutes[{i}]"),
                format!(
                    "the wire {} -> {} has reroute points twice",
                    short(&r.from),
                    short(&r.to)
                ),
            ));
        }
    }
    if issues.is_empty() {
        Ok(())
    } else {
        Err(Error::Invalid(issues))
    }
}

fn short(s: &str) -> String {
    s.chars().take(100).collect()
}

/// Editor data naming what the graph does not have (a deleted node still in a frame, points
/// of a wire that is gone): warnings, since the editor drops them and the graph runs as is.
pub fn editor_warnings(file: &GraphFile) -> Vec<Issue> {
    let Some(data) = &file.editor else {
        return Vec::new();
    };
    let nodes: HashSet<&str> = file.nodes.iter().map(|n: &NodeDef| n.id.as_str()).collect();
    let notes: HashSet<&str> = data.notes.iter().map(|n| n.id.as_str()).collect();
    let wires: HashSet<(&str, &str)> = file
        .edges
        .iter()
        .map(|e: &EdgeDef| (e.from.as_str(), e.to.as_str()))
        .collect();
    let mut out = Vec::new();
    for (i, f) in data.frames.iter().enumerate() {
        for (j, n) in f
            .nodes
            .iter()
            .enumerate()
            .filter(|(_, n)| !nodes.contains(n.as_str()))
        {
            out.push(Issue::new(
                format!("editor.frames[{i}].nodes[{j}]"),
                format!(
                    "frame \"{}\" holds node \"{}\", which is not in the graph",
                    f.id,
                    short(n)
                ),
            ));
        }
        for (j, n) in f
            .notes
            .iter()
            .enumerate()
            .filter(|(_, n)| !notes.contains(n.as_str()))
        {
            out.push(Issue::new(
                format!("editor.frames[{i}].notes[{j}]"),
                format!(
                    "frame \"{}\" holds note \"{}\", which is not in the editor data",
                    f.id,
                    short(n)
                ),
            ));
        }
    }
    for (i, n) in data
        .collapsed
        .iter()
        .enumerate()
        .filter(|(_, n)| !nodes.contains(n.as_str()))
    {
        out.push(Issue::new(
            format!("editor.collapsed[{i}]"),
            format!("node \"{}\" is not in the graph", short(n)),
        ));
    }
    for (i, r) in data.reroutes.iter().enumerate() {
        if !wires.contains(&(r.from.as_str(), r.to.as_str())) {
            out.push(Issue::new(
                format!("editor.reroutes[{i}]"),
                format!(
                    "the wire {} -> {} is not in the graph",
                    short(&r.from),
                    short(&r.to)
                ),
            ));
        }
    }
    out
}
