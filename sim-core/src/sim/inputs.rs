//! Inputs over time: a time series of graph input values (`mnet run --inputs file.json`),
//! each key applied at the first animation frame at or after its time. The file:
//! `{"format": "mnet-inputs/1", "keys": [{"t": 0, "name": "speed", "value": 1.0}, ...]}`.

use serde::Serialize;
use serde_json::Value;

use crate::error::{Error, Issue};
use crate::graph::{InputDef, Plan, PlanState};
use crate::input::{checked_text, num};

/// The format string of an inputs file.
pub const INPUTS_FORMAT: &str = "mnet-inputs/1";
/// Bytes of an inputs file (checked before parsing).
pub const MAX_INPUTS_FILE_BYTES: usize = 4 << 20;
/// Keys of an inputs file (checked before they are read into a list).
pub const MAX_INPUT_KEYS: usize = 100_000;
/// Latest time of a key (s): the longest run.
pub const MAX_KEY_TIME: f64 = super::run::MAX_RUN_SECONDS as f64;

/// One key: set input `name` to `value` at sim time `t` (s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputKey {
    pub t: f64,
    pub name: String,
    pub value: f32,
}

/// An input's definition with its current value (what the UI's sliders show).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct InputValue {
    #[serde(flatten)]
    pub def: InputDef,
    pub value: f32,
}

/// Keys waiting to be applied, sorted by time (equal times keep their order).
#[derive(Debug, Clone, Default)]
pub struct InputSchedule {
    /// (time, input name, value): by name, so a hot swap that reorders inputs keeps them.
    keys: Vec<(f64, String, f32)>,
    next: usize,
}

/// Read an inputs file's text. Every error names its place (`keys[3].value`).
pub fn parse_input_keys(text: &str) -> Result<Vec<InputKey>, Error> {
    let text = checked_text(text, "inputs file", MAX_INPUTS_FILE_BYTES)?;
    let v: Value =
        serde_json::from_str(text).map_err(|e| Error::parse(format!("inputs file: {e}")))?;
    let format = v.get("format").and_then(Value::as_str);
    if format != Some(INPUTS_FORMAT) {
        return Err(Error::invalid(
            "format",
            format!(
                "expected \"{INPUTS_FORMAT}\", found {}",
                v.get("format").map_or("nothing".into(), short)
            ),
        ));
    }
    let Some(raw) = v.get("keys").and_then(Value::as_array) else {
        return Err(Error::invalid(
            "keys",
            "must be a list of {\"t\", \"name\", \"value\"}",
        ));
    };
    if raw.len() > MAX_INPUT_KEYS {
        return Err(Error::too_large(
            "keys",
            format!(
                "{} keys is more than the limit of {MAX_INPUT_KEYS}",
                raw.len()
            ),
        ));
    }
    let mut issues = Vec::new();
    let mut keys = Vec::with_capacity(raw.len());
    for (i, k) in raw.iter().enumerate() {
        let field = |f: &str| format!("keys[{i}].{f}");
        let t = k.get("t").and_then(Value::as_f64);
        let name = k.get("name").and_then(Value::as_str);
        let value = k.get("value").and_then(Value::as_f64);
        match t {
            Some(t) if (0.0..=MAX_KEY_TIME).contains(&t) => {}
            _ => issues.push(Issue::new(
                field("t"),
                format!(
                    "must be a time from 0 to {} s, found {}",
                    num(MAX_KEY_TIME),
                    k.get("t").map_or("nothing".into(), short)
                ),
            )),
        }
        if name.is_none() {
            issues.push(Issue::new(field("name"), "must be the name of an input"));
        }
        match value {
            Some(x) if x.is_finite() && (x as f32).is_finite() => {}
            _ => issues.push(Issue::new(
                field("value"),
                format!(
                    "must be a finite number, found {}",
                    k.get("value").map_or("nothing".into(), short)
                ),
            )),
        }
        if let (Some(t), Some(name), Some(value)) = (t, name, value) {
            keys.push(InputKey {
                t,
                name: name.chars().take(100).collect(),
                value: value as f32,
            });
        }
        if issues.len() >= 20 {
            break;
        }
    }
    if issues.is_empty() {
        Ok(keys)
    } else {
        Err(Error::Invalid(issues))
    }
}

/// One `name=value` setting (`mnet run --input speed=1.2`); the value must be a finite
/// number (its range is checked when it is set).
pub fn parse_input_setting(spec: &str) -> Result<(String, f32), Error> {
    let place = format!("input \"{}\"", spec.escape_debug());
    let Some((name, value)) = spec.split_once('=') else {
        return Err(Error::invalid(
            place,
            "must be written name=value, e.g. speed=1.2",
        ));
    };
    match value.trim().parse::<f32>() {
        Ok(v) if v.is_finite() => Ok((name.trim().to_string(), v)),
        _ => Err(Error::invalid(
            format!("input \"{}\"", name.escape_debug()),
            format!(
                "the value must be a finite number, found \"{}\"",
                value.escape_debug()
            ),
        )),
    }
}

/// A value as a message shows it: short, whatever its size.
fn short(v: &Value) -> String {
    let s = v.to_string();
    if s.len() > 40 {
        format!("{}...", s.chars().take(40).collect::<String>())
    } else {
        s
    }
}

impl InputSchedule {
    /// Check every key against `plan` (known input, value in range: errors name the key)
    /// and sort them by time.
    pub fn new(plan: &Plan, keys: &[InputKey]) -> Result<Self, Error> {
        let mut issues = Vec::new();
        let mut out = Vec::with_capacity(keys.len());
        for (i, k) in keys.iter().enumerate() {
            let place = format!(
                "keys[{i}] (\"{}\" at {} s)",
                k.name.escape_debug(),
                num(k.t)
            );
            match plan.input_index(&k.name) {
                Ok(idx) => match crate::graph::check_input_value(&plan.inputs()[idx], k.value) {
                    Ok(()) => out.push((k.t, k.name.clone(), k.value)),
                    Err(m) => issues.push(Issue::new(place, m)),
                },
                Err(Error::Invalid(mut found)) if !found.is_empty() => {
                    issues.push(Issue::new(place, found.remove(0).message))
                }
                Err(e) => issues.push(Issue::new(place, e.to_string())),
            }
            if issues.len() >= 20 {
                break;
            }
        }
        if !issues.is_empty() {
            return Err(Error::Invalid(issues));
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(Self { keys: out, next: 0 })
    }

    /// Apply the keys due at frame time `t` (s): every key whose time is at or before it.
    pub(crate) fn apply(&mut self, plan: &Plan, state: &mut PlanState, t: f64) {
        while let Some((at, name, value)) = self.keys.get(self.next) {
            if *at > t {
                break;
            }
            // Checked when scheduled; after a hot swap that dropped the input it does nothing.
            let _ = plan.set_input(state, name, *value);
            self.next += 1;
        }
    }
}
