//! Reading a world: strict (an unknown field is an error, so a typo never passes silently),
//! every problem named by its place (`boxes[3].size[1]`, `world.boxes[3].size[1]` inside a
//! graph), and the counts checked against the limits before anything is built from them.

use serde_json::{Map, Value};

use super::limits::*;
use super::model::{BoxDef, HeightfieldDef, WorldDef, DEFAULT_GROUND_FRICTION, FORMAT};
use crate::error::{Error, Issue};
use crate::input::{checked_text, num};

/// Largest rotation angle (radians): a round number just over a whole turn (2 pi is
/// 6.28319), so every orientation can be written and 2 pi rounded up too.
#[allow(clippy::approx_constant)]
const MAX_ANGLE: f32 = 6.2832;

const WORLD_FIELDS: [&str; 6] = [
    "format",
    "name",
    "description",
    "ground_friction",
    "boxes",
    "heightfields",
];
const BOX_FIELDS: [&str; 4] = ["size", "position", "rotation", "friction"];
const HEIGHTFIELD_FIELDS: [&str; 4] = ["size", "position", "heights", "friction"];

/// Parse a world file's text. `Error::Parse` when it is not JSON or not a world file,
/// `Error::TooLarge` over a limit, `Error::Invalid` listing every wrong field by its place.
pub fn load(text: &str) -> Result<WorldDef, Error> {
    let text = checked_text(text, "world file", MAX_WORLD_BYTES)?;
    let value: Value = serde_json::from_str(text)
        .map_err(|e| Error::parse(format!("world file: not valid JSON: {e}")))?;
    if !matches!(value.get("format"), Some(Value::String(_))) {
        return Err(Error::parse(format!(
            "not a world file: expected a JSON object with \"format\": \"{FORMAT}\""
        )));
    }
    from_value(&value, "")
}

/// A world from JSON already parsed; `prefix` is where it sits (`"world"` in a graph file,
/// `""` for a world file) and starts every place named in an error.
pub fn from_value(value: &Value, prefix: &str) -> Result<WorldDef, Error> {
    let mut r = Reader {
        prefix,
        issues: Vec::new(),
    };
    let world = r.world(value)?;
    match world {
        Some(w) if r.issues.is_empty() => Ok(w),
        _ => Err(Error::Invalid(r.issues)),
    }
}

/// Walks the JSON, noting every issue; returns `None` where a part cannot be read.
struct Reader<'p> {
    prefix: &'p str,
    issues: Vec<Issue>,
}

/// A number's allowed range and what it is, for the message.
struct Range {
    min: f32,
    max: f32,
    what: &'static str,
}

const SIZE: Range = Range {
    min: MIN_EXTENT,
    max: MAX_EXTENT,
    what: "a size in metres",
};
const COORDINATE: Range = Range {
    min: -MAX_COORDINATE,
    max: MAX_COORDINATE,
    what: "a coordinate in metres",
};
const ANGLE: Range = Range {
    min: -MAX_ANGLE,
    max: MAX_ANGLE,
    what: "an angle in radians",
};
const FRICTION: Range = Range {
    min: 0.0,
    max: MAX_FRICTION,
    what: "a friction coefficient",
};
const HEIGHT: Range = Range {
    min: -MAX_HEIGHT,
    max: MAX_HEIGHT,
    what: "a height in metres",
};

/// What a JSON value is, for messages.
fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "an object",
    }
}

