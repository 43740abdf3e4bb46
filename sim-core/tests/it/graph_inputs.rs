//! Graph inputs: the `input` node, set by name within its range, listed by the plan, kept
//! by a hot swap, and applied over time (`--inputs`); the motion follows the input.

use sim_core::character::CharacterDef;
use sim_core::graph::{self, with_input_defaults};
use sim_core::sim::{parse_input_keys, InputKey, Simulation};

const ELBOW: &str = include_str!("../fixtures/stand-elbow-input.json");

fn poses(sim: &Simulation) -> Vec<f32> {
    let mut out = Vec::new();
    sim.poses_into(&mut out);
    out
}

fn message(e: sim_core::Error) -> String {
    e.to_string()
}

#[test]
fn the_plan_lists_its_inputs_and_checks_every_value() {
    let file = graph::load(ELBOW).unwrap();
    let plan = graph::compile(&file, &CharacterDef::humanoid()).unwrap();
    let inputs = plan.inputs();
    assert_eq!(inputs.len(), 1);
    assert_eq!(
        (
            inputs[0].name.as_str(),
            inputs[0].min,
            inputs[0].max,
            inputs[0].default
        ),
        ("elbow", -2.5, 0.0, -0.2)
    );
    let mut state = plan.new_state();
    assert_eq!(plan.input_values(&state), vec![-0.2]);
    plan.set_input(&mut state, "elbow", -1.0).unwrap();
    assert_eq!(plan.input_values(&state), vec![-1.0]);
    let unknown = message(plan.set_input(&mut state, "speed", 1.0).unwrap_err());
    assert!(
        unknown.contains("input \"speed\": no such input; the graph's inputs are elbow"),
        "{unknown}"
    );
    for bad in [f32::NAN, 0.5, -3.0, f32::INFINITY] {
        let e = message(plan.set_input(&mut state, "elbow", bad).unwrap_err());
        assert!(
            e.contains("input \"elbow\": takes values from -2.5 to 0"),
            "{bad}: {e}"
        );
    }
    assert_eq!(
        plan.input_values(&state),
        vec![-1.0],
        "a refused value changes nothing"
    );
}

#[test]
fn two_inputs_with_one_name_are_refused_naming_both_nodes() {
    let text = include_str!("../hostile/graph/input-duplicate-name.json");
    let e = message(
        graph::compile(&graph::load(text).unwrap(), &CharacterDef::humanoid()).unwrap_err(),
    );
    assert!(e.contains("node \"b\" port \"name\""), "{e}");
    assert!(
        e.contains("nodes \"a\" and \"b\" need different names"),
        "{e}"
    );
}

