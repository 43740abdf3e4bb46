//! Worlds in the real rapier world: every shipped world loads, the character stands on a
//! box and on a heightfield, a box's friction holds (or does not hold) the feet, a heel over
//! a step edge is a foot contact, the terrain sensors read the slope, and bad worlds are
//! refused naming their place (in a graph, in a `--world` file, by name).

use std::path::Path;
use std::process::Command;

use serde_json::{json, Value};
use sim_core::physics::Push;
use sim_core::sim::{simulate, Simulation};
use sim_core::world::{self, shipped, shipped_names, WorldDef};

const STAND: &str = include_str!("../../../graphs/stand.json");
const WALK: &str = include_str!("../../../graphs/walk.json");

/// `graph` with `"world": world`.
fn in_world(graph: &str, world: Value) -> String {
    let mut g: Value = serde_json::from_str(graph).unwrap();
    g["world"] = world;
    g.to_string()
}

/// A world of these boxes on the ground.
fn boxes(boxes: Value) -> Value {
    json!({"format": "mnet-world/1", "name": "test", "boxes": boxes})
}

fn stand_on(world: Value) -> Simulation {
    Simulation::from_graph_json(&in_world(STAND, world)).expect("the graph and its world load")
}

fn body_position(sim: &Simulation, name: &str) -> [f32; 3] {
    let i = sim.character().body_index(name).unwrap();
    sim.world().body(i).translation().into()
}

#[test]
fn every_shipped_world_loads_and_the_list_is_the_folder() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../worlds");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter_map(|f| f.strip_suffix(".json").map(str::to_string))
        .collect();
    files.sort();
    let mut names: Vec<String> = shipped_names().iter().map(|n| n.to_string()).collect();
    names.sort();
    assert_eq!(files, names, "worlds/*.json and world::SHIPPED");
    for name in shipped_names() {
        let w = shipped(name).unwrap();
        assert_eq!(w.name, name);
        // Named by the graph, it runs: the character starts on it and simulates a second.
        let mut sim = Simulation::from_graph_json(&in_world(STAND, json!(name))).unwrap();
        for _ in 0..60 {
            sim.step_frame().unwrap();
        }
        assert_eq!(sim.model().world(), &w);
    }
}

#[test]
fn the_character_stands_on_a_box() {
    let mut sim = stand_on(boxes(
        json!([{"size": [2, 0.3, 2], "position": [0, 0.15, 0]}]),
    ));
    let r = simulate(&mut sim, 3.0, &[]).unwrap();
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    let s = sim.sensors();
    assert!(s.feet.iter().all(|f| f.in_contact), "both feet on the box");
    let weight: f32 = s.feet.iter().map(|f| f.normal_force).sum();
    assert!(
        (weight - 70.0 * 9.81).abs() < 40.0,
        "the box carries the weight: {weight} N"
    );
    for f in &s.feet {
        // Where the sole touches: its contact points sink a few mm into the box, as rapier's
        // contacts do.
        assert!((f.ground_height - 0.3).abs() < 0.006, "{f:?}");
        assert!(
            (f.position[1] - 0.325).abs() < 0.01,
            "the foot is on top: {f:?}"
        );
    }
    // Heights are above the terrain: the pelvis stands as high over the box as over the plane.
    assert!((s.ground_height - 0.3).abs() < 1e-5);
    let flat = simulate(&mut Simulation::from_graph_json(STAND).unwrap(), 3.0, &[]).unwrap();
    assert!(
        (r.pelvis_height_end - flat.pelvis_height_end).abs() < 0.01,
        "{r:?}"
    );
}

