//! Kinematic playback (graph setting `kinematic`): the pose follows the targets exactly, the
//! character stays on the ground, the stance foot stays put, and it is deterministic.

use sim_core::sim::Simulation;

/// Knees bend on a 1 s cycle, hips and ankles by half as much the other way (feet flat);
/// with `root_y`, a root position goal.
fn graph(kinematic: bool, root_y: Option<f32>) -> String {
    let root = root_y.map_or(String::new(), |y| {
        format!(
            r#",{{"id": "ry", "type": "constant", "params": {{"value": {y}}}}},
               {{"id": "rp", "type": "compose"}},
               {{"id": "ro", "type": "output", "params": {{"channels": ["root/position"]}}}}"#
        )
    });
    let root_edges = if root_y.is_some() {
        r#",{"from": "ry.out", "to": "rp.y"}, {"from": "rp.out", "to": "ro.in"}"#
    } else {
        ""
    };
    format!(
        r#"{{"format": "mnet-graph/1", "name": "k", "settings": {{"kinematic": {kinematic}}},
        "nodes": [
          {{"id": "bend", "type": "spline", "params": {{"duration": 1, "mode": "loop",
             "points": [{{"t": 0, "v": 0.1}}, {{"t": 0.5, "v": 0.9}}, {{"t": 1, "v": 0.1}}]}}}},
          {{"id": "half", "type": "gain", "params": {{"gain": -0.5}}}},
          {{"id": "knees", "type": "output", "params": {{"channels": ["joint/left_knee/angle/x", "joint/right_knee/angle/x"]}}}},
          {{"id": "hips", "type": "output", "params": {{"channels": ["joint/left_hip/angle/x", "joint/right_hip/angle/x", "joint/left_ankle/angle/x", "joint/right_ankle/angle/x"]}}}}
          {root}
        ],
        "edges": [{{"from": "bend.out", "to": "knees.in"}}, {{"from": "bend.out", "to": "half.in"}},
                  {{"from": "half.out", "to": "hips.in"}} {root_edges}]}}"#
    )
}

fn run(text: &str, frames: usize) -> (Simulation, Vec<Vec<f32>>) {
    let mut sim = Simulation::from_graph_json(text).unwrap();
    let mut poses = Vec::new();
    for _ in 0..frames {
        sim.step_frame().unwrap();
        let mut p = Vec::new();
        sim.poses_into(&mut p);
        poses.push(p);
    }
    (sim, poses)
}

#[test]
fn the_pose_follows_the_targets_on_the_ground() {
    let (sim, poses) = run(&graph(true, None), 60);
    let def = sim.character().clone();
    let (pelvis, lf) = (
        def.body_index("pelvis").unwrap(),
        def.body_index("left_foot").unwrap(),
    );
    // Frame 29 evaluates t = 29/60 s, near the deepest bend (0.9 rad at 0.5 s).
    let deep = &poses[29];
    let straight = &poses[0];
    // Legs 0.85 m long, each link 0.45 rad off vertical: about 8 cm lower.
    let drop = straight[pelvis * 7 + 1] - deep[pelvis * 7 + 1];
    assert!((0.07..0.1).contains(&drop), "the pelvis sinks {drop} m");
    // The knee angle is exactly the target: the shin's rotation relative to the thigh.
    let q = |p: &Vec<f32>, b: usize| {
        sim_core::math::Quat::from_xyzw(p[b * 7 + 3], p[b * 7 + 4], p[b * 7 + 5], p[b * 7 + 6])
    };
    let thigh = def.body_index("left_upper_leg").unwrap();
    let shin = def.body_index("left_lower_leg").unwrap();
    let rel = q(deep, thigh).inverse() * q(deep, shin);
    let point = sim_core::anim::ControlPoint::auto;
    let want = sim_core::anim::HermiteSpline::new(
        1.0,
        sim_core::anim::LoopMode::Loop,
        &[point(0.0, 0.1), point(0.5, 0.9), point(1.0, 0.1)],
    )
    .unwrap()
    .at_time(29.0 / 60.0);
    assert!(
        (2.0 * rel.x.asin() - want).abs() < 1e-3,
        "knee {} vs {want}",
        2.0 * rel.x.asin()
    );
    // Feet flat on the ground and in contact, the stance foot where it started.
    for p in &poses {
        assert!(
            (p[lf * 7 + 1] - 0.025).abs() < 2e-3,
            "foot height {}",
            p[lf * 7 + 1]
        );
        assert!((p[lf * 7] - straight[lf * 7]).abs() < 1e-4);
        assert!((p[lf * 7 + 2] - straight[lf * 7 + 2]).abs() < 1e-4);
    }
    assert!(sim.sensors().feet.iter().all(|f| f.in_contact));
    assert!(sim.fall_time().is_none());
}