#[test]
fn the_arms_follow_the_input_from_the_frame_it_is_set() {
    let mut fixed = Simulation::from_graph_json(ELBOW).unwrap();
    let mut keyed = Simulation::from_graph_json(ELBOW).unwrap();
    let keys = parse_input_keys(
        r#"{"format": "mnet-inputs/1", "keys": [{"t": 0.5, "name": "elbow", "value": -1.4}]}"#,
    )
    .unwrap();
    keyed.schedule_inputs(&keys).unwrap();
    // Frame 30 is the first at or after 0.5 s: until it, both move alike.
    for _ in 0..30 {
        fixed.step_frame().unwrap();
        keyed.step_frame().unwrap();
    }
    assert_eq!(poses(&fixed), poses(&keyed));
    assert_eq!(keyed.inputs()[0].value, -0.2);
    keyed.step_frame().unwrap();
    fixed.step_frame().unwrap();
    assert_eq!(keyed.inputs()[0].value, -1.4);
    for _ in 0..60 {
        fixed.step_frame().unwrap();
        keyed.step_frame().unwrap();
    }
    // The forearms hang at another angle: their bodies moved by centimetres.
    let (a, b) = (poses(&fixed), poses(&keyed));
    let moved = a
        .chunks(7)
        .zip(b.chunks(7))
        .map(|(p, q)| {
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .fold(0.0f32, f32::max);
    assert!(moved > 0.05, "the most any body moved: {moved} m");

    // Setting it by hand at that frame is the same motion, bit for bit.
    let mut by_hand = Simulation::from_graph_json(ELBOW).unwrap();
    for f in 0..91 {
        if f == 30 {
            by_hand.set_input("elbow", -1.4).unwrap();
        }
        by_hand.step_frame().unwrap();
    }
    assert_eq!(poses(&by_hand), b);
    // Reset restores the default.
    by_hand.reset();
    assert_eq!(by_hand.inputs()[0].value, -0.2);
}

#[test]
fn a_hot_swap_keeps_inputs_that_still_exist() {
    let mut sim = Simulation::from_graph_json(ELBOW).unwrap();
    sim.set_input("elbow", -1.0).unwrap();
    sim.step_frame().unwrap();
    sim.load_graph_json(&ELBOW.replace("\"max\": 0.0", "\"max\": 0.5"))
        .unwrap();
    assert_eq!(sim.inputs()[0].value, -1.0, "kept across the swap");
    assert_eq!(sim.inputs()[0].def.max, 0.5, "with the new range");
    // A new range that no longer holds the value: back to the default.
    sim.load_graph_json(&ELBOW.replace("\"min\": -2.5", "\"min\": -0.5"))
        .unwrap();
    assert_eq!(sim.inputs()[0].value, -0.2);
    // Renamed: a new input at its default; the old name is gone.
    sim.set_input("elbow", -0.4).unwrap();
    sim.load_graph_json(&ELBOW.replace("\"name\": \"elbow\"", "\"name\": \"arms\""))
        .unwrap();
    assert_eq!(sim.inputs()[0].def.name, "arms");
    assert_eq!(sim.inputs()[0].value, -0.2);
    assert!(sim.set_input("elbow", -0.4).is_err());
}

#[test]
fn input_defaults_start_a_run_as_if_the_file_said_so() {
    // What `--input` does: the defaults change, so the pose at time 0 follows them too.
    let file = graph::load(ELBOW).unwrap();
    let preset = with_input_defaults(&file, &[("elbow".into(), -0.9)]).unwrap();
    let by_hand = graph::load(&ELBOW.replace("\"default\": -0.2", "\"default\": -0.9")).unwrap();
    let mut a = Simulation::from_graph(&preset, CharacterDef::humanoid()).unwrap();
    let mut edited = Simulation::from_graph(&by_hand, CharacterDef::humanoid()).unwrap();
    let mut b = Simulation::from_graph(&file, CharacterDef::humanoid()).unwrap();
    assert_eq!(a.inputs()[0].value, -0.9);
    for _ in 0..30 {
        edited.step_frame().unwrap();
    }
    assert_ne!(
        poses(&a),
        poses(&b),
        "the arms start bent by the new default"
    );
    // Set after the start instead, the arms get there later: another motion.
    b.set_input("elbow", -0.9).unwrap();
    for _ in 0..30 {
        a.step_frame().unwrap();
        b.step_frame().unwrap();
    }
    assert_ne!(poses(&a), poses(&b));
    assert_eq!(poses(&a), poses(&edited), "the same as editing the file");
    let e = message(with_input_defaults(&file, &[("elbow".into(), 1.0)]).unwrap_err());
    assert!(e.contains("takes values from -2.5 to 0, found 1"), "{e}");
}

#[test]
fn keys_are_applied_in_time_order() {
    let keys = vec![
        InputKey {
            t: 1.0,
            name: "elbow".into(),
            value: -2.0,
        },
        InputKey {
            t: 0.25,
            name: "elbow".into(),
            value: -1.0,
        },
    ];
    let mut sim = Simulation::from_graph_json(ELBOW).unwrap();
    sim.schedule_inputs(&keys).unwrap();
    for _ in 0..16 {
        sim.step_frame().unwrap();
    }
    assert_eq!(sim.inputs()[0].value, -1.0, "0.25 s is frame 15");
    for _ in 0..45 {
        sim.step_frame().unwrap();
    }
    assert_eq!(sim.inputs()[0].value, -2.0);
}