impl Reader<'_> {
    fn place(&self, path: &str) -> String {
        match (self.prefix.is_empty(), path.is_empty()) {
            (true, true) => "world file".to_string(),
            (true, false) => path.to_string(),
            (false, true) => self.prefix.to_string(),
            (false, false) => format!("{}.{path}", self.prefix),
        }
    }

    fn fail(&mut self, path: &str, message: impl Into<String>) {
        let place = self.place(path);
        self.issues.push(Issue::new(place, message));
    }

    fn too_large(&self, path: &str, message: String) -> Error {
        Error::too_large(self.place(path), message)
    }

    /// `v` as an object with only `allowed` keys (each other key is an issue).
    fn object<'v>(
        &mut self,
        v: &'v Value,
        path: &str,
        allowed: &[&str],
    ) -> Option<&'v Map<String, Value>> {
        let Value::Object(map) = v else {
            self.fail(path, format!("must be an object, found {}", kind(v)));
            return None;
        };
        for key in map.keys().filter(|k| !allowed.contains(&k.as_str())) {
            let at = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            self.fail(
                &at,
                format!("unknown field; the fields are {}", allowed.join(", ")),
            );
        }
        Some(map)
    }

    /// A number in `range`, `default` when absent (absent and no default: an issue).
    fn number(
        &mut self,
        v: Option<&Value>,
        path: &str,
        range: &Range,
        default: Option<f32>,
    ) -> Option<f32> {
        let Some(v) = v else {
            if default.is_none() {
                self.fail(path, format!("missing: expected {}", range.what));
            }
            return default;
        };
        let Some(x) = v.as_f64() else {
            self.fail(path, format!("must be {}, found {}", range.what, kind(v)));
            return None;
        };
        let x32 = x as f32;
        if !x32.is_finite() || !(range.min as f64..=range.max as f64).contains(&x) {
            self.fail(
                path,
                format!(
                    "must be {} from {} to {}, found {}",
                    range.what,
                    num(range.min),
                    num(range.max),
                    num(x)
                ),
            );
            return None;
        }
        Some(x32)
    }

    /// Three numbers `[x, y, z]` in `range`.
    fn triple(
        &mut self,
        v: Option<&Value>,
        path: &str,
        range: &Range,
        default: Option<[f32; 3]>,
    ) -> Option<[f32; 3]> {
        let items = self.fixed_list(v, path, 3, range, default.is_some())?;
        let Some(items) = items else { return default };
        let mut out = [0.0; 3];
        let mut ok = true;
        for (i, item) in items.iter().enumerate() {
            match self.number(Some(item), &format!("{path}[{i}]"), range, None) {
                Some(x) => out[i] = x,
                None => ok = false,
            }
        }
        ok.then_some(out)
    }

    /// Two numbers `[x, z]` in `range`.
    fn pair(&mut self, v: Option<&Value>, path: &str, range: &Range) -> Option<[f32; 2]> {
        let items = self.fixed_list(v, path, 2, range, false)??;
        let a = self.number(Some(&items[0]), &format!("{path}[0]"), range, None);
        let b = self.number(Some(&items[1]), &format!("{path}[1]"), range, None);
        Some([a?, b?])
    }

    /// A list of exactly `n` items: `Some(None)` when absent and `optional`.
    fn fixed_list<'v>(
        &mut self,
        v: Option<&'v Value>,
        path: &str,
        n: usize,
        range: &Range,
        optional: bool,
    ) -> Option<Option<&'v Vec<Value>>> {
        let what = format!("a list of {n} numbers, each {}", range.what);
        let Some(v) = v else {
            if optional {
                return Some(None);
            }
            self.fail(path, format!("missing: expected {what}"));
            return None;
        };
        match v {
            Value::Array(items) if items.len() == n => Some(Some(items)),
            Value::Array(items) => {
                self.fail(path, format!("must be {what}, found {} items", items.len()));
                None
            }
            _ => {
                self.fail(path, format!("must be {what}, found {}", kind(v)));
                None
            }
        }
    }

    /// A list field holding at most `max` items (`Error::TooLarge` beyond, before any is read).
    fn list<'v>(
        &mut self,
        v: Option<&'v Value>,
        path: &str,
        max: usize,
    ) -> Result<&'v [Value], Error> {
        match v {
            None => Ok(&[]),
            Some(Value::Array(items)) if items.len() > max => Err(self.too_large(
                path,
                format!("{} items is more than the limit of {max}", items.len()),
            )),
            Some(Value::Array(items)) => Ok(items),
            Some(other) => {
                self.fail(path, format!("must be a list, found {}", kind(other)));
                Ok(&[])
            }
        }
    }

    /// Free text of at most [`MAX_NAME_BYTES`].
    fn text(&mut self, v: Option<&Value>, path: &str) -> String {
        match v {
            None => String::new(),
            Some(Value::String(s)) if s.len() <= MAX_NAME_BYTES => s.clone(),
            Some(Value::String(s)) => {
                self.fail(
                    path,
                    format!(
                        "{} bytes is longer than the limit of {MAX_NAME_BYTES}",
                        s.len()
                    ),
                );
                String::new()
            }
            Some(other) => {
                self.fail(path, format!("must be a string, found {}", kind(other)));
                String::new()
            }
        }
    }

    fn world(&mut self, v: &Value) -> Result<Option<WorldDef>, Error> {
        let Some(map) = self.object(v, "", &WORLD_FIELDS) else {
            return Ok(None);
        };
        match map.get("format") {
            Some(Value::String(f)) if f == FORMAT => {}
            Some(Value::String(f)) => {
                self.fail("format", format!("expected \"{FORMAT}\", found \"{f}\""))
            }
            Some(other) => self.fail(
                "format",
                format!("must be the string \"{FORMAT}\", found {}", kind(other)),
            ),
            None => self.fail("format", format!("missing: expected \"{FORMAT}\"")),
        }
        let name = self.text(map.get("name"), "name");
        let description = self.text(map.get("description"), "description");
        let ground = self.number(
            map.get("ground_friction"),
            "ground_friction",
            &FRICTION,
            Some(DEFAULT_GROUND_FRICTION),
        );
        let friction = ground.unwrap_or(DEFAULT_GROUND_FRICTION);
        let box_values = self.list(map.get("boxes"), "boxes", MAX_BOXES)?;
        let field_values = self.list(map.get("heightfields"), "heightfields", MAX_HEIGHTFIELDS)?;
        let mut boxes = Vec::with_capacity(box_values.len());
        for (i, b) in box_values.iter().enumerate() {
            if let Some(b) = self.box_def(b, &format!("boxes[{i}]"), friction) {
                boxes.push(b);
            }
        }
        let mut cells = 0usize;
        let mut heightfields = Vec::with_capacity(field_values.len());
        for (i, h) in field_values.iter().enumerate() {
            let path = format!("heightfields[{i}]");
            if let Some(h) = self.heightfield(h, &path, friction, &mut cells)? {
                heightfields.push(h);
            }
        }
        Ok(Some(WorldDef {
            format: FORMAT.to_string(),
            name,
            description,
            ground_friction: friction,
            boxes,
            heightfields,
        }))
    }

    fn box_def(&mut self, v: &Value, path: &str, default_friction: f32) -> Option<BoxDef> {
        let map = self.object(v, path, &BOX_FIELDS)?;
        let size = self.triple(map.get("size"), &format!("{path}.size"), &SIZE, None);
        let position = self.triple(
            map.get("position"),
            &format!("{path}.position"),
            &COORDINATE,
            None,
        );
        let rotation = self.triple(
            map.get("rotation"),
            &format!("{path}.rotation"),
            &ANGLE,
            Some([0.0; 3]),
        );
        let friction = self.number(
            map.get("friction"),
            &format!("{path}.friction"),
            &FRICTION,
            Some(default_friction),
        );
        Some(BoxDef {
            size: size?,
            position: position?,
            rotation: rotation?,
            friction: friction?,
        })
    }

    /// A heightfield; `cells` counts the samples of all heightfields so far.
    fn heightfield(
        &mut self,
        v: &Value,
        path: &str,
        default_friction: f32,
        cells: &mut usize,
    ) -> Result<Option<HeightfieldDef>, Error> {
        let Some(map) = self.object(v, path, &HEIGHTFIELD_FIELDS) else {
            return Ok(None);
        };
        let size = self.pair(map.get("size"), &format!("{path}.size"), &SIZE);
        let position = self.triple(
            map.get("position"),
            &format!("{path}.position"),
            &COORDINATE,
            None,
        );
        let friction = self.number(
            map.get("friction"),
            &format!("{path}.friction"),
            &FRICTION,
            Some(default_friction),
        );
        let heights = self.heights(map.get("heights"), &format!("{path}.heights"), cells)?;
        Ok((|| {
            Some(HeightfieldDef {
                size: size?,
                position: position?,
                heights: heights?,
                friction: friction?,
            })
        })())
    }

    /// The grid of heights: rows and columns counted against the limits before any is read.
    fn heights(
        &mut self,
        v: Option<&Value>,
        path: &str,
        cells: &mut usize,
    ) -> Result<Option<Vec<Vec<f32>>>, Error> {
        let rows = match v {
            Some(Value::Array(rows)) => rows,
            Some(other) => {
                self.fail(
                    path,
                    format!("must be a list of rows of heights, found {}", kind(other)),
                );
                return Ok(None);
            }
            None => {
                self.fail(path, "missing: expected a list of rows of heights");
                return Ok(None);
            }
        };
        let cols = match rows.first() {
            Some(Value::Array(first)) => first.len(),
            _ => 0,
        };
        let side = rows.len().max(cols);
        if side > MAX_HEIGHTFIELD_SIDE {
            return Err(self.too_large(
                path,
                format!(
                    "{} rows of {cols} heights: more than {MAX_HEIGHTFIELD_SIDE} on a side",
                    rows.len()
                ),
            ));
        }
        *cells = cells.saturating_add(rows.len() * cols);
        if *cells > MAX_HEIGHTFIELD_CELLS {
            return Err(self.too_large(
                path,
                format!("the heightfields have {} heights, more than the limit of {MAX_HEIGHTFIELD_CELLS}", *cells),
            ));
        }
        if rows.len() < 2 || cols < 2 {
            self.fail(
                path,
                format!(
                    "must be at least 2 rows of at least 2 heights, found {} rows of {cols}",
                    rows.len()
                ),
            );
            return Ok(None);
        }
        let mut out = Vec::with_capacity(rows.len());
        let mut ok = true;
        for (i, row) in rows.iter().enumerate() {
            let at = format!("{path}[{i}]");
            let Value::Array(items) = row else {
                self.fail(
                    &at,
                    format!("must be a list of heights, found {}", kind(row)),
                );
                ok = false;
                continue;
            };
            if items.len() != cols {
                self.fail(
                    &at,
                    format!(
                        "has {} heights; every row must have {cols}, as the first",
                        items.len()
                    ),
                );
                ok = false;
                continue;
            }
            let mut line = Vec::with_capacity(cols);
            for (j, h) in items.iter().enumerate() {
                match self.number(Some(h), &format!("{at}[{j}]"), &HEIGHT, None) {
                    Some(x) => line.push(x),
                    None => ok = false,
                }
            }
            out.push(line);
        }
        Ok(ok.then_some(out))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        load(text).unwrap_err().to_string()
    }

    #[test]
    fn a_box_with_defaults() {
        let w = load(r#"{"format":"mnet-world/1","ground_friction":0.5,"boxes":[{"size":[1,0.1,2],"position":[0,0.05,3]}]}"#).unwrap();
        assert_eq!(w.boxes[0].rotation, [0.0; 3]);
        assert_eq!(w.boxes[0].friction, 0.5);
        assert_eq!(w.ground_friction, 0.5);
        assert!(w.heightfields.is_empty());
    }

    #[test]
    fn errors_name_their_place() {
        let e = err(r#"{"format":"mnet-world/1","boxes":[{"size":[1,0,2],"position":[0,0,0]}]}"#);
        assert!(
            e.contains("boxes[0].size[1]: must be a size in metres from 0.001 to 1000, found 0"),
            "{e}"
        );
        let e = err(
            r#"{"format":"mnet-world/1","boxes":[{"size":[1,1,1],"position":[0,0,0],"colour":1}]}"#,
        );
        assert!(e.contains("boxes[0].colour: unknown field"), "{e}");
        let e = err(
            r#"{"format":"mnet-world/1","boxes":[{"size":[1,1,1],"position":[0,0],"friction":-1}]}"#,
        );
        assert!(
            e.contains("boxes[0].position: must be a list of 3 numbers"),
            "{e}"
        );
        assert!(
            e.contains("boxes[0].friction: must be a friction coefficient from 0 to 10, found -1"),
            "{e}"
        );
        let e = err(
            r#"{"format":"mnet-world/1","heightfields":[{"size":[1,1],"position":[0,0,0],"heights":[[0,0],[0]]}]}"#,
        );
        assert!(
            e.contains("heightfields[0].heights[1]: has 1 heights"),
            "{e}"
        );
        let e = err(r#"{"format":"mnet-world/2"}"#);
        assert!(e.contains("format: expected \"mnet-world/1\""), "{e}");
        assert!(err("[]").starts_with("not a world file"));
    }

    #[test]
    fn inside_a_graph_the_place_starts_with_world() {
        let v: Value =
            serde_json::from_str(r#"{"format":"mnet-world/1","boxes":[{"size":[1,1,1]}]}"#)
                .unwrap();
        let e = from_value(&v, "world").unwrap_err().to_string();
        assert!(e.contains("world.boxes[0].position: missing"), "{e}");
    }

    #[test]
    fn limits_before_building() {
        let boxes = vec![r#"{"size":[1,1,1],"position":[0,0,0]}"#; MAX_BOXES + 1].join(",");
        let e = load(&format!(r#"{{"format":"mnet-world/1","boxes":[{boxes}]}}"#)).unwrap_err();
        assert!(matches!(e, Error::TooLarge(_)), "{e}");
        assert!(e.to_string().starts_with("boxes: 10001 items"), "{e}");
    }
}