#[test]
fn the_character_stands_on_a_heightfield() {
    // A 4 x 4 m field 0.2 m above its position, with a gentle bump in the middle row.
    let heights: Vec<Vec<f32>> = (0..5)
        .map(|i| {
            (0..5)
                .map(|j| if i == 2 && j == 2 { 0.22 } else { 0.2 })
                .collect()
        })
        .collect();
    let w = json!({"format": "mnet-world/1", "heightfields": [
        {"size": [4, 4], "position": [0, 0, 0], "heights": heights}]});
    let mut sim = stand_on(w);
    let r = simulate(&mut sim, 3.0, &[]).unwrap();
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    let s = sim.sensors();
    assert!(s.feet.iter().all(|f| f.in_contact), "{:?}", s.feet);
    assert!(s
        .feet
        .iter()
        .all(|f| f.ground_height > 0.2 && f.ground_height < 0.22));
    assert!(
        s.feet.iter().all(|f| f.position[1] > 0.22),
        "on the field, not in it"
    );
}

/// How far the left foot slides sideways under a steady 25 N pull on the pelvis, standing
/// on a box of this friction.
fn slide(friction: f32) -> f32 {
    let mut sim = stand_on(boxes(
        json!([{"size": [2, 0.3, 2], "position": [0, 0.15, 0], "friction": friction}]),
    ));
    let x0 = body_position(&sim, "left_foot")[0];
    let push = Push {
        body: "pelvis".into(),
        at: 1.0,
        force: [25.0, 0.0, 0.0],
        duration: 2.0,
    };
    let r = simulate(&mut sim, 4.0, &[push]).unwrap();
    assert!(!r.fell, "friction {friction}: fell at {:?}", r.fall_time);
    assert!(
        sim.sensors()
            .feet
            .iter()
            .all(|f| f.friction == friction.min(0.9)),
        "the contact's friction is the box's (the lower of the two): {:?}",
        sim.sensors().feet
    );
    body_position(&sim, "left_foot")[0] - x0
}

#[test]
fn a_box_s_friction_holds_the_feet_or_lets_them_slide() {
    let (grippy, icy) = (slide(0.9), slide(0.02));
    assert!(
        grippy.abs() < 0.03,
        "on friction 0.9 the foot slid {grippy} m"
    );
    assert!(icy > 0.05, "on friction 0.02 the foot slid only {icy} m");
}

#[test]
fn a_heel_over_a_step_edge_is_a_foot_contact() {
    // The box's edge is at z = 0: the heels (the feet reach from z = -0.07 to 0.17) hang over.
    let mut sim = stand_on(boxes(
        json!([{"size": [2, 0.1, 2], "position": [0, 0.05, 1]}]),
    ));
    let r = simulate(&mut sim, 5.0, &[]).unwrap();
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    assert_eq!(r.motion.bad_contact_time_s, None);
    let feet = &sim.sensors().feet;
    assert!(feet.iter().all(|f| f.in_contact), "{feet:?}");
    assert!(
        feet.iter().all(|f| f.center_of_pressure[2] > 0.0),
        "pressing on the box: {feet:?}"
    );
}

#[test]
fn a_foot_on_two_boxes_is_carried_by_both() {
    // Two boxes meet under the middle of the feet (z = 0.05).
    let w = boxes(json!([
        {"size": [2, 0.1, 1], "position": [0, 0.05, -0.45]},
        {"size": [2, 0.1, 1], "position": [0, 0.05, 0.55]}]));
    let mut sim = stand_on(w);
    let r = simulate(&mut sim, 3.0, &[]).unwrap();
    assert!(!r.fell && r.motion.bad_contact_time_s.is_none(), "{r:?}");
    let weight: f32 = sim.sensors().feet.iter().map(|f| f.normal_force).sum();
    assert!((weight - 70.0 * 9.81).abs() < 40.0, "{weight} N");
}

#[test]
fn a_body_other_than_a_foot_on_a_box_is_a_fall() {
    // A low wall in front of the shins: walking into it, the legs touch a box.
    let w = boxes(json!([{"size": [3, 0.4, 0.2], "position": [0, 0.2, 1.0]}]));
    let mut sim = Simulation::from_graph_json(&in_world(WALK, w)).unwrap();
    let r = simulate(&mut sim, 4.0, &[]).unwrap();
    assert!(r.fell, "{r:?}");
    assert!(r.motion.bad_contact_time_s.is_some(), "{r:?}");
}

