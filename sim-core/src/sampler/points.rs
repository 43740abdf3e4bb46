//! Exposed control points: which number of which node a sampled dimension moves, its rest
//! value (the value written in the node), and writing sampled values into a graph file.

use serde_json::Value;

use super::exposable::{fields_of, EXPOSABLE};
use super::format::ExposedPoint;
use crate::error::Issue;
use crate::graph::{GraphFile, NodeDef};

/// Closest two sampled times of neighbouring points may come (s): keeps points in order.
const TIME_GAP: f64 = 1e-3;

/// Where a sampled number lives in the graph file.
#[derive(Debug, Clone, PartialEq)]
struct Loc {
    /// Index into `file.templates`, or `None` for a top-level node.
    template: Option<usize>,
    node: usize,
    /// The param holding the number, and the path inside it.
    param: &'static str,
    point: Option<usize>,
    key: Option<&'static str>,
}

/// One sampled dimension: a number of the graph moved within `rest + scale * [lo, hi]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Dim {
    /// E.g. `knee.value`, `hip.points[2].t`, `arm:swing.points[1].v`, `lean.value.y`.
    pub name: String,
    pub rest: f64,
    /// Offset bounds at bounds scale 1.
    pub lo: f64,
    pub hi: f64,
    loc: Loc,
}

fn node_mut<'a>(file: &'a mut GraphFile, loc: &Loc) -> &'a mut NodeDef {
    match loc.template {
        Some(t) => &mut file.templates[t].nodes[loc.node],
        None => &mut file.nodes[loc.node],
    }
}

/// The catalog default of `param` of `node_type`.
fn default_param(node_type: &str, param: &str) -> Value {
    crate::graph::catalog()
        .nodes
        .into_iter()
        .find(|s| s.type_name == node_type)
        .and_then(|s| s.params.into_iter().find(|p| p.name == param))
        .map_or(Value::Null, |p| p.default)
}

/// The number at `loc` inside a node's params (written or default).
fn read(node: &NodeDef, loc: &Loc) -> Result<f64, String> {
    let value = match node.params.get(loc.param) {
        Some(v) => v.clone(),
        None => default_param(&node.node_type, loc.param),
    };
    let mut at = &value;
    if let Some(i) = loc.point {
        at = at.get(i).ok_or_else(|| {
            let n = at.as_array().map_or(0, Vec::len);
            format!("point {i} does not exist; \"{}\" has {n}", loc.param)
        })?;
    }
    if let Some(k) = loc.key {
        at = at.get(k).ok_or_else(|| {
            format!(
                "point {} has no \"{k}\" written; write it in the node to expose it",
                loc.point.unwrap_or(0)
            )
        })?;
    }
    at.as_f64()
        .ok_or_else(|| format!("the value at {} is not a number", path(loc)))
}

fn path(loc: &Loc) -> String {
    let mut s = loc.param.to_string();
    if let Some(i) = loc.point {
        s += &format!("[{i}]");
    }
    if let Some(k) = loc.key {
        s += &format!(".{k}");
    }
    s
}

/// Write `x` at `loc` (materialising a default param first).
fn write(node: &mut NodeDef, loc: &Loc, x: f64) {
    let default = default_param(&node.node_type, loc.param);
    let slot = node.params.entry(loc.param).or_insert(default);
    let mut at = slot;
    if let Some(i) = loc.point {
        match at.get_mut(i) {
            Some(v) => at = v,
            None => return,
        }
    }
    if let Some(k) = loc.key {
        match at.as_object_mut() {
            Some(o) => at = o.entry(k).or_insert(Value::Null),
            None => return,
        }
    }
    *at = Value::from(x);
}

