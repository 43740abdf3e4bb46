//! Channels, mirroring, templates, hot swap, migrations, live values and speed.

use serde_json::{json, Value};
use sim_core::character::CharacterDef;
use sim_core::control::{ControlTargets, TargetFrame};
use sim_core::graph::{compile, load, Plan, PortValue};
use sim_core::physics::Sensors;

fn plan_of(file: &Value) -> Plan {
    compile(&load(&file.to_string()).unwrap(), &CharacterDef::humanoid())
        .unwrap_or_else(|e| panic!("{e}"))
}

fn graph(nodes: Value, edges: Value) -> Value {
    json!({"format": "mnet-graph/1", "name": "t", "nodes": nodes, "edges": edges})
}

fn frame(plan: &Plan, t: f32, sensors: &Sensors) -> ControlTargets {
    let mut state = plan.new_state();
    let mut targets = ControlTargets::rest(CharacterDef::humanoid().joints.len());
    plan.evaluate(&mut state, t, sensors, &mut targets);
    targets
}

fn joint(name: &str) -> usize {
    CharacterDef::humanoid().joint_index(name).unwrap()
}

#[test]
fn one_value_drives_both_sides_with_mirroring() {
    let p = plan_of(&graph(
        json!([
            {"id": "k", "type": "constant", "params": {"value": 0.3}},
            {"id": "o", "type": "output", "params": {"channels": [
                "joint/left_hip/angle/z", "~joint/right_hip/angle/z", "joint/left_shoulder/angle/x", "-joint/right_shoulder/angle/x",
                "~joint/right_hip/angle/x"]}},
            {"id": "v", "type": "constant_vec3", "params": {"value": [0.1, -0.9, 0.2]}},
            {"id": "feet", "type": "output", "params": {"channels": ["effector/left_foot/position", "~effector/right_foot/position"]}},
            {"id": "st", "type": "constant_bool", "params": {"value": true}},
            {"id": "stance", "type": "output", "params": {"channels": ["~stance", "joint/back/heading_frame", "double_support"]}}
        ]),
        json!([{"from": "k.out", "to": "o.in"}, {"from": "v.out", "to": "feet.in"}, {"from": "st.out", "to": "stance.in"}]),
    ));
    let t = frame(&p, 0.0, &Sensors::default());
    assert_eq!(t.joints[joint("left_hip")].angle[2], 0.3);
    assert_eq!(t.joints[joint("right_hip")].angle[2], -0.3);
    assert_eq!(t.joints[joint("right_hip")].angle[0], 0.3);
    assert_eq!(t.joints[joint("left_shoulder")].angle[0], 0.3);
    assert_eq!(t.joints[joint("right_shoulder")].angle[0], -0.3);
    assert_eq!(t.effectors[0].position, Some([0.1, -0.9, 0.2]));
    assert_eq!(t.effectors[1].position, Some([-0.1, -0.9, 0.2]));
    assert!(!t.stance_left);
    assert!(t.double_support);
    assert_eq!(t.joints[joint("back")].frame, TargetFrame::Heading);
    assert_eq!(p.channels().len(), 10);
}

#[test]
fn gains_and_scalars() {
    let p = plan_of(&graph(
        json!([
            {"id": "k", "type": "constant", "params": {"value": 2}},
            {"id": "o", "type": "output", "params": {"channels": ["gain/com_kp", "gain/gravity_comp", "stiffness", "toe_heel_ratio",
                "stance_swing_ratio", "com_velocity/z", "joint/left_knee/stiffness", "root/rotation/x", "joint/waist/offset/y"]}}
        ]),
        json!([{"from": "k.out", "to": "o.in"}]),
    ));
    let t = frame(&p, 0.0, &Sensors::default());
    assert_eq!(
        (
            t.gains.com_kp,
            t.gains.gravity_comp,
            t.stiffness,
            t.toe_heel_ratio,
            t.stance_swing_ratio
        ),
        (2.0, 2.0, 2.0, 2.0, 2.0)
    );
    assert_eq!(t.com_velocity, [0.0, 0.0, 2.0]);
    assert_eq!(t.joints[joint("left_knee")].stiffness, 2.0);
    assert_eq!(t.root_rotation, Some([2.0, 0.0, 0.0]));
    assert_eq!(t.joints[joint("waist")].offset[1], 2.0);
    assert!(
        p.warnings()
            .iter()
            .any(|w| w.message.contains("root/rotation")),
        "{:?}",
        p.warnings()
    );
}

