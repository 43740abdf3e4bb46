//! The root position virtual force (gain/root_kp, gain/root_kd) in the real rapier world:
//! with soft joints the PD pose alone cannot hold a crouch, the root force can; and the
//! motion summary of `mnet run` tells standing from flying.

use serde_json::json;
use sim_core::sim::Simulation;
use sim_core::sim::{simulate, RunReport};

const STAND: &str = include_str!("../../../graphs/stand.json");

/// The standing graph with joints at `stiffness`, a root goal 0.12 m lower and the root force
/// at `kp` (kd = kp / 5).
fn soft_crouch(stiffness: f32, kp: f32) -> RunReport {
    let mut g: serde_json::Value = serde_json::from_str(STAND).unwrap();
    let nodes = g["nodes"].as_array_mut().unwrap();
    let mut edges = Vec::new();
    for (id, node, channel) in [
        (
            "crouch",
            json!({"type": "constant_vec3", "params": {"value": [0.0, -0.12, 0.0]}}),
            "root/position",
        ),
        (
            "soft",
            json!({"type": "constant", "params": {"value": stiffness}}),
            "stiffness",
        ),
        (
            "rkp",
            json!({"type": "constant", "params": {"value": kp}}),
            "gain/root_kp",
        ),
        (
            "rkd",
            json!({"type": "constant", "params": {"value": kp / 5.0}}),
            "gain/root_kd",
        ),
    ] {
        let mut n = node;
        n["id"] = json!(id);
        nodes.push(n);
        nodes.push(
            json!({"id": format!("{id}_out"), "type": "output", "params": {"channels": [channel]}}),
        );
        edges.push(json!({"from": format!("{id}.out"), "to": format!("{id}_out.in")}));
    }
    g["edges"].as_array_mut().unwrap().extend(edges);
    let mut sim = Simulation::from_graph_json(&g.to_string()).unwrap();
    simulate(&mut sim, 4.0, &[]).unwrap()
}

/// On soft legs the crouch held by the root force is on a knife edge: whether a given
/// stiffness and gain holds for 4 s changes with the last bit of the arithmetic (measured over
/// this grid: 9 of 18 hold, scattered). So the claim is a count over a grid, not one setting.
#[test]
fn soft_legs_hold_a_crouch_only_with_the_root_force() {
    let without = soft_crouch(0.25, 0.0);
    assert!(
        without.fell,
        "soft PD alone should sag to the ground: {without:?}"
    );
    let mut held = Vec::new();
    for stiffness in [0.2, 0.25, 0.3] {
        for kp in [60.0, 80.0, 100.0, 120.0, 150.0, 200.0] {
            let with = soft_crouch(stiffness, kp);
            if with.fell {
                continue;
            }
            let drop = with.pelvis_height_start - with.pelvis_height_end;
            assert!(
                (drop - 0.12).abs() < 0.07,
                "stiffness {stiffness}, kp {kp}: pelvis dropped {drop} m for a 0.12 m goal"
            );
            held.push((stiffness, kp));
        }
    }
    assert!(
        held.len() >= 6,
        "the root force held only {held:?} of 18 settings"
    );
}

#[test]
fn the_root_force_leaves_a_stiff_crouch_as_it_was() {
    // With stiff joints the PD pose already holds the crouch; the force must not upset it.
    let (pd, both) = (soft_crouch(1.0, 0.0), soft_crouch(1.0, 100.0));
    assert!(!pd.fell && !both.fell);
    let d = |r: &RunReport| r.pelvis_height_start - r.pelvis_height_end;
    assert!(
        (d(&pd) - d(&both)).abs() < 0.03,
        "{} vs {}",
        d(&pd),
        d(&both)
    );
}

#[test]
fn standing_is_no_flight_and_ends_balanced() {
    let mut sim = Simulation::from_graph_json(STAND).unwrap();
    let r = simulate(&mut sim, 3.0, &[]).unwrap().motion;
    assert_eq!(r.flight_time_s, 0.0);
    assert_eq!((r.takeoff_time_s, r.landing_time_s), (None, None));
    assert!(
        r.jump_distance_m.abs() < 0.02 && r.jump_height_m < 0.02,
        "{r:?}"
    );
    assert_eq!(r.bad_contact_time_s, None);
    assert!(r.balanced_at_end && r.support_margin_end_m > 0.02, "{r:?}");
}
