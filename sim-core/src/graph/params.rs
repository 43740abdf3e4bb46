//! Reading a node's `params` against its spec, collecting issues that name node and param.

use serde_json::{Map, Value};

use super::catalog::{NodeSpec, ParamKind, ParamSpec};
use super::limits::MAX_POINTS;
use crate::anim::{ControlPoint, TangentMode};
use crate::error::Issue;
use crate::input::num;

/// Typed access to one node's params. Every getter returns a usable value (the default
/// after an error) and records an issue when the file is wrong.
pub(crate) struct Params<'a> {
    node: &'a str,
    map: &'a Map<String, Value>,
    spec: &'a NodeSpec,
    pub issues: Vec<Issue>,
}

impl<'a> Params<'a> {
    /// Start reading; unknown keys are reported at once.
    pub fn new(node: &'a str, map: &'a Map<String, Value>, spec: &'a NodeSpec) -> Self {
        let mut p = Self {
            node,
            map,
            spec,
            issues: Vec::new(),
        };
        for key in map.keys() {
            if !spec.params.iter().any(|s| s.name == key) {
                let known: Vec<&str> = spec.params.iter().map(|s| s.name).collect();
                let msg = if known.is_empty() {
                    format!(
                        "unknown parameter \"{key}\"; type \"{}\" has no parameters",
                        spec.type_name
                    )
                } else {
                    format!(
                        "unknown parameter \"{key}\"; type \"{}\" has {}",
                        spec.type_name,
                        known.join(", ")
                    )
                };
                p.issues.push(Issue::at_node(node, Some(key), msg));
            }
        }
        p
    }

    /// Record an issue at this node and param.
    pub fn fail(&mut self, param: &str, msg: impl Into<String>) {
        self.issues
            .push(Issue::at_node(self.node, Some(param), msg));
    }

