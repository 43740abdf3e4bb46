//! A clip as a graph (the current `mnet-graph` format) made of catalog nodes only: one `samples` node per
//! track wired to an `output` node, `step` nodes for the stance state. With feet by IK
//! (paper Figure 10) the legs are driven through the foot effectors instead: each foot's
//! mocap height plus one shared swing-offset spline, modulated by that foot's swing steps
//! (from the mocap contacts), so the offset fills every swing however long it lasts.

use serde_json::{json, Value};

use super::clip::Clip;

/// How the graph drives the character.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraphOptions {
    /// Legs through foot effectors (IK) with a swing offset, instead of joint angles.
    pub feet_ik: bool,
    /// Peak of the swing-offset spline (m), with `feet_ik`.
    pub swing_peak: f32,
    /// Pose the character by forward kinematics (mocap playback) instead of simulating.
    pub kinematic: bool,
}

impl Default for GraphOptions {
    fn default() -> Self {
        Self {
            feet_ik: false,
            swing_peak: 0.0,
            kinematic: true,
        }
    }
}

/// Round for the file: 0.1 mm / 0.0001 rad is far below what the character can track.
fn round(v: f32) -> f64 {
    ((v as f64) * 1e4).round() / 1e4
}

struct Builder {
    nodes: Vec<Value>,
    edges: Vec<Value>,
    duration: f64,
    rows: [usize; 4],
}

impl Builder {
    fn node(&mut self, col: usize, id: &str, ty: &str, label: &str, params: Value) {
        let row = self.rows[col];
        self.rows[col] += 1;
        let mut n = json!({"id": id, "type": ty, "label": label,
                           "position": [40 + 300 * col, 40 + 90 * row]});
        if params.as_object().is_some_and(|o| !o.is_empty()) {
            n["params"] = params;
        }
        self.nodes.push(n);
    }
    fn edge(&mut self, from: &str, to: &str) {
        self.edges.push(json!({"from": from, "to": to}));
    }
    fn samples(&mut self, id: &str, label: &str, values: &[f32]) {
        let values: Vec<f64> = values.iter().map(|&v| round(v)).collect();
        let p = json!({"duration": self.duration, "mode": "hold", "values": values});
        self.node(0, id, "samples", label, p);
    }
    fn steps(&mut self, id: &str, label: &str, values: &[bool], rate: f32) {
        let mut points = Vec::new();
        for (k, &v) in values.iter().enumerate() {
            if k == 0 || v != values[k - 1] {
                points.push(json!({"t": round(k as f32 / rate), "v": v as u8}));
            }
        }
        let p = json!({"duration": self.duration, "mode": "hold", "points": points});
        self.node(0, id, "step", label, p);
    }
    fn output(&mut self, from: &str, id: &str, channels: &[&str]) {
        self.node(3, id, "output", "", json!({"channels": channels}));
        self.edge(from, &format!("{id}.in"));
    }
    fn constant(&mut self, id: &str, label: &str, value: f32, channel: &str) {
        self.node(2, id, "constant", label, json!({"value": value}));
        self.output(&format!("{id}.out"), &format!("{id}_out"), &[channel]);
    }
}

fn channel_id(channel: &str) -> String {
    // joint/left_hip/angle/x -> left_hip_x
    let parts: Vec<&str> = channel.split('/').collect();
    match parts.as_slice() {
        ["joint", j, "angle", a] => format!("{j}_{a}"),
        _ => channel.replace('/', "_"),
    }
}