#[test]
fn mix_gives_each_end_exactly() {
    // -0.3 + (0.77 - -0.3) * 1 misses 0.77 by a rounding in f32; a blend must give b itself.
    let at = |t: f32| {
        let p = plan_of(&graph(
            json!([
                {"id": "a", "type": "constant", "params": {"value": -0.3}},
                {"id": "b", "type": "constant", "params": {"value": 0.77}},
                {"id": "t", "type": "constant", "params": {"value": t}},
                {"id": "m", "type": "mix"},
                {"id": "o", "type": "output", "params": {"channels": ["com_velocity/z"]}}
            ]),
            json!([{"from": "a.out", "to": "m.a"}, {"from": "b.out", "to": "m.b"},
                   {"from": "t.out", "to": "m.t"}, {"from": "m.out", "to": "o.in"}]),
        ));
        frame(&p, 0.0, &Sensors::default()).com_velocity[2]
    };
    assert_eq!(at(0.0), -0.3);
    assert_eq!(at(1.0), 0.77);
    assert!((at(0.5) - 0.235).abs() < 1e-6);
}

#[test]
fn simbicon_like_feedback_reads_sensors() {
    // theta = 0.2 + cd * d + cv * v, sent to the stance-side hip by a switch.
    let p = plan_of(&graph(
        json!([
            {"id": "com", "type": "com_position"},
            {"id": "vel", "type": "com_velocity"},
            {"id": "cd", "type": "gain", "params": {"gain": 0.5}},
            {"id": "cv", "type": "gain", "params": {"gain": 0.2, "offset": 0.2}},
            {"id": "sum", "type": "add"},
            {"id": "step", "type": "constant_bool", "params": {"value": true}},
            {"id": "sw", "type": "switch"},
            {"id": "o", "type": "output", "params": {"channels": ["joint/left_hip/angle/x"]}}
        ]),
        json!([
            {"from": "com.sagittal", "to": "cd.in"}, {"from": "vel.sagittal", "to": "cv.in"},
            {"from": "cd.out", "to": "sum.in"}, {"from": "cv.out", "to": "sum.in"},
            {"from": "step.out", "to": "sw.step"}, {"from": "sum.out", "to": "sw.high"}, {"from": "sw.out", "to": "o.in"}
        ]),
    ));
    let s = Sensors {
        com_from_stance_local: [0.0, 0.9, 0.1],
        com_velocity_local: [0.0, 0.0, 1.0],
        ..Default::default()
    };
    let t = frame(&p, 0.0, &s);
    assert!((t.joints[joint("left_hip")].angle[0] - (0.2 + 0.05 + 0.2)).abs() < 1e-6);
}

fn arm_template_graph(extra_constant: bool) -> Value {
    let mut nodes = json!([
        {"id": "step", "type": "step", "params": {"duration": 1.0, "points": [{"t": 0, "v": 1}, {"t": 0.5, "v": 0}]}},
        {"id": "not", "type": "invert"},
        {"id": "left", "type": "template", "params": {"template": "arm"}},
        {"id": "right", "type": "template", "params": {"template": "arm"}},
        {"id": "lo", "type": "output", "params": {"channels": ["joint/left_shoulder/angle/x"]}},
        {"id": "ro", "type": "output", "params": {"channels": ["-joint/right_shoulder/angle/x"]}}
    ]);
    if extra_constant {
        nodes
            .as_array_mut()
            .unwrap()
            .push(json!({"id": "extra", "type": "constant", "params": {"value": 5}}));
    }
    json!({
        "format": "mnet-graph/1", "name": "arms",
        "templates": [{
            "id": "arm",
            "inputs": [{"name": "step", "to": ["mod.step"]}],
            "outputs": [{"name": "angle", "from": "smooth.out"}],
            "nodes": [
                {"id": "swing", "type": "spline", "params": {"duration": 1, "mode": "hold",
                    "points": [{"t": 0, "v": 0, "in": 1, "out": 1}, {"t": 1, "v": 1, "in": 1, "out": 1}]}},
                {"id": "mod", "type": "modulation"},
                {"id": "smooth", "type": "smooth", "params": {"time_constant": 0.05}}
            ],
            "edges": [{"from": "swing.out", "to": "mod.high"}, {"from": "mod.out", "to": "smooth.in"}]
        }],
        "nodes": nodes,
        "edges": [
            {"from": "step.out", "to": "left.step"}, {"from": "step.out", "to": "not.in"}, {"from": "not.out", "to": "right.step"},
            {"from": "left.angle", "to": "lo.in"}, {"from": "right.angle", "to": "ro.in"}
        ]
    })
}