#[test]
fn the_terrain_sensors_read_the_slope_and_the_ground_ahead() {
    // Standing on a 5 degree ramp (rising along +z) that spans the origin.
    let a = 5f32.to_radians();
    let w = boxes(json!([{"size": [3, 0.2, 4], "position": [0, 0.3, 0], "rotation": [-a, 0, 0]}]));
    let mut sim = stand_on(w);
    for _ in 0..30 {
        sim.step_frame().unwrap();
    }
    let s = sim.sensors().clone();
    let along = libm::atan2f(-s.ground_normal[2], s.ground_normal[1]);
    assert!((along - a).abs() < 0.01, "slope {along} rad, want {a}");
    assert!(
        s.ahead_height > s.feet[0].ground_height.min(s.feet[1].ground_height),
        "{s:?}"
    );
    // The same through the graph's nodes.
    let mut g: Value = serde_json::from_str(&in_world(STAND, w_of(&sim))).unwrap();
    g["nodes"].as_array_mut().unwrap().extend([
        json!({"id": "slope", "type": "ground_slope"}),
        json!({"id": "ahead", "type": "ground_ahead"}),
        json!({"id": "under", "type": "ground_under_foot", "params": {"foot": "right_foot"}}),
    ]);
    let mut sim = Simulation::from_graph_json(&g.to_string()).unwrap();
    for _ in 0..31 {
        sim.step_frame().unwrap();
    }
    let (plan, state) = sim.plan().unwrap();
    let value = |node: &str, port: &str| {
        let v = plan.output_values(state);
        let v = v.iter().find(|v| v.node == node && v.port == port).unwrap();
        match v.value {
            sim_core::graph::PortValue::Scalar(x) => x,
            ref other => panic!("{other:?}"),
        }
    };
    assert!((value("slope", "along") - a).abs() < 0.01);
    assert!(value("slope", "across").abs() < 0.01);
    let (h, rise) = (value("under", "height"), value("under", "rise"));
    // Read in the same frame: rise is the height above the ground under the pelvis.
    assert!(
        h > 0.3 && rise == h - value("slope", "height"),
        "{h} {rise}"
    );
    assert!(value("ahead", "height") > h);
}

#[test]
fn a_foot_on_a_step_edge_reads_the_tread_it_stands_on() {
    // A 15 cm platform ending 2 cm behind the feet's centres (z = 0.05): the heels stand on
    // it, the toes over the ground below. A ray under the centre would read the ground.
    let w = boxes(json!([{"size": [3, 0.15, 2], "position": [0, 0.075, -0.97]}]));
    let mut sim = stand_on(w);
    for _ in 0..30 {
        sim.step_frame().unwrap();
    }
    let s = sim.sensors();
    for f in &s.feet {
        assert!(f.in_contact, "{s:?}");
        assert!(
            (f.ground_height - 0.15).abs() < 0.01,
            "a foot standing on the platform reads {} m",
            f.ground_height
        );
    }
}

/// The world of a simulation as the graph would embed it.
fn w_of(sim: &Simulation) -> Value {
    serde_json::from_str(&sim.model().world().to_json()).unwrap()
}

#[test]
fn an_empty_world_moves_exactly_as_no_world() {
    let walk = |text: &str| {
        let mut sim = Simulation::from_graph_json(text).unwrap();
        for _ in 0..300 {
            sim.step_frame().unwrap();
        }
        let mut poses = Vec::new();
        sim.poses_into(&mut poses);
        poses
    };
    let empty = in_world(WALK, json!({"format": "mnet-world/1"}));
    assert_eq!(walk(WALK), walk(&empty), "bit for bit");
}

#[test]
fn another_world_in_a_hot_swap_restarts() {
    let mut sim = Simulation::from_graph_json(STAND).unwrap();
    for _ in 0..30 {
        sim.step_frame().unwrap();
    }
    sim.load_graph_json(&in_world(STAND, json!("ice"))).unwrap();
    assert_eq!(sim.frames(), 0, "a new world starts at time 0");
    assert_eq!(sim.model().world().ground_friction, 0.2);
}

