//! Graph inputs: named numbers set from outside while the graph runs (a slider, a key, the
//! CLI's `--input`, the runtime's `setInput`), each with a range and a default. The value
//! lives in the [`crate::graph::PlanState`]; the kernel copies it to the node's output.

use std::collections::HashMap;

use super::{spec, Configured, Frame, Kernel as Any};
use crate::error::Issue;
use crate::graph::catalog::{NodeSpec, ParamKind, ParamSpec, PortSpec};
use crate::graph::params::Params;
use crate::graph::types::Slot;
use crate::input::num;

/// The node type.
pub(crate) const INPUT: &str = "input";

/// Largest magnitude of an input's range.
pub(crate) const LIMIT: f64 = 1e6;

/// Longest input name.
pub(crate) const MAX_NAME: usize = 64;

/// One input of a graph: its name, range and default.
#[derive(Debug, Clone, PartialEq, serde::Serialize, ts_rs::TS)]
pub struct InputDef {
    pub name: String,
    pub min: f32,
    pub max: f32,
    pub default: f32,
}

pub(crate) fn specs() -> Vec<NodeSpec> {
    vec![spec(
        INPUT,
        "source",
        "a named number set from outside while the graph runs (slider, key, --input), within its range",
        vec![],
        vec![PortSpec::scalar("out", "the input's current value")],
        vec![
            ParamSpec::structured(
                "name",
                ParamKind::Text,
                serde_json::Value::Null,
                "the input's name: a letter or _, then letters, digits or _ (at most 64)",
            ),
            ParamSpec::number("min", 0.0, -LIMIT, LIMIT, "smallest value it may be set to"),
            ParamSpec::number("max", 1.0, -LIMIT, LIMIT, "largest value it may be set to"),
            ParamSpec::number("default", 0.0, -LIMIT, LIMIT, "its value after a reset"),
        ],
    )]
}

/// An identifier: a letter or `_`, then letters, digits or `_`; 1 to [`MAX_NAME`] bytes.
pub(crate) fn valid_name(name: &str) -> bool {
    let b = name.as_bytes();
    !b.is_empty()
        && b.len() <= MAX_NAME
        && (b[0].is_ascii_alphabetic() || b[0] == b'_')
        && b.iter().all(|c| c.is_ascii_alphanumeric() || *c == b'_')
}

pub(crate) fn configure(type_name: &str, p: &mut Params) -> Option<Configured> {
    if type_name != INPUT {
        return None;
    }
    let name = p.text("name").unwrap_or("").to_string();
    if !name.is_empty() && !valid_name(&name) {
        p.fail(
            "name",
            format!(
                "\"{}\" is not a name: a letter or _, then letters, digits or _ (at most {MAX_NAME})",
                name.escape_debug()
            ),
        );
    }
    let (min, max, default) = (p.number("min"), p.number("max"), p.number("default"));
    if min >= max {
        p.fail(
            "max",
            format!(
                "must be greater than min ({}), found {}",
                num(min),
                num(max)
            ),
        );
    } else if !(min..=max).contains(&default) {
        p.fail(
            "default",
            format!(
                "must be within [{}, {}], found {}",
                num(min),
                num(max),
                num(default)
            ),
        );
    }
    let mut c = Configured::simple(|io| {
        Any::Input(Kernel {
            out: io.out(0),
            index: io.input,
        })
    });
    c.input = Some(InputDef {
        name,
        min,
        max,
        default,
    });
    Some(c)
}

/// Two input nodes with one name: an issue naming both, at the second.
pub(crate) fn check_unique<'a>(
    inputs: impl Iterator<Item = (&'a str, &'a InputDef)>,
    issues: &mut Vec<Issue>,
) {
    let mut seen: HashMap<&str, &str> = HashMap::new();
    for (node, def) in inputs {
        if def.name.is_empty() {
            continue;
        }
        if let Some(first) = seen.insert(def.name.as_str(), node) {
            issues.push(Issue::at_node(
                node,
                Some("name"),
                format!(
                    "input \"{}\" is already declared by node \"{first}\"; nodes \"{first}\" and \"{node}\" need different names",
                    def.name
                ),
            ));
            seen.insert(def.name.as_str(), first);
        }
    }
}

/// Check a value for `def`: finite and within its range, else an error naming the range
/// (the caller names the input).
pub fn check_value(def: &InputDef, value: f32) -> Result<(), String> {
    if value.is_finite() && (def.min..=def.max).contains(&value) {
        Ok(())
    } else {
        Err(format!(
            "takes values from {} to {}, found {}",
            num(def.min),
            num(def.max),
            num(value)
        ))
    }
}

/// A compiled input: copies its current value to the output.
#[derive(Debug, Clone)]
pub(crate) struct Kernel {
    out: Slot,
    index: u32,
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        f.v[self.out as usize] = f.inputs.get(self.index as usize).copied().unwrap_or(0.0);
    }
}