#[test]
fn templates_expand_per_instance() {
    let p = plan_of(&arm_template_graph(false));
    assert_eq!(p.node_count(), 4 + 3 * 2);
    let mut state = p.new_state();
    let mut t = ControlTargets::rest(CharacterDef::humanoid().joints.len());
    for k in 0..=45 {
        p.evaluate(&mut state, k as f32 / 60.0, &Sensors::default(), &mut t);
    }
    // At 0.75 s the right arm is halfway through its (inverted) high step; smoothing lags.
    let values = p.output_values(&state);
    let get = |n: &str, port: &str| {
        values
            .iter()
            .find(|v| v.node == n && v.port == port)
            .map(|v| v.value)
    };
    assert!(
        matches!(get("right/mod", "out"), Some(PortValue::Scalar(x)) if (x - 0.5).abs() < 1e-4)
    );
    assert!(matches!(get("left/mod", "out"), Some(PortValue::Scalar(x)) if x == 0.0));
    // Template outputs are watchable under the instance's id.
    assert!(get("right", "angle").is_some());
    assert!(t.joints[joint("right_shoulder")].angle[0] < -0.3);
}

#[test]
fn template_errors_name_the_instance() {
    let mut g = arm_template_graph(false);
    g["edges"] =
        json!([{"from": "left.nothing", "to": "lo.in"}, {"from": "step.out", "to": "right.bogus"}]);
    let f = load(&g.to_string()).unwrap();
    let Err(sim_core::Error::Invalid(i)) = compile(&f, &CharacterDef::humanoid()) else {
        panic!()
    };
    assert!(
        i.iter()
            .any(|i| i.node.as_deref() == Some("left") && i.port.as_deref() == Some("nothing")),
        "{i:?}"
    );
    assert!(i
        .iter()
        .any(|i| i.node.as_deref() == Some("right") && i.port.as_deref() == Some("bogus")));
    assert!(
        i.iter().any(|i| i.node.as_deref() == Some("left")
            && i.port.as_deref() == Some("step")
            && i.message.contains("not connected")),
        "{i:?}"
    );
    // A template that contains itself.
    let mut g = arm_template_graph(false);
    g["templates"][0]["nodes"]
        .as_array_mut()
        .unwrap()
        .push(json!({"id": "me", "type": "template", "params": {"template": "arm"}}));
    let Err(sim_core::Error::Invalid(i)) =
        compile(&load(&g.to_string()).unwrap(), &CharacterDef::humanoid())
    else {
        panic!()
    };
    assert!(
        i.iter().any(|i| i.message.contains("contains itself")),
        "{i:?}"
    );
}

#[test]
fn hot_swap_keeps_node_state() {
    let old = plan_of(&arm_template_graph(false));
    let new = plan_of(&arm_template_graph(true));
    let sensors = Sensors::default();
    let n = CharacterDef::humanoid().joints.len();
    let mut reference_state = old.new_state();
    let mut swapped_state = old.new_state();
    let (mut a, mut b) = (ControlTargets::rest(n), ControlTargets::rest(n));
    for k in 0..40 {
        let t = k as f32 / 60.0;
        old.evaluate(&mut reference_state, t, &sensors, &mut a);
        old.evaluate(&mut swapped_state, t, &sensors, &mut b);
    }
    let mut swapped_state = new.carry_over(&old, &swapped_state);
    let mut fresh = new.new_state();
    let mut c = ControlTargets::rest(n);
    for k in 40..50 {
        let t = k as f32 / 60.0;
        old.evaluate(&mut reference_state, t, &sensors, &mut a);
        new.evaluate(&mut swapped_state, t, &sensors, &mut b);
        new.evaluate(&mut fresh, t, &sensors, &mut c);
        assert_eq!(a, b, "frame {k}: the swapped graph continues exactly");
    }
    // Without carrying over, the smoothers restart and the output differs.
    assert_ne!(a, c);
}

