//! Descriptor nodes (travel, jump, step_height, effort, balanced, ever) against sensor
//! readings made up frame by frame, and against the real simulation standing still.

use serde_json::{json, Value};
use sim_core::character::CharacterDef;
use sim_core::control::ControlTargets;
use sim_core::graph::{compile, load, Plan, PlanState, PortValue};
use sim_core::physics::{FootContact, Sensors};
use sim_core::sim::Simulation;

fn plan_of(nodes: Value, edges: Value) -> Plan {
    let file = json!({"format": "mnet-graph/1", "nodes": nodes, "edges": edges});
    compile(&load(&file.to_string()).unwrap(), &CharacterDef::humanoid())
        .unwrap_or_else(|e| panic!("{e}"))
}

fn run(plan: &Plan, state: &mut PlanState, t: f32, s: &Sensors) {
    let mut targets = ControlTargets::rest(CharacterDef::humanoid().joints.len());
    plan.evaluate(state, t, s, &mut targets);
}

fn scalar(plan: &Plan, state: &PlanState, node: &str, port: &str) -> f32 {
    match plan.value(state, plan.port(node, port).expect("port")) {
        PortValue::Scalar(x) => x,
        PortValue::Bool(b) => b as u8 as f32,
        PortValue::Vec3(v) => panic!("vec3 {v:?}"),
    }
}

fn foot(x: f32, y: f32, z: f32, contact: bool) -> FootContact {
    FootContact {
        in_contact: contact,
        normal_force: if contact { 300.0 } else { 0.0 },
        center_of_pressure: [x, 0.0, z],
        position: [x, y, z],
        ..FootContact::default()
    }
}

fn sensors(com: [f32; 3], heading: f32, feet: Vec<FootContact>) -> Sensors {
    Sensors {
        com,
        heading,
        feet,
        ..Sensors::default()
    }
}

#[test]
fn travel_measures_in_the_starting_heading_frame() {
    let p = plan_of(json!([{"id": "tr", "type": "travel"}]), json!([]));
    let mut st = p.new_state();
    // Facing +x (heading pi/2): forward is +x, left is -z.
    let h = std::f32::consts::FRAC_PI_2;
    run(&p, &mut st, 0.0, &sensors([1.0, 0.9, 2.0], h, vec![]));
    assert_eq!(scalar(&p, &st, "tr", "distance"), 0.0);
    assert_eq!(scalar(&p, &st, "tr", "speed"), 0.0);
    run(&p, &mut st, 2.0, &sensors([4.0, 0.9, 1.0], h + 0.5, vec![]));
    let close = |a: f32, b: f32| (a - b).abs() < 1e-5;
    assert!(close(scalar(&p, &st, "tr", "forward"), 3.0));
    assert!(close(scalar(&p, &st, "tr", "lateral"), 1.0));
    assert!(close(scalar(&p, &st, "tr", "distance"), 10f32.sqrt()));
    assert!(close(scalar(&p, &st, "tr", "speed"), 10f32.sqrt() / 2.0));
    assert!(close(scalar(&p, &st, "tr", "turn"), 0.5));
}

#[test]
fn jump_distance_height_and_air_time() {
    let p = plan_of(json!([{"id": "j", "type": "jump"}]), json!([]));
    let mut st = p.new_state();
    let both = |z: f32, y: f32, c: bool| vec![foot(0.1, y, z, c), foot(-0.1, y, z, c)];
    run(
        &p,
        &mut st,
        0.0,
        &sensors([0.0, 0.9, 0.0], 0.0, both(0.0, 0.03, true)),
    );
    run(
        &p,
        &mut st,
        0.1,
        &sensors([0.0, 1.1, 0.2], 0.0, both(0.2, 0.3, false)),
    );
    assert_eq!(scalar(&p, &st, "j", "airborne"), 1.0);
    run(
        &p,
        &mut st,
        0.3,
        &sensors([0.0, 1.0, 0.5], 0.0, both(0.5, 0.2, false)),
    );
    run(
        &p,
        &mut st,
        0.4,
        &sensors([0.0, 0.85, 0.7], 0.0, both(0.7, 0.03, true)),
    );
    let close = |a: f32, b: f32| (a - b).abs() < 1e-5;
    assert!(close(scalar(&p, &st, "j", "distance"), 0.7));
    assert!(close(scalar(&p, &st, "j", "height"), 0.2));
    // Frames at 0.1 and 0.3 see both feet up: each adds the time since the frame before.
    assert!(close(scalar(&p, &st, "j", "air_time"), 0.3));
    assert_eq!(scalar(&p, &st, "j", "airborne"), 0.0);
}