/// The dimensions of exposed point `i`, or the issues that stop it.
pub(crate) fn resolve(
    file: &GraphFile,
    i: usize,
    p: &ExposedPoint,
) -> Result<Vec<Dim>, Vec<Issue>> {
    let place = format!("sampling.points[{i}]");
    let issue = |field: Option<&str>, msg: String| Issue {
        place: match field {
            Some(f) => format!("{place}.{f}"),
            None => place.clone(),
        },
        message: msg,
        node: Some(p.node.clone()),
        port: field.map(str::to_string),
    };
    let (template, nodes) = match &p.template {
        Some(t) => match file.templates.iter().position(|d| &d.id == t) {
            Some(k) => (Some(k), &file.templates[k].nodes),
            None => {
                return Err(vec![issue(
                    Some("template"),
                    format!("no template \"{t}\" in this file"),
                )])
            }
        },
        None => (None, &file.nodes),
    };
    let Some(node) = nodes.iter().position(|n| n.id == p.node) else {
        return Err(vec![issue(
            None,
            format!("no node \"{}\" in the graph", p.node),
        )]);
    };
    let def = &nodes[node];
    let Some((allowed, has_points)) = fields_of(&def.node_type) else {
        return Err(vec![issue(
            None,
            format!(
                "a \"{}\" node has no control points to sample; exposable types: {}",
                def.node_type,
                EXPOSABLE.join(", ")
            ),
        )]);
    };
    let given = p.fields();
    let mut issues = Vec::new();
    if given.is_empty() {
        issues.push(issue(
            None,
            format!(
                "give offset bounds for at least one of {}",
                allowed.join(", ")
            ),
        ));
    }
    match (has_points, p.point) {
        (true, None) => issues.push(issue(
            Some("point"),
            format!("a \"{}\" needs the index of the point", def.node_type),
        )),
        (false, Some(_)) => issues.push(issue(
            Some("point"),
            format!("a \"{}\" has no points", def.node_type),
        )),
        _ => {}
    }
    let prefix = match &p.template {
        Some(t) => format!("{t}:{}", p.node),
        None => p.node.clone(),
    };
    let mut dims = Vec::new();
    for (field, [lo, hi]) in given {
        if !allowed.contains(&field) {
            issues.push(issue(
                Some(field),
                format!(
                    "a \"{}\" has no field \"{field}\"; it has {}",
                    def.node_type,
                    allowed.join(", ")
                ),
            ));
            continue;
        }
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            issues.push(issue(
                Some(field),
                format!("bounds must be finite [min, max] with min <= max, found [{lo}, {hi}]"),
            ));
            continue;
        }
        let loc = match def.node_type.as_str() {
            "constant" => Loc {
                template,
                node,
                param: "value",
                point: None,
                key: None,
            },
            "constant_vec3" => Loc {
                template,
                node,
                param: "value",
                point: Some(
                    ["x", "y", "z"]
                        .iter()
                        .position(|c| *c == field)
                        .unwrap_or(0),
                ),
                key: None,
            },
            "samples" => Loc {
                template,
                node,
                param: "values",
                point: p.point,
                key: None,
            },
            _ => Loc {
                template,
                node,
                param: "points",
                point: p.point,
                key: Some(field),
            },
        };
        match read(def, &loc) {
            Ok(rest) => dims.push(Dim {
                name: if def.node_type == "constant_vec3" {
                    format!("{prefix}.value.{field}")
                } else {
                    format!("{prefix}.{}", path(&loc))
                },
                rest,
                lo,
                hi,
                loc,
            }),
            Err(e) => issues.push(issue(Some(field), e)),
        }
    }
    if issues.is_empty() {
        Ok(dims)
    } else {
        Err(issues)
    }
}

/// Write sampled `values` (one per dim) into `file`. Sampled times are kept inside
/// `[0, duration]` and at least [`TIME_GAP`] after the previous point and before the next.
pub fn apply(file: &mut GraphFile, dims: &[Dim], values: &[f64]) {
    for (d, &x) in dims.iter().zip(values) {
        write(node_mut(file, &d.loc), &d.loc, x);
    }
    let mut timed: Vec<&Loc> = dims
        .iter()
        .filter(|d| d.loc.key == Some("t"))
        .map(|d| &d.loc)
        .collect();
    timed.sort_by_key(|l| (l.template, l.node, l.point));
    for loc in timed {
        let node = node_mut(file, loc);
        let duration = node
            .params
            .get("duration")
            .and_then(Value::as_f64)
            .unwrap_or(1.0);
        let Some(points) = node.params.get_mut("points").and_then(Value::as_array_mut) else {
            continue;
        };
        let i = loc.point.unwrap_or(0);
        let time = |p: Option<&Value>| p.and_then(|p| p.get("t")).and_then(Value::as_f64);
        let lo = if i == 0 {
            0.0
        } else {
            time(points.get(i - 1)).map_or(0.0, |t| t + TIME_GAP)
        };
        let hi = time(points.get(i + 1))
            .map_or(duration, |t| t - TIME_GAP)
            .min(duration);
        if let Some(Value::Object(p)) = points.get_mut(i) {
            let t = p.get("t").and_then(Value::as_f64).unwrap_or(0.0);
            p.insert("t".into(), Value::from(t.max(lo).min(hi.max(lo))));
        }
    }
}
