//! The standing character in the real rapier world: holds its pose, survives light pushes,
//! and a blow-up is detected rather than propagated.

use sim_core::physics::Push;
use sim_core::sim::simulate;
use sim_core::sim::Simulation;
use sim_core::Error;

const STAND: &str = include_str!("../../../graphs/stand.json");

fn stand() -> Simulation {
    Simulation::from_graph_json(STAND).expect("stand graph compiles")
}

#[test]
fn stands_30_s_without_sinking_drifting_or_falling() {
    let mut sim = stand();
    let r = simulate(&mut sim, 30.0, &[]).unwrap();
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    assert!(
        (r.pelvis_height_min - r.pelvis_height_start).abs() < 0.05,
        "{r:?}"
    );
    assert!(
        (r.pelvis_height_max - r.pelvis_height_start).abs() < 0.05,
        "{r:?}"
    );
    // The COM settles over the feet and stays: no walking off.
    assert!(r.distance_m < 0.15, "COM travelled {} m", r.distance_m);
    // Not vibrating: the bodies are nearly still at the end.
    let v = sim.sensors().com_velocity;
    let speed = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    assert!(speed < 0.02, "COM speed {speed} m/s after 30 s");
    let feet = &sim.sensors().feet;
    assert!(feet.iter().all(|f| f.in_contact), "both feet on the ground");
    let weight: f32 = feet.iter().map(|f| f.normal_force).sum();
    assert!(
        (weight - 70.0 * 9.81).abs() < 40.0,
        "feet carry the weight: {weight} N"
    );
}

#[test]
fn survives_light_pushes_from_four_sides() {
    for force in [
        [50.0, 0.0, 0.0],
        [-50.0, 0.0, 0.0],
        [0.0, 0.0, 50.0],
        [0.0, 0.0, -50.0],
    ] {
        let mut sim = stand();
        let push = Push {
            body: "torso".into(),
            at: 2.0,
            force,
            duration: 0.2,
        };
        let r = simulate(&mut sim, 8.0, &[push]).unwrap();
        assert!(
            !r.fell,
            "50 N push {force:?} toppled it at {:?}",
            r.fall_time
        );
        // And it recovers: back to rest.
        let v = sim.sensors().com_velocity;
        assert!(
            v.iter().all(|c| c.abs() < 0.05),
            "still moving after push {force:?}: {v:?}"
        );
    }
}

#[test]
fn balances_60_s_and_survives_100_n_pushes_from_eight_directions() {
    let mut sim = stand();
    let r = simulate(&mut sim, 60.0, &[]).unwrap();
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    assert!(
        r.distance_m < 0.15,
        "COM travelled {} m in 60 s",
        r.distance_m
    );
    for k in 0..8 {
        let a = k as f32 * std::f32::consts::FRAC_PI_4;
        let force = [100.0 * a.sin(), 0.0, 100.0 * a.cos()];
        let mut sim = stand();
        let push = Push {
            body: "torso".into(),
            at: 2.5,
            force,
            duration: 0.2,
        };
        let r = simulate(&mut sim, 8.0, &[push]).unwrap();
        assert!(
            !r.fell,
            "100 N push {force:?} toppled it at {:?}",
            r.fall_time
        );
    }
}

#[test]
fn a_hard_shove_is_a_fall_with_a_time() {
    let mut sim = stand();
    let push = Push {
        body: "torso".into(),
        at: 1.0,
        force: [0.0, 0.0, 600.0],
        duration: 0.3,
    };
    let r = simulate(&mut sim, 5.0, &[push]).unwrap();
    assert!(r.fell);
    let t = r.fall_time.unwrap();
    assert!(t > 1.0 && t < 5.0, "fall time {t}");
}

#[test]
fn blow_up_is_detected_and_not_propagated() {
    let mut sim = stand();
    sim.push(Push {
        body: "left_lower_arm".into(),
        at: 0.0,
        force: [1e12, 0.0, 0.0],
        duration: 1.0,
    })
    .unwrap();
    let mut err = None;
    for _ in 0..60 {
        if let Err(e) = sim.step_frame() {
            err = Some(e);
            break;
        }
    }
    match err {
        Some(Error::BlowUp(msg)) => assert!(msg.contains("body \""), "{msg}"),
        other => panic!("expected a blow-up, got {other:?}"),
    }
    // Further steps report the same error and do not advance.
    let steps = sim.steps();
    assert!(matches!(sim.step_frame(), Err(Error::BlowUp(_))));
    assert_eq!(sim.steps(), steps);
    // Reset recovers a working simulation.
    sim.reset();
    sim.step_frame().unwrap();
    assert!(sim.sensors().com.iter().all(|c| c.is_finite()));
}

#[test]
fn pushing_an_unknown_body_names_it() {
    let mut sim = stand();
    let e = sim
        .push(Push {
            body: "tail".into(),
            at: 0.0,
            force: [1.0, 0.0, 0.0],
            duration: 0.1,
        })
        .unwrap_err();
    assert!(e.to_string().contains("body \"tail\""), "{e}");
}

#[test]
fn same_graph_same_motion() {
    let run = || {
        let mut sim = stand();
        sim.push(Push {
            body: "torso".into(),
            at: 0.5,
            force: [40.0, 0.0, 30.0],
            duration: 0.2,
        })
        .unwrap();
        for _ in 0..120 {
            sim.step_frame().unwrap();
        }
        let mut poses = Vec::new();
        sim.poses_into(&mut poses);
        poses
    };
    assert_eq!(run(), run(), "two runs of the same graph differ");
}

#[test]
fn root_position_goal_crouches_on_planted_feet() {
    let mut g: serde_json::Value = serde_json::from_str(STAND).unwrap();
    g["nodes"].as_array_mut().unwrap().extend([
        serde_json::json!({"id": "crouch", "type": "constant_vec3", "params": {"value": [0.0, -0.1, 0.0]}}),
        serde_json::json!({"id": "crouch_out", "type": "output", "params": {"channels": ["root/position"]}}),
    ]);
    g["edges"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!({"from": "crouch.out", "to": "crouch_out.in"}));
    let mut sim = Simulation::from_graph_json(&g.to_string()).unwrap();
    let r = simulate(&mut sim, 5.0, &[]).unwrap();
    assert!(!r.fell);
    let drop = r.pelvis_height_start - r.pelvis_height_end;
    assert!(
        (drop - 0.1).abs() < 0.04,
        "pelvis dropped {drop} m for a 0.1 m root goal"
    );
}
