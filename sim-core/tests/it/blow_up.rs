//! Non-finite values stop the run with an error that names the place, instead of rapier's
//! quarantine silently freezing a body while the run reports success.

use serde_json::json;
use sim_core::physics::Push;
use sim_core::sim::Simulation;
use sim_core::Error;

const STAND: &str = include_str!("../../../graphs/stand.json");

/// The stand graph plus the controller time times `a` multiplied by itself `times` times,
/// driving `channel` (which the stand leaves alone): 0 at time 0, then overflowing (constants
/// are limited to 1e6, but 1e6^7 overflows an f32).
fn stand_with_power(a: f64, times: usize, channel: &str) -> String {
    let mut g: serde_json::Value = serde_json::from_str(STAND).unwrap();
    let nodes = g["nodes"].as_array_mut().unwrap();
    nodes.push(json!({"id": "a", "type": "constant", "params": {"value": a}}));
    nodes.push(json!({"id": "clock", "type": "clock", "params": {"period": 100.0}}));
    nodes.push(json!({"id": "product", "type": "multiply"}));
    nodes.push(json!({"id": "bad_out", "type": "output", "params": {"channels": [channel]}}));
    let edges = g["edges"].as_array_mut().unwrap();
    edges.push(json!({"from": "clock.time", "to": "product.in"}));
    for _ in 0..times {
        edges.push(json!({"from": "a.out", "to": "product.in"}));
    }
    edges.push(json!({"from": "product.out", "to": "bad_out.in"}));
    g.to_string()
}

fn run_until_error(sim: &mut Simulation, frames: usize) -> Option<Error> {
    (0..frames).find_map(|_| sim.step_frame().err())
}

#[test]
fn an_overflowing_multiply_is_a_blow_up_naming_the_channel() {
    // An infinite swing gain.
    let mut sim = Simulation::from_graph_json(&stand_with_power(1e6, 7, "gain/swing_kp")).unwrap();
    let e = run_until_error(&mut sim, 5).expect("an infinite gain must stop the run");
    let msg = e.to_string();
    assert!(matches!(e, Error::BlowUp(_)), "{msg}");
    assert!(msg.contains("gain/swing_kp"), "names the channel: {msg}");
    // It stays stopped, and reset starts over (the same graph fails again the same way).
    assert_eq!(sim.step_frame().unwrap_err().to_string(), msg);
    sim.reset();
    assert!(sim.blown_up().is_none());
    assert_eq!(run_until_error(&mut sim, 5).unwrap().to_string(), msg);
}

#[test]
fn a_nan_ratio_and_a_nan_joint_target_name_their_channels() {
    for channel in [
        "stance_swing_ratio",
        "joint/left_shoulder/angle/x",
        "effector/left_hand/position/y",
    ] {
        // 1e6^7 * 0 = inf * 0 = NaN
        let mut g: serde_json::Value =
            serde_json::from_str(&stand_with_power(1e6, 7, channel)).unwrap();
        let nodes = g["nodes"].as_array_mut().unwrap();
        nodes.push(json!({"id": "zero", "type": "constant", "params": {"value": 0.0}}));
        nodes.push(json!({"id": "nan", "type": "multiply"}));
        let edges = g["edges"].as_array_mut().unwrap();
        edges.retain(|e| e["to"] != "bad_out.in");
        edges.push(json!({"from": "product.out", "to": "nan.in"}));
        edges.push(json!({"from": "zero.out", "to": "nan.in"}));
        edges.push(json!({"from": "nan.out", "to": "bad_out.in"}));
        let mut sim = Simulation::from_graph_json(&g.to_string()).unwrap();
        let e = run_until_error(&mut sim, 5).expect("NaN must stop the run");
        assert!(e.to_string().contains(channel), "{channel}: {e}");
        // The same NaN at time 0 already: the graph is refused when it opens.
        let constant = g
            .to_string()
            .replace("\"from\":\"clock.time\"", "\"from\":\"a.out\"");
        let e = Simulation::from_graph_json(&constant)
            .err()
            .expect("refused at time 0");
        assert!(e.to_string().contains(channel), "{channel}: {e}");
    }
}

#[test]
fn a_huge_push_is_reported_not_absorbed() {
    for force in [1e38f32, 1e12, 1e8] {
        let mut sim = Simulation::from_graph_json(STAND).unwrap();
        sim.push(Push {
            body: "torso".into(),
            at: 0.1,
            force: [force, 0.0, 0.0],
            duration: 0.2,
        })
        .unwrap();
        let e = run_until_error(&mut sim, 60).unwrap_or_else(|| panic!("{force} N went unnoticed"));
        assert!(matches!(e, Error::BlowUp(_)), "{force} N: {e}");
        assert!(e.to_string().contains('"'), "names a body: {e}");
        assert!(e.to_string().len() < 400, "no 300-digit numbers: {e}");
    }
}

#[test]
fn a_non_finite_push_is_refused_with_its_place() {
    let mut sim = Simulation::from_graph_json(STAND).unwrap();
    let e = sim
        .push(Push {
            body: "torso".into(),
            at: 0.0,
            force: [f32::NAN, 0.0, 0.0],
            duration: 0.2,
        })
        .unwrap_err();
    assert!(e.to_string().contains("push on \"torso\""), "{e}");
}

#[test]
fn kinematic_playback_checks_its_targets_too() {
    let mut g: serde_json::Value =
        serde_json::from_str(&stand_with_power(1e6, 7, "joint/left_shoulder/angle/x")).unwrap();
    g["settings"]["kinematic"] = json!(true);
    let mut sim = Simulation::from_graph_json(&g.to_string()).unwrap();
    let e = run_until_error(&mut sim, 5).expect("kinematic NaN poses must stop the run");
    assert!(e.to_string().contains("joint/left_shoulder/angle/x"), "{e}");
    let mut poses = Vec::new();
    sim.poses_into(&mut poses);
    assert!(
        poses.iter().all(|v| v.is_finite()),
        "no NaN pose was written"
    );
}