#[test]
fn bad_worlds_are_refused_naming_their_place() {
    let err = |world: Value| {
        Simulation::from_graph_json(&in_world(STAND, world))
            .err()
            .expect("refused")
            .to_string()
    };
    let e = err(boxes(json!([
        {"size": [1, 1, 1], "position": [0, 0, 0]},
        {"size": [1, 1, -1], "position": [0, 0, 0]}])));
    assert!(
        e.contains("world.boxes[1].size[2]: must be a size in metres from 0.001 to 1000, found -1"),
        "{e}"
    );
    let e = err(json!("stairs-sideways"));
    assert!(
        e.contains(
            "world: no shipped world \"stairs-sideways\"; the shipped worlds are slope-up-5"
        ),
        "{e}"
    );
    let e = err(json!(3));
    assert!(
        e.contains("world: expected the name of a shipped world or a world object"),
        "{e}"
    );
    let e = err(
        json!({"format": "mnet-world/1", "boxes": [{"size": [1, 1, 1], "position": [0, 0, 0], "mass": 2}]}),
    );
    assert!(e.contains("world.boxes[0].mass: unknown field"), "{e}");
    // A world file: the places have no prefix.
    let e = world::load(r#"{"format": "mnet-world/1", "ground_friction": -0.1}"#).unwrap_err();
    assert!(
        e.to_string()
            .contains("ground_friction: must be a friction coefficient from 0 to 10"),
        "{e}"
    );
    assert_eq!(
        WorldDef::flat(),
        world::load(r#"{"format": "mnet-world/1", "name": "flat"}"#).unwrap()
    );
}

/// `mnet args`: exit code and stdout as JSON.
fn mnet(args: &[&str]) -> (i32, Value) {
    let out = Command::new(env!("CARGO_BIN_EXE_mnet"))
        .args(args)
        .output()
        .unwrap();
    let v = serde_json::from_slice(&out.stdout).unwrap_or(Value::Null);
    (out.status.code().unwrap(), v)
}

#[test]
fn mnet_world_replaces_the_graph_s_world() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let walk = format!("{root}/graphs/walk.json");
    let run = |extra: &[&str]| {
        let mut args = vec!["run", walk.as_str(), "--seconds", "2", "--json"];
        args.extend(extra);
        mnet(&args)
    };
    let (code, flat) = run(&[]);
    assert_eq!(code, 0);
    let platform = format!("{root}/worlds/stairs-down-10cm.json");
    let (code, down) = run(&["--world", &platform]);
    assert_eq!(code, 0, "{down}");
    // It starts on the platform 0.8 m up.
    let y = |v: &Value| v["com_start"][1].as_f64().unwrap();
    assert!((y(&down) - y(&flat) - 0.8).abs() < 1e-3, "{down}");
    // A bad world file: the error names the file and the place.
    let dir = std::env::temp_dir().join(format!("mnet-world-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(
        &bad,
        r#"{"format": "mnet-world/1", "boxes": [{"size": [1, 1, 1], "position": [0, "up", 0]}]}"#,
    )
    .unwrap();
    let bad = bad.to_string_lossy().into_owned();
    for cmd in [
        vec!["run", walk.as_str(), "--world", &bad, "--json"],
        vec!["push-test", walk.as_str(), "--world", &bad, "--json"],
        vec!["bench", walk.as_str(), "--world", &bad, "--json"],
        vec!["crowd", walk.as_str(), "--world", &bad, "--json"],
    ] {
        let (code, v) = mnet(&cmd);
        assert_eq!(code, 1, "{cmd:?}: {v}");
        assert_eq!(v["file"], json!(bad), "{v}");
        let e = v["error"].as_str().unwrap();
        assert!(
            e.contains("boxes[0].position[1]: must be a coordinate in metres, found a string"),
            "{e}"
        );
    }
}
