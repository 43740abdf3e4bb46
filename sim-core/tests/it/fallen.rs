//! The `fallen` sensor: false while the character stands, true from the step the fall rule
//! holds (pelvis below 0.5 m or a non-foot body on the ground) until a reset, and readable
//! by a graph through `root_state.fallen`.

use sim_core::graph::PortValue;
use sim_core::physics::Push;
use sim_core::sim::Simulation;

fn stand_with_root_state() -> String {
    let mut g: serde_json::Value =
        serde_json::from_str(include_str!("../../../graphs/stand.json")).unwrap();
    g["nodes"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!({ "id": "rs", "type": "root_state" }));
    g.to_string()
}

fn graph_says_fallen(sim: &Simulation) -> bool {
    let (plan, state) = sim.plan().unwrap();
    let v = plan.output_values(state);
    match v
        .iter()
        .find(|v| v.node == "rs" && v.port == "fallen")
        .map(|v| &v.value)
    {
        Some(PortValue::Bool(b)) => *b,
        other => panic!("root_state.fallen: {other:?}"),
    }
}

#[test]
fn fallen_turns_on_at_the_fall_stays_on_and_clears_on_reset() {
    let mut sim = Simulation::from_graph_json(&stand_with_root_state()).unwrap();
    for _ in 0..60 {
        sim.step_frame().unwrap();
    }
    assert!(
        !sim.sensors().fallen && !graph_says_fallen(&sim),
        "standing is not fallen"
    );
    sim.push(Push {
        body: "torso".into(),
        at: sim.time(),
        force: [0.0, 0.0, 1500.0],
        duration: 0.3,
    })
    .unwrap();
    let mut saw_fall_at = None;
    for _ in 0..300 {
        sim.step_frame().unwrap();
        if saw_fall_at.is_none() && sim.sensors().fallen {
            saw_fall_at = Some(sim.time());
        }
        if saw_fall_at.is_some() {
            assert!(sim.sensors().fallen, "fallen stays true once set");
        }
    }
    let at = saw_fall_at.expect("a 1500 N push topples the stand");
    assert!((sim.fall_time().unwrap() - at).abs() <= 1.0 / 60.0 + 1e-6);
    // The graph reads it on the frame after the sensors do (frames evaluate before physics).
    assert!(graph_says_fallen(&sim));
    sim.reset();
    sim.step_frame().unwrap();
    assert!(
        !sim.sensors().fallen && !graph_says_fallen(&sim),
        "a reset clears it"
    );
}

#[test]
fn reset_here_stands_the_character_up_where_it_fell() {
    let mut sim = Simulation::from_graph_json(include_str!("../../../graphs/walk.json")).unwrap();
    for _ in 0..240 {
        sim.step_frame().unwrap();
    }
    sim.push(Push {
        body: "torso".into(),
        at: sim.time(),
        force: [1500.0, 0.0, 0.0],
        duration: 0.3,
    })
    .unwrap();
    for _ in 0..240 {
        sim.step_frame().unwrap();
    }
    assert!(sim.sensors().fallen, "a 1500 N side push fells the walk");
    let mut before = Vec::new();
    sim.poses_into(&mut before);
    sim.reset_here();
    assert_eq!(sim.time(), 0.0);
    assert!(!sim.sensors().fallen);
    let mut after = Vec::new();
    sim.poses_into(&mut after);
    let root = sim.model().character().body_index("pelvis").unwrap() * 7;
    let fresh = Simulation::from_graph_json(include_str!("../../../graphs/walk.json")).unwrap();
    let mut start = Vec::new();
    fresh.poses_into(&mut start);
    // Standing again at the place it lay, at the start pose's height.
    assert!(
        (after[root] - before[root]).abs() < 1e-4
            && (after[root + 2] - before[root + 2]).abs() < 1e-4
    );
    assert!((after[root + 1] - start[root + 1]).abs() < 1e-6);
    // And it walks on from there.
    for _ in 0..120 {
        sim.step_frame().unwrap();
    }
    assert!(!sim.sensors().fallen, "it walks again after the reset");
}

#[test]
fn the_graphs_fall_height_is_the_fall_rules() {
    let with = |h: serde_json::Value| {
        let mut g: serde_json::Value = serde_json::from_str(&stand_with_root_state()).unwrap();
        g["settings"]["fall_height"] = h;
        g.to_string()
    };
    let stands = |text: &str| {
        let mut sim = Simulation::from_graph_json(text).unwrap();
        for _ in 0..30 {
            sim.step_frame().unwrap();
        }
        !sim.sensors().fallen
    };
    assert!(stands(&stand_with_root_state()), "the default 0.5 m");
    assert!(stands(&with(serde_json::json!(0.2))));
    // Standing, the pelvis is about 0.95 m up: a rule above it calls standing a fall.
    assert!(!stands(&with(serde_json::json!(1.2))));
    for bad in [serde_json::json!(-0.1), serde_json::json!(11.0)] {
        let err = match Simulation::from_graph_json(&with(bad.clone())) {
            Ok(_) => panic!("fall_height {bad} was taken"),
            Err(e) => e.to_string(),
        };
        assert!(err.contains("settings.fall_height"), "{bad}: {err}");
    }
}