#[test]
fn kinematic_playback_is_deterministic_and_differs_from_simulation() {
    let text = graph(true, None);
    let (_, a) = run(&text, 90);
    let (_, b) = run(&text, 90);
    assert_eq!(a, b);
    let (_, sim) = run(&graph(false, None), 90);
    assert_ne!(a, sim, "the setting switches dynamics off");
}

#[test]
fn the_root_goal_sets_the_pelvis_height() {
    let (s0, _) = run(&graph(true, Some(0.0)), 1);
    let (s1, _) = run(&graph(true, Some(-0.1)), 1);
    let h0 = s0.sensors().root_height;
    let h1 = s1.sensors().root_height;
    // As in the simulation, the planted legs are solved by IK from the root goal.
    assert!((h0 - h1 - 0.1).abs() < 0.01, "{h0} vs {h1}");
    assert!(s1.sensors().feet.iter().all(|f| f.in_contact));
}

#[test]
fn the_root_turns_by_the_goal_from_its_heading_as_the_torso_servo_reads_it() {
    // Walk-steer's way to face a heading: the root goal's y is the turn still to make.
    let text = r#"{"format": "mnet-graph/1", "name": "k", "settings": {"kinematic": true},
        "nodes": [{"id": "want", "type": "constant", "params": {"value": 1.0}},
                  {"id": "root", "type": "root_state"},
                  {"id": "turn", "type": "angle_difference"},
                  {"id": "o", "type": "output", "params": {"channels": ["root/rotation/y"]}}],
        "edges": [{"from": "want.out", "to": "turn.a"}, {"from": "root.heading", "to": "turn.b"},
                  {"from": "turn.out", "to": "o.in"}]}"#;
    let mut sim = Simulation::from_graph_json(text).unwrap();
    let mut headings = Vec::new();
    for _ in 0..20 {
        sim.step_frame().unwrap();
        headings.push(sim.sensors().heading);
    }
    // Read as a heading about the start instead, it would settle halfway (0.5 rad).
    for (f, h) in headings.iter().enumerate().filter(|(f, _)| *f >= 2) {
        assert!((h - 1.0).abs() < 1e-3, "frame {f}: heading {h}");
    }
}

#[test]
fn playback_from_the_start_keeps_a_start_pose_tilted_about_two_axes_as_it_is() {
    // Tilted forward and sideways at once, the pelvis reads a heading of a few milliradians;
    // a playback taking over at the start must not turn by it (a tracking search's reference
    // is recorded this way).
    let text = r#"{"format": "mnet-graph/1", "name": "k", "settings": {"start_at_root_rotation": true},
        "nodes": [{"id": "x", "type": "constant", "params": {"value": 0.3}},
                  {"id": "z", "type": "constant", "params": {"value": 0.2}},
                  {"id": "tilt", "type": "compose"},
                  {"id": "o", "type": "output", "params": {"channels": ["root/rotation"]}}],
        "edges": [{"from": "x.out", "to": "tilt.x"}, {"from": "z.out", "to": "tilt.z"},
                  {"from": "tilt.out", "to": "o.in"}]}"#;
    let mut sim = Simulation::from_graph_json(text).unwrap();
    let start = *sim.world().body(sim.root_index()).rotation();
    sim.set_kinematic(true);
    for _ in 0..10 {
        sim.step_frame().unwrap();
    }
    let now = *sim.world().body(sim.root_index()).rotation();
    let turned = start.angle_between(now);
    assert!(turned < 1e-4, "turned {turned} rad");
}
