//! The jump graphs (paper section 9 and Figure 9) in the real rapier world: both
//! feet leave the ground, the character travels at least 0.5 m forward, lands, and is
//! statically balanced within 5 s of landing with no bad contact. The two graphs are one
//! network with different trajectory values.

use sim_core::sim::motion::STATIC_SPEED;
use sim_core::sim::Simulation;
use sim_core::sim::{simulate, RunReport};

const JUMP: &str = include_str!("../../../graphs/jump.json");
const JUMP_FAR: &str = include_str!("../../../graphs/jump-far.json");

/// Run a jump graph until 5 s after the latest landing the jumps have (about 1.5 s).
fn jump(text: &str) -> RunReport {
    let mut sim = Simulation::from_graph_json(text).expect("jump graph compiles");
    simulate(&mut sim, 6.6, &[]).expect("no blow-up")
}

fn check(name: &str, r: &RunReport) {
    assert!(!r.fell, "{name}: fell at {:?}", r.fall_time);
    let r = &r.motion;
    assert_eq!(r.bad_contact_time_s, None, "{name}: bad contact");
    // Both feet off the ground for a real flight, not a frame's bounce.
    assert!(
        r.flight_time_s >= 0.15,
        "{name}: flight {} s",
        r.flight_time_s
    );
    let landing = r.landing_time_s.expect("it lands");
    assert!(
        r.jump_distance_m >= 0.5,
        "{name}: jumped {} m",
        r.jump_distance_m
    );
    assert!(r.balanced_at_end, "{name}: not balanced at the end: {r:?}");
    let since = r.balanced_since_s.expect("balanced");
    assert!(
        since <= landing + 5.0,
        "{name}: balanced {since} s, landed {landing} s"
    );
    assert!(
        r.com_speed_end < STATIC_SPEED && r.support_margin_end_m > 0.0,
        "{r:?}"
    );
}

#[test]
fn jump_takes_off_travels_and_lands_balanced() {
    check("jump", &jump(JUMP));
}

#[test]
fn far_jump_takes_off_travels_and_lands_balanced() {
    check("jump-far", &jump(JUMP_FAR));
}

#[test]
fn the_jump_scaled_by_body_scale_jumps_on_the_child_and_the_tall_character() {
    for name in ["child", "tall"] {
        let mut g: serde_json::Value = serde_json::from_str(JUMP).unwrap();
        g["character"] = name.into();
        check(&format!("jump on {name}"), &jump(&g.to_string()));
    }
}

#[test]
fn two_jumps_from_one_network() {
    let (a, b): (serde_json::Value, serde_json::Value) = (
        serde_json::from_str(JUMP).unwrap(),
        serde_json::from_str(JUMP_FAR).unwrap(),
    );
    // Same nodes (ids and types) and the same wires: only parameter values differ.
    let shape = |g: &serde_json::Value| {
        let nodes: Vec<(String, String)> = g["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| (n["id"].to_string(), n["type"].to_string()))
            .collect();
        (nodes, g["edges"].clone())
    };
    assert_eq!(shape(&a), shape(&b));
    let channels = |g: &serde_json::Value| -> Vec<String> {
        g["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|n| n["type"] == "output")
            .map(|n| n["params"]["channels"].to_string())
            .collect()
    };
    assert_eq!(channels(&a), channels(&b));
    let (ra, rb) = (jump(JUMP), jump(JUMP_FAR));
    assert!(
        rb.motion.jump_distance_m > ra.motion.jump_distance_m + 0.15,
        "jump {} m, far jump {} m",
        ra.motion.jump_distance_m,
        rb.motion.jump_distance_m
    );
}