#[test]
fn legacy_format_migrates() {
    let v0 = r#"{"format": "mnet-graph/0", "name": "old", "anim_rate": 30, "physics_rate": 1200,
        "nodes": [{"id": "k", "kind": "constant", "value": 0.25, "x": 10, "y": 20},
                  {"id": "o", "kind": "output", "channel": "joint/left_knee/angle/x"}],
        "links": [{"from": ["k", "out"], "to": ["o", "in"]}]}"#;
    let f = load(v0).unwrap();
    assert_eq!(f.format, sim_core::graph::FORMAT);
    assert_eq!(f.settings.anim_hz, 30.0);
    assert_eq!(f.nodes[0].position, Some([10.0, 20.0]));
    assert_eq!(f.edges[0].from, "k.out");
    let p = compile(&f, &CharacterDef::humanoid()).unwrap();
    assert_eq!(
        frame(&p, 0.0, &Sensors::default()).joints[joint("left_knee")].angle[0],
        0.25
    );
    assert!(load(r#"{"format": "mnet-graph/0", "links": 3}"#).is_err());
    // Round trip: the migrated file saved and loaded again is the same.
    assert_eq!(load(&f.to_json()).unwrap(), f);
}

#[test]
fn two_hundred_nodes_evaluate_in_microseconds() {
    // 50 chains of step -> modulation(spline) -> gain -> output-ish adds.
    let mut nodes = vec![
        json!({"id": "step", "type": "step", "params": {"points": [{"t": 0, "v": 1}, {"t": 0.5, "v": 0}]}}),
        json!({"id": "com", "type": "com_velocity"}),
    ];
    let mut edges = Vec::new();
    for i in 0..49 {
        nodes.push(json!({"id": format!("s{i}"), "type": "spline", "params": {"points": [{"t": 0, "v": 0}, {"t": 0.5, "v": i}, {"t": 1, "v": 0}]}}));
        nodes.push(json!({"id": format!("m{i}"), "type": "modulation"}));
        nodes.push(json!({"id": format!("g{i}"), "type": "gain", "params": {"gain": 0.5}}));
        nodes.push(json!({"id": format!("a{i}"), "type": "add"}));
        edges.push(json!({"from": "step.out", "to": format!("m{i}.step")}));
        edges.push(json!({"from": format!("s{i}.out"), "to": format!("m{i}.high")}));
        edges.push(json!({"from": format!("m{i}.out"), "to": format!("g{i}.in")}));
        edges.push(json!({"from": format!("g{i}.out"), "to": format!("a{i}.in")}));
        edges.push(json!({"from": "com.sagittal", "to": format!("a{i}.in")}));
    }
    nodes.push(
        json!({"id": "o", "type": "output", "params": {"channels": ["joint/left_knee/angle/x"]}}),
    );
    edges.push(json!({"from": "a0.out", "to": "o.in"}));
    let p = plan_of(&graph(Value::Array(nodes), Value::Array(edges)));
    assert!(p.node_count() >= 197);
    let mut state = p.new_state();
    let mut t = ControlTargets::rest(CharacterDef::humanoid().joints.len());
    let sensors = Sensors::default();
    let frames = 20_000;
    let start = std::time::Instant::now();
    for k in 0..frames {
        p.evaluate(&mut state, k as f32 / 60.0, &sensors, &mut t);
    }
    let per_frame = start.elapsed().as_secs_f64() / frames as f64 * 1e6;
    println!(
        "{} nodes, {} kernels: {per_frame:.2} us per frame",
        p.node_count(),
        p.op_count()
    );
    assert!(per_frame < 200.0, "{per_frame} us per frame");
}