#[test]
fn step_height_effort_balance_and_latch() {
    let p = plan_of(
        json!([
            {"id": "sh", "type": "step_height"},
            {"id": "ef", "type": "effort"},
            {"id": "bal", "type": "balanced", "params": {"max_offset": 0.1, "max_speed": 0.2}},
            {"id": "rs", "type": "root_state"},
            {"id": "bad", "type": "ever"}
        ]),
        json!([{"from": "rs.bad_contact", "to": "bad.in"}]),
    );
    let mut st = p.new_state();
    let mut s = sensors(
        [0.0, 0.9, 0.05],
        0.0,
        vec![foot(0.1, 0.03, 0.0, true), foot(-0.1, 0.03, 0.0, true)],
    );
    s.total_torque = 100.0;
    run(&p, &mut st, 0.0, &s);
    assert_eq!(scalar(&p, &st, "bal", "out"), 1.0);
    assert_eq!(scalar(&p, &st, "bad", "out"), 0.0);
    s.feet[0] = foot(0.1, 0.15, 0.1, false);
    s.total_torque = 300.0;
    s.bad_contact = true;
    run(&p, &mut st, 0.5, &s);
    assert_eq!(
        scalar(&p, &st, "bal", "out"),
        0.0,
        "one foot up is not balanced"
    );
    s.feet[0] = foot(0.1, 0.03, 0.0, true);
    s.bad_contact = false;
    s.com_velocity = [0.0, 0.0, 0.5];
    s.total_torque = 200.0;
    run(&p, &mut st, 1.0, &s);
    assert_eq!(
        scalar(&p, &st, "bal", "out"),
        0.0,
        "moving at 0.5 m/s is not balanced"
    );
    assert_eq!(
        scalar(&p, &st, "bad", "out"),
        1.0,
        "the latch keeps the bad contact"
    );
    assert!((scalar(&p, &st, "sh", "max") - 0.12).abs() < 1e-5);
    assert!((scalar(&p, &st, "ef", "mean") - 200.0).abs() < 1e-3);
    assert!((scalar(&p, &st, "ef", "total") - (300.0 * 0.5 + 200.0 * 0.5)).abs() < 1e-2);
}

#[test]
fn standing_still_is_balanced_and_goes_nowhere() {
    let mut g: Value = serde_json::from_str(include_str!("../../../graphs/stand.json")).unwrap();
    g["nodes"].as_array_mut().unwrap().extend([
        json!({"id": "tr", "type": "travel"}),
        json!({"id": "bal", "type": "balanced"}),
        json!({"id": "ef", "type": "effort"}),
        json!({"id": "j", "type": "jump"}),
    ]);
    let mut sim = Simulation::from_graph_json(&g.to_string()).unwrap();
    for _ in 0..120 {
        sim.step_frame().unwrap();
    }
    let (plan, state) = sim.plan().unwrap();
    let read = |n: &str, port: &str| scalar(plan, state, n, port);
    assert!(read("tr", "distance") < 0.03, "{}", read("tr", "distance"));
    assert!(read("j", "distance").abs() < 0.02);
    assert_eq!(read("j", "air_time"), 0.0);
    assert_eq!(
        read("bal", "out"),
        1.0,
        "offset {} speed {}",
        read("bal", "offset"),
        read("bal", "speed")
    );
    assert!(
        read("ef", "mean") > 10.0,
        "standing needs torque: {}",
        read("ef", "mean")
    );
}
