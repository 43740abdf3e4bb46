//! Controllers in sequence: templates of one document run one after another with their
//! own clocks, switched by booleans of the graph with blended targets. The shipped
//! stand-walk-jump, the rules of the `sequence` section, inputs across controllers, hot
//! swaps.

use sim_core::character::CharacterDef;
use sim_core::graph;
use sim_core::sim::{simulate, Simulation};

const SWJ: &str = include_str!("../../../graphs/stand-walk-jump.json");

/// A document of two controllers: `a` holds the waist at 0 until `at` seconds into it,
/// then hands over (blend `blend`) to `b`, which bends the waist by input `lean`.
fn two(at: f32, blend: f32, extra: &str) -> String {
    format!(
        r#"{{"format": "mnet-graph/2", "nodes": [{{"id": "top_clock", "type": "clock"}}, {{"id": "late", "type": "threshold", "params": {{"level": 100}}}}],
        "edges": [{{"from": "top_clock.time", "to": "late.in"}}],
        "templates": [
          {{"id": "a", "nodes": [{{"id": "c", "type": "clock"}}, {{"id": "done", "type": "threshold", "params": {{"level": {at}}}}},
                                {{"id": "zero", "type": "constant", "params": {{"value": 0}}}}, {{"id": "o", "type": "output", "params": {{"channels": ["joint/waist/angle/x"]}}}}],
           "edges": [{{"from": "c.time", "to": "done.in"}}, {{"from": "zero.out", "to": "o.in"}}]}},
          {{"id": "b", "nodes": [{{"id": "lean", "type": "input", "params": {{"name": "lean", "min": -1, "max": 1, "default": 0.5}}}},
                                {{"id": "o", "type": "output", "params": {{"channels": ["joint/waist/angle/x"]}}}}],
           "edges": [{{"from": "lean.out", "to": "o.in"}}]}}
        ],
        "sequence": {{"start": "a", "controllers": [{{"name": "a", "template": "a"}}, {{"name": "b", "template": "b"}}],
                     "transitions": [{{"from": "a", "to": "b", "when": "done", "blend": {blend}}}{extra}]}}}}"#
    )
}

fn waist(sim: &Simulation) -> f32 {
    let j = sim.model().character().joint_index("waist").unwrap();
    sim.targets().joints[j].angle[0]
}

#[test]
fn stand_walk_jump_runs_its_controllers_in_order_and_ends_balanced() {
    let mut sim = Simulation::from_graph_json(SWJ).unwrap();
    let r = simulate(&mut sim, 30.0, &[]).unwrap();
    let names: Vec<&str> = r.controllers.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["stand", "walk", "stop", "jump", "rest"]);
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    assert!(r.motion.balanced_at_end, "not balanced at 30 s");
    // the walk went 5 m (its own condition) and the jump left the ground after it
    let walk = &r.controllers[1];
    let stop = &r.controllers[2];
    assert!(
        stop.time - walk.time > 3.0,
        "walked only {} s",
        stop.time - walk.time
    );
    assert!(
        r.motion.flight_time_s > 0.2,
        "flight {} s",
        r.motion.flight_time_s
    );
    let takeoff = r.motion.takeoff_time_s.unwrap();
    assert!(
        takeoff > r.controllers[3].time,
        "took off at {takeoff} s, before the jump started"
    );
    assert!(r.distance_m > 5.0, "COM moved {} m", r.distance_m);
}

#[test]
fn a_switch_starts_the_new_controllers_clock_and_blends_the_targets() {
    let mut sim = Simulation::from_graph_json(&two(0.5, 0.5, "")).unwrap();
    let mut seen = Vec::new();
    for _ in 0..90 {
        sim.step_frame().unwrap();
        let a = sim.active_controller().unwrap();
        seen.push((a.name.clone(), a.time, a.weight, waist(&sim)));
    }
    // `done` (a's clock past 0.5 s) switches at the next frame: b's time 0, weight 0
    let k = seen.iter().position(|s| s.0 == "b").unwrap();
    assert!(
        seen[k - 1].1 >= 0.5 && seen[k - 1].1 < 0.55,
        "{:?}",
        seen[k - 1]
    );
    assert_eq!(seen[k].1, 0.0);
    assert_eq!(seen[k].3, 0.0);
    // halfway through the blend (0.25 s = 15 frames): half of the input's 0.5
    assert!((seen[k + 15].3 - 0.25).abs() < 1e-4, "{:?}", seen[k + 15]);
    // after it: b alone
    assert_eq!(seen[89].3, 0.5);
    assert_eq!(seen[89].2, 1.0);
}

#[test]
fn an_input_set_before_its_controller_runs_is_kept_when_it_starts() {
    let mut sim = Simulation::from_graph_json(&two(0.2, 0.0, "")).unwrap();
    let names: Vec<String> = sim.inputs().iter().map(|i| i.def.name.clone()).collect();
    assert_eq!(names, ["lean"]);
    sim.set_input("lean", -0.3).unwrap();
    for _ in 0..30 {
        sim.step_frame().unwrap();
    }
    assert_eq!(sim.active_controller().unwrap().name, "b");
    assert_eq!(waist(&sim), -0.3);
    assert!(sim
        .set_input("lean", 3.0)
        .unwrap_err()
        .to_string()
        .contains("lean"));
}

