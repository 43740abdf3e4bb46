//! The balance feedback of a tracked clip (SIMBICON's swing-hip rule, as in graphs/walk.json,
//! applied to the deviation from the clip): the swing hip's offset is
//! `cd (d - d_clip) + cv (v - v_clip)`, sagittal and coronal, where `d` is the COM from the
//! stance foot and `v` the COM velocity (character frame) and `d_clip`, `v_clip` are what the
//! clip's playback read at the same frame. On the clip's path it adds nothing; pushed off it,
//! the swing foot lands where it catches the body. The heading is held as the walk holds it
//! (the playback faces +z throughout). All of it is ordinary nodes, editable like the rest.

use serde_json::{json, Value};

use super::reference::Reference;

/// Gains (rad per m, rad per m/s) of graphs/walk.json's feedback: sagittal, then coronal.
pub(super) const SAGITTAL: (f32, f32) = (-0.4931, -0.15);
const CORONAL: (f32, f32) = (0.755, 0.75);
/// Coronal hip offsets are clamped as in the walk, so a swing leg never crosses the other.
const CORONAL_LIMIT: (f32, f32) = (-0.1, 0.3);

/// Nodes laid out from `(x, y)`: each one row below the one before, in column `col`
/// (340 px apart), so none overlaps another.
pub(super) struct Column {
    x: f64,
    y: f64,
    row: f64,
}

impl Column {
    pub fn at(x: f64, y: f64) -> Self {
        Column { x, y, row: 0.0 }
    }

    /// Append a node (`params` left out when empty).
    pub fn node(
        &mut self,
        nodes: &mut Vec<Value>,
        id: &str,
        ty: &str,
        label: &str,
        params: Value,
        col: f64,
    ) {
        let mut v = json!({"id": id, "type": ty, "label": label,
                           "position": [self.x + 340.0 * col, self.y + 90.0 * self.row]});
        if params.as_object().is_some_and(|o| !o.is_empty()) {
            v["params"] = params;
        }
        nodes.push(v);
        self.row += 1.7;
    }
}

pub(super) fn edge(edges: &mut Vec<Value>, from: &str, to: &str) {
    edges.push(json!({"from": from, "to": to}));
}

fn round(v: f32) -> f64 {
    ((v as f64) * 1e4).round() / 1e4
}