/// The graph file (pretty JSON) playing `clip`, named `name`.
pub fn graph_json(clip: &Clip, name: &str, opts: &GraphOptions) -> String {
    let mut b = Builder {
        nodes: Vec::new(),
        edges: Vec::new(),
        duration: round(clip.duration()).max(0.001),
        rows: [0; 4],
    };
    let legs = ["hip", "knee", "ankle"];
    for t in &clip.joints {
        let is_leg = legs.iter().any(|l| t.channel.contains(&format!("_{l}/")));
        if opts.feet_ik && is_leg {
            continue;
        }
        let id = channel_id(&t.channel);
        b.samples(&id, &t.channel, &t.values);
        b.output(&format!("{id}.out"), &format!("{id}_out"), &[&t.channel]);
    }
    for (k, axis) in ["x", "z"].into_iter().enumerate() {
        let id = format!("root_rotation_{axis}");
        let ch = format!("root/rotation/{axis}");
        b.samples(&id, &ch, &clip.root_rotation[k]);
        b.output(&format!("{id}.out"), &format!("{id}_out"), &[&ch]);
    }
    b.steps(
        "stance",
        "Stance (left) from the foot contacts",
        &clip.stance_left,
        clip.rate,
    );
    b.output("stance.out", "stance_out", &["stance"]);
    b.steps(
        "double_support",
        "Both feet down",
        &clip.double_support,
        clip.rate,
    );
    b.output(
        "double_support.out",
        "double_support_out",
        &["double_support"],
    );
    if opts.feet_ik {
        feet_network(&mut b, clip, opts.swing_peak);
    }
    {
        // Balance as in graphs/stand.json for the simulated character (kinematic playback
        // ignores them): the COM over the support, the torso upright.
        b.constant("toe_heel", "Toe-heel ratio", 0.4, "toe_heel_ratio");
        b.constant("com_kp", "COM kp (1/s^2)", 60.0, "gain/com_kp");
        b.constant("com_kd", "COM kd (1/s)", 20.0, "gain/com_kd");
        b.constant("torso_kp", "Torso kp (N m/rad)", 300.0, "gain/torso_kp");
        b.constant("torso_kd", "Torso kd (N m s/rad)", 30.0, "gain/torso_kd");
    }
    let description = if opts.feet_ik {
        "Mocap step-height editing (paper section 9, Figures 10-11): each foot's height from the motion capture plus one swing-offset spline, modulated by that foot's swing steps (from the mocap's foot contacts), drives the foot effectors (analytic IK); the upper body plays the retargeted joint angles. Change the middle point of \"swing_offset\" to raise the feet."
    } else {
        "Motion capture playback: the retargeted joint angles as dense trajectories, the stance state from the mocap's foot contacts."
    };
    let settings = json!({"physics_hz": 1200, "anim_hz": clip.rate, "solver_iterations": 4,
                          "kinematic": opts.kinematic});
    // One node or edge per line: the trajectories are long, the file stays readable.
    let lines = |items: &[Value]| {
        items
            .iter()
            .map(|v| format!("    {v}"))
            .collect::<Vec<_>>()
            .join(",\n")
    };
    format!(
        "{{\n  \"format\": {},\n  \"name\": {},\n  \"description\": {},\n  \"settings\": {},\n  \"nodes\": [\n{}\n  ],\n  \"edges\": [\n{}\n  ]\n}}\n",
        json!(crate::graph::FORMAT),
        json!(name),
        json!(description),
        settings,
        lines(&b.nodes),
        lines(&b.edges)
    )
}

/// Figure 10: mocap foot height + modulated swing offset → foot effector, for both feet.
fn feet_network(b: &mut Builder, clip: &Clip, peak: f32) {
    let spline = json!({"duration": 1.0, "mode": "hold", "points": [
        {"t": 0.0, "v": 0.0, "in": 0.0, "out": 0.0},
        {"t": 0.5, "v": round(peak), "in": 0.0, "out": 0.0},
        {"t": 1.0, "v": 0.0, "in": 0.0, "out": 0.0}]});
    b.node(
        1,
        "swing_offset",
        "spline",
        "Swing offset (m) over one swing",
        spline,
    );
    let height = clip.root_height.clone();
    b.samples("root_height", "root/position/y", &height);
    b.node(
        2,
        "root_position",
        "compose",
        "Root position goal",
        json!({}),
    );
    b.edge("root_height.out", "root_position.y");
    b.output("root_position.out", "root_position_out", &["root/position"]);
    for (k, side) in ["left", "right"].into_iter().enumerate() {
        let f = &clip.feet[k];
        let swing: Vec<bool> = f.contact.iter().map(|c| !c).collect();
        b.steps(
            &format!("{side}_swing"),
            &format!("{side} foot in the air"),
            &swing,
            clip.rate,
        );
        for (a, axis) in ["x", "y", "z"].into_iter().enumerate() {
            let label = format!("{side} foot {axis} from the mocap (m)");
            b.samples(&format!("{side}_foot_{axis}"), &label, &f.position[a]);
        }
        let m = format!("{side}_offset");
        b.node(
            1,
            &m,
            "modulation",
            &format!("{side} swing offset"),
            json!({}),
        );
        b.edge(&format!("{side}_swing.out"), &format!("{m}.step"));
        b.edge("swing_offset.out", &format!("{m}.high"));
        let h = format!("{side}_height");
        b.node(2, &h, "add", &format!("{side} foot height"), json!({}));
        b.edge(&format!("{side}_foot_y.out"), &format!("{h}.in"));
        b.edge(&format!("{m}.out"), &format!("{h}.in"));
        let c = format!("{side}_foot");
        b.node(2, &c, "compose", &format!("{side} foot goal"), json!({}));
        b.edge(&format!("{side}_foot_x.out"), &format!("{c}.x"));
        b.edge(&format!("{h}.out"), &format!("{c}.y"));
        b.edge(&format!("{side}_foot_z.out"), &format!("{c}.z"));
        let ch = format!("effector/{side}_foot/position");
        b.output(&format!("{c}.out"), &format!("{c}_out"), &[&ch]);
    }
}