#[test]
fn a_transition_from_any_controller_reads_the_top_level_graph() {
    // `late` (top level) fires at 100 s; with the level at 0.3 s via a second file
    let text = two(100.0, 0.0, "").replace(r#""level": 100}"#, r#""level": 0.3}"#);
    let text = text.replace(
        r#""when": "done", "blend": 0}"#,
        r#""when": "done", "blend": 0}, {"from": "*", "to": "b", "when": "late.out", "blend": 0}"#,
    );
    let mut sim = Simulation::from_graph_json(&text).unwrap();
    for _ in 0..30 {
        sim.step_frame().unwrap();
    }
    assert_eq!(sim.active_controller().unwrap().name, "b");
}

#[test]
fn a_hot_swap_keeps_the_running_controller() {
    let text = two(0.2, 0.0, "");
    let mut sim = Simulation::from_graph_json(&text).unwrap();
    for _ in 0..30 {
        sim.step_frame().unwrap();
    }
    let before = sim.active_controller().unwrap();
    sim.load_graph_json(&text.replace("0.5}}", "0.25}}"))
        .unwrap();
    sim.step_frame().unwrap();
    let after = sim.active_controller().unwrap();
    assert_eq!(after.name, "b");
    assert!(after.time > before.time);
}

#[test]
fn the_same_document_moves_the_same_twice() {
    let run = || {
        let mut sim = Simulation::from_graph_json(SWJ).unwrap();
        simulate(&mut sim, 12.0, &[]).unwrap();
        let mut p = Vec::new();
        sim.poses_into(&mut p);
        p
    };
    assert_eq!(run(), run());
}

fn error(text: &str) -> String {
    let file = match graph::load(text) {
        Ok(f) => f,
        Err(e) => return e.to_string(),
    };
    match graph::compile(&file, &CharacterDef::humanoid()) {
        Ok(_) => panic!("compiled"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_bad_sequence_is_an_error_naming_the_place() {
    let ok = two(0.5, 0.5, "");
    let cases = [
        (
            ok.replace(r#""template": "b"}"#, r#""template": "nope"}"#),
            "sequence.controllers[1] (\"b\").template: no template \"nope\"",
        ),
        (
            ok.replace(r#""start": "a""#, r#""start": "z""#),
            "sequence.start: no controller \"z\"",
        ),
        (
            ok.replace(r#""to": "b""#, r#""to": "q""#),
            "sequence.transitions[0].to: no controller \"q\"",
        ),
        (
            ok.replace(r#""from": "a""#, r#""from": "b""#),
            "sequence.transitions[0]: a transition must go to another controller",
        ),
        (
            ok.replace(r#""when": "done""#, r#""when": "c.time""#),
            "sequence.transitions[0].when: \"c.time\" is a scalar output",
        ),
        (
            ok.replace(r#""when": "done""#, r#""when": "nothing""#),
            "sequence.transitions[0].when: no output \"nothing\"",
        ),
        (
            ok.replace(r#""blend": 0.5"#, r#""blend": -1"#),
            "sequence.transitions[0].blend: must be from 0 to 60 s",
        ),
        (
            ok.replace(
                r#"{"name": "b", "template": "b"}"#,
                r#"{"name": "a", "template": "b"}"#,
            ),
            "another controller has this name",
        ),
        (
            ok.replace(
                r#""channels": ["joint/waist/angle/x"]}}],
           "edges": [{"from": "lean.out""#,
                r#""channels": ["joint/nope/angle/x"]}}],
           "edges": [{"from": "lean.out""#,
            ),
            "sequence.controllers[1] (\"b\"): ",
        ),
    ];
    for (text, want) in cases {
        assert_ne!(text, ok, "case did not change the file: {want}");
        let got = error(&text);
        assert!(got.contains(want), "want {want:?} in {got:?}");
    }
}

#[test]
fn too_many_controllers_are_refused_before_they_are_read() {
    let many: Vec<String> = (0..=graph::MAX_CONTROLLERS)
        .map(|i| format!(r#"{{"name": "c{i}", "template": "a"}}"#))
        .collect();
    let text = two(0.5, 0.5, "").replace(
        r#""controllers": [{"name": "a", "template": "a"}, {"name": "b", "template": "b"}]"#,
        &format!(r#""controllers": [{}]"#, many.join(",")),
    );
    let got = error(&text);
    assert!(
        got.contains("sequence.controllers") && got.contains("limit 64"),
        "{got}"
    );
}

#[test]
fn an_input_can_be_the_key_that_switches() {
    // `go` (a top-level input, a key in drive mode or a slider) switches a to b from any
    let text = two(100.0, 0.0, "").replace(
        r#"{"id": "top_clock", "type": "clock"}"#,
        r#"{"id": "top_clock", "type": "clock"}, {"id": "go", "type": "input", "params": {"name": "go", "min": 0, "max": 1, "default": 0}}, {"id": "pressed", "type": "threshold", "params": {"level": 0.5}}"#,
    );
    let text = text.replace(
        r#""edges": [{"from": "top_clock.time", "to": "late.in"}]"#,
        r#""edges": [{"from": "top_clock.time", "to": "late.in"}, {"from": "go.out", "to": "pressed.in"}]"#,
    );
    let text = text.replace(
        r#""when": "done", "blend": 0}"#,
        r#""when": "done", "blend": 0}, {"from": "*", "to": "b", "when": "pressed", "blend": 0}"#,
    );
    let mut sim = Simulation::from_graph_json(&text).unwrap();
    let names: Vec<String> = sim.inputs().iter().map(|i| i.def.name.clone()).collect();
    assert_eq!(names, ["go", "lean"]);
    for _ in 0..30 {
        sim.step_frame().unwrap();
    }
    assert_eq!(sim.active_controller().unwrap().name, "a");
    sim.set_input("go", 1.0).unwrap();
    sim.step_frame().unwrap();
    sim.step_frame().unwrap();
    assert_eq!(sim.active_controller().unwrap().name, "b");
}
