//! Explicit migrations from older graph formats to [`super::FORMAT`].
//!
//! Each migration turns one version's JSON into the next; [`to_current`] chains them.
//! Adding a version = adding one function and one row to [`MIGRATIONS`].

use serde_json::{json, Map, Value};

use super::format::FORMAT;
use crate::error::Error;

/// One step: from format tag, to format tag, rewrite.
type Migration = (
    &'static str,
    &'static str,
    fn(Value) -> Result<Value, String>,
);

/// All known migrations, oldest first.
const MIGRATIONS: &[Migration] = &[
    ("mnet-graph/0", "mnet-graph/1", v0_to_v1),
    ("mnet-graph/1", "mnet-graph/2", v1_to_v2),
];

/// Format tags this build can read.
pub fn readable_formats() -> Vec<&'static str> {
    let mut v: Vec<&str> = MIGRATIONS.iter().map(|m| m.0).collect();
    v.push(FORMAT);
    v
}

/// Migrate a parsed file of any known version to the current one.
pub(crate) fn to_current(mut value: Value) -> Result<Value, Error> {
    for _ in 0..=MIGRATIONS.len() {
        let version = value
            .get("format")
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_string();
        if version == FORMAT {
            return Ok(value);
        }
        let Some(step) = MIGRATIONS.iter().find(|m| m.0 == version) else {
            return Err(Error::parse(format!(
                "unsupported graph format \"{version}\"; this build reads {}",
                readable_formats().join(", ")
            )));
        };
        value = (step.2)(value).map_err(|e| Error::parse(format!("migrating {version}: {e}")))?;
        value["format"] = Value::String(step.1.to_string());
    }
    Err(Error::parse("graph format migrations did not converge"))
}

/// `mnet-graph/0`, the first draft: top-level `anim_rate` / `physics_rate`; nodes with
/// `kind`, editor `x` / `y`, and their parameters inline; an output node drives one
/// `channel`; connections in `links` as `{"from": [node, port], "to": [node, port]}`.
fn v0_to_v1(v: Value) -> Result<Value, String> {
    let Value::Object(mut top) = v else {
        return Err("the file is not an object".into());
    };
    let mut settings = Map::new();
    if let Some(r) = top.remove("anim_rate") {
        settings.insert("anim_hz".into(), r);
    }
    if let Some(r) = top.remove("physics_rate") {
        settings.insert("physics_hz".into(), r);
    }
    let nodes = match top.remove("nodes") {
        None => Vec::new(),
        Some(Value::Array(nodes)) => nodes
            .into_iter()
            .map(node_v0_to_v1)
            .collect::<Result<_, _>>()?,
        Some(_) => return Err("\"nodes\" must be an array".into()),
    };
    let edges = match top.remove("links") {
        None => Vec::new(),
        Some(Value::Array(links)) => links
            .into_iter()
            .map(link_v0_to_v1)
            .collect::<Result<_, _>>()?,
        Some(_) => return Err("\"links\" must be an array".into()),
    };
    let mut out = Map::new();
    out.insert("format".into(), json!("mnet-graph/1"));
    for key in ["name", "description"] {
        if let Some(v) = top.remove(key) {
            out.insert(key.into(), v);
        }
    }
    top.remove("format");
    if let Some((key, _)) = top.iter().next() {
        return Err(format!("unknown field \"{key}\""));
    }
    out.insert("settings".into(), Value::Object(settings));
    out.insert("nodes".into(), Value::Array(nodes));
    out.insert("edges".into(), Value::Array(edges));
    Ok(Value::Object(out))
}

fn node_v0_to_v1(node: Value) -> Result<Value, String> {
    let Value::Object(mut n) = node else {
        return Err("a node is not an object".into());
    };
    let id = n.remove("id").ok_or("a node has no \"id\"")?;
    let kind = n
        .remove("kind")
        .ok_or_else(|| format!("node {id} has no \"kind\""))?;
    let mut out = Map::new();
    out.insert("id".into(), id);
    out.insert("type".into(), kind.clone());
    if let (Some(x), Some(y)) = (n.remove("x"), n.remove("y")) {
        out.insert("position".into(), json!([x, y]));
    }
    if let Some(label) = n.remove("label") {
        out.insert("label".into(), label);
    }
    let mut params = n;
    if kind == "output" {
        if let Some(c) = params.remove("channel") {
            params.insert("channels".into(), json!([c]));
        }
    }
    out.insert("params".into(), Value::Object(params));
    Ok(Value::Object(out))
}

fn link_v0_to_v1(link: Value) -> Result<Value, String> {
    let end = |v: Option<&Value>| -> Result<String, String> {
        match v.and_then(Value::as_array).map(Vec::as_slice) {
            Some([Value::String(node), Value::String(port)]) => Ok(format!("{node}.{port}")),
            _ => Err("a link end must be [node, port]".into()),
        }
    };
    Ok(json!({"from": end(link.get("from"))?, "to": end(link.get("to"))?}))
}

/// The names `mnet-graph/2` gives a meaning to in the `editor` section.
const EDITOR_KEYS: [&str; 4] = ["frames", "notes", "collapsed", "reroutes"];

/// `mnet-graph/1` kept any JSON value as `editor`, uninterpreted. `mnet-graph/2` reads
/// frames, notes, collapsed nodes and reroutes there, so what a /1 file kept under those
/// names (written by some other tool: this editor wrote none) moves to `editor.v1`, where
/// it is kept and not misread; an `editor` that is not an object moves there whole.
/// Nothing else changes.
fn v1_to_v2(v: Value) -> Result<Value, String> {
    let Value::Object(mut top) = v else {
        return Err("the file is not an object".into());
    };
    match top.remove("editor") {
        None | Some(Value::Null) => {}
        Some(Value::Object(mut editor)) => {
            let mut old = Map::new();
            for key in EDITOR_KEYS.iter().chain(&["v1"]) {
                if let Some(value) = editor.remove(*key) {
                    old.insert((*key).into(), value);
                }
            }
            if !old.is_empty() {
                editor.insert("v1".into(), Value::Object(old));
            }
            top.insert("editor".into(), Value::Object(editor));
        }
        Some(other) => {
            top.insert("editor".into(), json!({ "v1": other }));
        }
    }
    Ok(Value::Object(top))
}