    fn spec(&self, name: &str) -> &'a ParamSpec {
        // Node code only asks for names of its own spec; anything else reads as "no default".
        static NONE: ParamSpec = ParamSpec {
            name: "",
            kind: ParamKind::Text,
            default: Value::Null,
            min: None,
            max: None,
            choices: Vec::new(),
            doc: "",
        };
        let spec: &'a NodeSpec = self.spec;
        spec.params.iter().find(|s| s.name == name).unwrap_or(&NONE)
    }

    /// The raw value, or the spec default when absent (`None` if neither).
    pub fn raw(&self, name: &str) -> Option<&'a Value> {
        let spec = self.spec(name);
        match self.map.get(name) {
            Some(v) => Some(v),
            None if spec.default.is_null() => None,
            None => Some(&spec.default),
        }
    }

    /// A number within the spec's range.
    pub fn number(&mut self, name: &str) -> f32 {
        let spec = self.spec(name);
        let default = spec.default.as_f64().unwrap_or(0.0) as f32;
        let Some(v) = self.map.get(name) else {
            return default;
        };
        let Some(x) = v.as_f64() else {
            self.fail(name, format!("must be a number, found {}", short(v)));
            return default;
        };
        let x32 = x as f32;
        if !x32.is_finite() {
            self.fail(
                name,
                format!("{} is out of range for a 32-bit number", num(x)),
            );
            return default;
        }
        let (lo, hi) = (spec.min.unwrap_or(f64::MIN), spec.max.unwrap_or(f64::MAX));
        if x < lo || x > hi {
            self.fail(
                name,
                format!(
                    "{} is outside the allowed range [{}, {}]",
                    num(x),
                    num(lo),
                    num(hi)
                ),
            );
            return default;
        }
        x32
    }

    /// A boolean.
    pub fn boolean(&mut self, name: &str) -> bool {
        let default = self.spec(name).default.as_bool().unwrap_or(false);
        match self.map.get(name) {
            None => default,
            Some(Value::Bool(b)) => *b,
            Some(v) => {
                self.fail(name, format!("must be true or false, found {}", short(v)));
                default
            }
        }
    }

    /// One of the spec's choices.
    pub fn choice(&mut self, name: &str) -> &'a str {
        let spec = self.spec(name);
        let default = spec.choices.first().copied().unwrap_or("");
        let default = spec
            .default
            .as_str()
            .and_then(|d| spec.choices.iter().find(|c| **c == d).copied())
            .unwrap_or(default);
        match self.map.get(name) {
            None => default,
            Some(Value::String(s)) => match spec.choices.iter().find(|c| **c == s) {
                Some(c) => c,
                None => {
                    self.fail(
                        name,
                        format!("\"{s}\" is not one of {}", spec.choices.join(", ")),
                    );
                    default
                }
            },
            Some(v) => {
                self.fail(
                    name,
                    format!(
                        "must be one of {}, found {}",
                        spec.choices.join(", "),
                        short(v)
                    ),
                );
                default
            }
        }
    }

    /// A string (required when the spec default is null).
    pub fn text(&mut self, name: &str) -> Option<&'a str> {
        match self.raw(name) {
            Some(Value::String(s)) => Some(s.as_str()),
            None => {
                self.fail(name, "is required");
                None
            }
            Some(v) => {
                self.fail(name, format!("must be a string, found {}", short(v)));
                None
            }
        }
    }

    /// Three finite numbers.
    pub fn vec3(&mut self, name: &str) -> [f32; 3] {
        let Some(v) = self.raw(name) else {
            return [0.0; 3];
        };
        match v
            .as_array()
            .map(|a| a.iter().map(finite).collect::<Vec<_>>())
            .as_deref()
        {
            Some([Some(x), Some(y), Some(z)]) => [*x, *y, *z],
            _ => {
                self.fail(
                    name,
                    format!("must be three finite numbers [x, y, z], found {}", short(v)),
                );
                [0.0; 3]
            }
        }
    }

    /// A non-empty list of strings.
    pub fn strings(&mut self, name: &str) -> Vec<&'a str> {
        let Some(v) = self.raw(name) else {
            self.fail(name, "is required");
            return Vec::new();
        };
        let list: Option<Vec<&str>> = v
            .as_array()
            .and_then(|a| a.iter().map(Value::as_str).collect());
        match list {
            Some(l) if !l.is_empty() => l,
            _ => {
                self.fail(
                    name,
                    format!("must be a non-empty list of strings, found {}", short(v)),
                );
                Vec::new()
            }
        }
    }

    /// A non-empty list of finite numbers.
    pub fn numbers(&mut self, name: &str) -> Vec<f32> {
        let Some(v) = self.raw(name) else {
            self.fail(name, "is required");
            return Vec::new();
        };
        if self.too_many(name, v) {
            return Vec::new();
        }
        let list: Option<Vec<f32>> = v.as_array().and_then(|a| a.iter().map(finite).collect());
        match list {
            Some(l) if !l.is_empty() => l,
            _ => {
                self.fail(
                    name,
                    format!(
                        "must be a non-empty list of finite numbers, found {}",
                        short(v)
                    ),
                );
                Vec::new()
            }
        }
    }

    /// Whether `v` is a list longer than [`MAX_POINTS`] (the issue is recorded).
    fn too_many(&mut self, name: &str, v: &Value) -> bool {
        let n = v.as_array().map_or(0, Vec::len);
        if n > MAX_POINTS {
            self.fail(
                name,
                format!("{n} entries are more than the limit of {MAX_POINTS} per node"),
            );
        }
        n > MAX_POINTS
    }

    /// A required parameter that must be a list of points shaped like `shape` (for the
    /// message); `None`, with the issue recorded, when it is missing or not a list.
    fn point_list(&mut self, name: &str, shape: &str) -> Option<&'a Vec<Value>> {
        let Some(v) = self.raw(name) else {
            self.fail(name, "is required");
            return None;
        };
        if self.too_many(name, v) {
            return None;
        }
        let items = v.as_array();
        if items.is_none() {
            self.fail(
                name,
                format!("must be a list of points {shape}, found {}", short(v)),
            );
        }
        items
    }

    /// Spline control points.
    pub fn spline_points(&mut self, name: &str) -> Vec<ControlPoint> {
        let shape = "{\"t\", \"v\", \"in\"?, \"out\"?, \"tangent\"?}";
        let Some(items) = self.point_list(name, shape) else {
            return Vec::new();
        };
        let mut out = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let read = tangent_mode(item).and_then(|mode| {
                let mut numbers = item.clone();
                if let Some(o) = numbers.as_object_mut() {
                    o.remove("tangent");
                }
                point_fields(&numbers, &["t", "v"], &["in", "out"]).map(|f| (f, mode))
            });
            match read {
                Ok((f, tangent)) => out.push(ControlPoint {
                    t: f[0].unwrap_or(0.0),
                    v: f[1].unwrap_or(0.0),
                    tangent_in: f[2],
                    tangent_out: f[3],
                    tangent,
                }),
                Err(e) => self.fail(name, format!("point {i}: {e}")),
            }
        }
        out
    }

    /// Step points; `v` is 0, 1, true or false.
    pub fn step_points(&mut self, name: &str) -> Vec<(f32, bool)> {
        let Some(items) = self.point_list(name, "{\"t\", \"v\": 0 | 1}") else {
            return Vec::new();
        };
        let mut out = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let value = match item.get("v") {
                Some(Value::Bool(b)) => Some(*b),
                Some(n) if n.as_f64() == Some(0.0) => Some(false),
                Some(n) if n.as_f64() == Some(1.0) => Some(true),
                _ => None,
            };
            let t = item.get("t").and_then(finite);
            let extra = item
                .as_object()
                .and_then(|o| o.keys().find(|k| *k != "t" && *k != "v"));
            match (t, value, extra) {
                (Some(t), Some(v), None) => out.push((t, v)),
                (_, _, Some(k)) => self.fail(name, format!("point {i}: unknown field \"{k}\"")),
                (None, _, _) => {
                    self.fail(name, format!("point {i}: \"t\" must be a finite number"))
                }
                (_, None, _) => self.fail(
                    name,
                    format!("point {i}: \"v\" must be 0, 1, true or false"),
                ),
            }
        }
        out
    }
}