/// Add the feedback nodes to `graph` (the clip's tracking graph, whose `stance` step node
/// gives the stance foot), reading the clip's values from `reference`.
pub fn add(graph: &mut Value, reference: &Reference, anim_hz: f32) {
    let mut nodes = graph["nodes"].as_array().cloned().unwrap_or_default();
    let mut edges = graph["edges"].as_array().cloned().unwrap_or_default();
    let n = reference.com_from_stance.len().max(2);
    let duration = round((n - 1) as f32 / anim_hz).max(0.001);
    let mut column = Column::at(1900.0, 40.0);
    let mut node = |nodes: &mut Vec<Value>, id: &str, ty: &str, label: &str, params: Value, col| {
        column.node(nodes, id, ty, label, params, col)
    };
    node(
        &mut nodes,
        "fb_com",
        "com_position",
        "COM from the stance foot",
        json!({}),
        0.0,
    );
    node(
        &mut nodes,
        "fb_vel",
        "com_velocity",
        "COM velocity",
        json!({}),
        0.0,
    );
    node(
        &mut nodes,
        "fb_zero",
        "constant",
        "",
        json!({"value": 0.0}),
        0.0,
    );
    node(
        &mut nodes,
        "fb_right_stance",
        "invert",
        "Right foot in stance",
        json!({}),
        0.0,
    );
    edge(&mut edges, "stance.out", "fb_right_stance.in");
    let planes = [
        ("sagittal", 2usize, SAGITTAL, "x", None),
        ("coronal", 0usize, CORONAL, "z", Some(CORONAL_LIMIT)),
    ];
    for (plane, axis, (cd, cv), hip_axis, limit) in planes {
        let d: Vec<f64> = reference
            .com_from_stance
            .iter()
            .map(|v| round(v[axis]))
            .collect();
        let v: Vec<f64> = reference
            .com_velocity_local
            .iter()
            .map(|v| round(v[axis]))
            .collect();
        for (what, values, port, gain) in [("d", d, "fb_com", cd), ("v", v, "fb_vel", cv)] {
            let clip = format!("fb_{plane}_{what}_clip");
            let dev = format!("fb_{plane}_{what}_deviation");
            let g = format!("fb_{plane}_{what}_gain");
            let label = match what {
                "d" => format!("Clip's COM from the stance foot, {plane} (m)"),
                _ => format!("Clip's COM velocity, {plane} (m/s)"),
            };
            node(
                &mut nodes,
                &clip,
                "samples",
                &label,
                json!({"duration": duration, "mode": "hold", "values": values}),
                1.0,
            );
            node(
                &mut nodes,
                &dev,
                "subtract",
                &format!("{plane} {what} off the clip"),
                json!({}),
                2.0,
            );
            edge(&mut edges, &format!("{port}.{plane}"), &format!("{dev}.a"));
            edge(&mut edges, &format!("{clip}.out"), &format!("{dev}.b"));
            node(
                &mut nodes,
                &g,
                "gain",
                &format!("c{what} {plane}"),
                json!({"gain": gain}),
                3.0,
            );
            edge(&mut edges, &format!("{dev}.out"), &format!("{g}.in"));
            edge(&mut edges, &format!("{g}.out"), &format!("fb_{plane}.in"));
        }
        node(
            &mut nodes,
            &format!("fb_{plane}"),
            "add",
            &format!("{plane} feedback (rad)"),
            json!({}),
            4.0,
        );
        for (side, step) in [("left", "fb_right_stance.out"), ("right", "stance.out")] {
            let sw = format!("fb_{plane}_to_{side}_hip");
            node(
                &mut nodes,
                &sw,
                "switch",
                &format!("{plane} feedback on the {side} hip in swing"),
                json!({}),
                5.0,
            );
            edge(&mut edges, step, &format!("{sw}.step"));
            edge(
                &mut edges,
                &format!("fb_{plane}.out"),
                &format!("{sw}.high"),
            );
            edge(&mut edges, "fb_zero.out", &format!("{sw}.low"));
            let mut last = format!("{sw}.out");
            if let Some((lo, hi)) = limit {
                let (lo, hi) = if side == "left" { (lo, hi) } else { (-hi, -lo) };
                let c = format!("fb_{plane}_{side}_limit");
                node(
                    &mut nodes,
                    &c,
                    "clamp",
                    "",
                    json!({"min": lo, "max": hi}),
                    6.0,
                );
                edge(&mut edges, &last, &format!("{c}.in"));
                last = format!("{c}.out");
            }
            let out = format!("fb_{plane}_{side}_hip_out");
            node(
                &mut nodes,
                &out,
                "output",
                "",
                json!({"channels": [format!("joint/{side}_hip/offset/{hip_axis}")]}),
                7.0,
            );
            edge(&mut edges, &last, &format!("{out}.in"));
        }
    }
    node(
        &mut nodes,
        "fb_root",
        "root_state",
        "Pelvis state",
        json!({}),
        0.0,
    );
    node(
        &mut nodes,
        "fb_heading",
        "gain",
        "Face +z as the clip's playback does",
        json!({"gain": -1.0}),
        1.0,
    );
    edge(&mut edges, "fb_root.heading", "fb_heading.in");
    node(
        &mut nodes,
        "fb_heading_out",
        "output",
        "",
        json!({"channels": ["root/rotation/y"]}),
        2.0,
    );
    edge(&mut edges, "fb_heading.out", "fb_heading_out.in");
    graph["nodes"] = Value::Array(nodes);
    graph["edges"] = Value::Array(edges);
}