/// The optional `"tangent"` of a spline point.
fn tangent_mode(item: &Value) -> Result<Option<TangentMode>, String> {
    match item.get("tangent") {
        None => Ok(None),
        Some(Value::String(s)) => TangentMode::from_name(s).map(Some).ok_or_else(|| {
            format!(
                "\"tangent\" must be one of {}, found \"{s}\"",
                TangentMode::NAMES.join(", ")
            )
        }),
        Some(v) => Err(format!(
            "\"tangent\" must be one of {}, found {}",
            TangentMode::NAMES.join(", "),
            short(v)
        )),
    }
}

/// Read required and optional finite number fields of a point object, denying others.
fn point_fields(
    item: &Value,
    required: &[&str],
    optional: &[&str],
) -> Result<Vec<Option<f32>>, String> {
    let Some(obj) = item.as_object() else {
        return Err(format!("must be an object, found {}", short(item)));
    };
    if let Some(k) = obj
        .keys()
        .find(|k| !required.contains(&k.as_str()) && !optional.contains(&k.as_str()))
    {
        return Err(format!("unknown field \"{k}\""));
    }
    let mut out = Vec::new();
    for (i, key) in required.iter().chain(optional).enumerate() {
        match obj.get(*key) {
            None if i < required.len() => return Err(format!("\"{key}\" is missing")),
            None => out.push(None),
            Some(v) => match finite(v) {
                Some(x) => out.push(Some(x)),
                None => {
                    return Err(format!(
                        "\"{key}\" must be a finite number, found {}",
                        short(v)
                    ))
                }
            },
        }
    }
    Ok(out)
}

/// A JSON number that is finite as f32.
pub(crate) fn finite(v: &Value) -> Option<f32> {
    v.as_f64().map(|x| x as f32).filter(|x| x.is_finite())
}

/// A short rendering of a JSON value for messages.
pub(crate) fn short(v: &Value) -> String {
    let s = v.to_string();
    if s.chars().count() > 40 {
        format!("{}...", s.chars().take(40).collect::<String>())
    } else {
        s
    }
}
