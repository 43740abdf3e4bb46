//! The paper's section 10 walk (graphs/walk.json) and a variant made only by editing values
//! (graphs/walk-high-steps.json), run in the real rapier world.

use sim_core::graph;
use sim_core::robustness::{push_test, PushTestConfig};
use sim_core::sim::simulate;
use sim_core::sim::Simulation;

const WALK: &str = include_str!("../../../graphs/walk.json");
const HIGH_STEPS: &str = include_str!("../../../graphs/walk-high-steps.json");

fn forward_and_sideways(r: &sim_core::sim::RunReport) -> (f32, f32) {
    (r.com_end[2] - r.com_start[2], r.com_end[0] - r.com_start[0])
}

#[test]
fn walks_forward_60_s_at_least_0_8_m_per_s() {
    let mut sim = Simulation::from_graph_json(WALK).unwrap();
    let r = simulate(&mut sim, 60.0, &[]).unwrap();
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    let (forward, sideways) = forward_and_sideways(&r);
    assert!(r.distance_m >= 48.0, "{} m in 60 s", r.distance_m);
    // Straight ahead: the heading goal keeps it on its line.
    assert!(
        forward >= 48.0 && sideways.abs() < 3.0,
        "{forward} m forward, {sideways} m sideways"
    );
    // its steps, as the run reports them: feet about 0.55 m apart across the heading
    let width = r.motion.step_width_m.unwrap();
    let length = r.motion.step_length_m.unwrap();
    assert!(r.motion.steps >= 100, "{} steps", r.motion.steps);
    assert!((0.45..0.65).contains(&width), "step width {width} m");
    assert!((0.1..0.5).contains(&length), "step length {length} m");
}

#[test]
fn standing_takes_no_steps() {
    let mut sim = Simulation::from_graph_json(include_str!("../../../graphs/stand.json")).unwrap();
    let r = simulate(&mut sim, 5.0, &[]).unwrap();
    assert_eq!((r.motion.steps, r.motion.step_width_m), (0, None));
}

#[test]
fn survives_200_n_pushes_from_four_sides_at_eight_phases() {
    // The harness itself (`mnet push-test --directions 4 --phases 8 --warmup 5 --max 200
    // --step 200`): 0.2 s torso pushes in the heading frame at 8 points of the gait cycle
    // after 5 s of walking, 5 s to recover; one level, 200 N, so every trial is at 200 N.
    let file = graph::load(WALK).unwrap();
    let cfg = PushTestConfig {
        directions: 4,
        phases: 8,
        warmup: 5.0,
        max_force: 200.0,
        step: 200.0,
        ..PushTestConfig::default()
    };
    let r = push_test(&file, &cfg).unwrap();
    assert_eq!(r.cycle.from_node.as_deref(), Some("stance_state"));
    for d in &r.directions {
        assert!(
            d.limit_n == 200.0,
            "pushed to the {}: fell at the phases {:?} (starts {:?} s)",
            d.name,
            d.failed_phases,
            r.push_times_s
        );
    }
}

#[test]
fn the_slower_higher_stepping_variant_still_walks() {
    let mut sim = Simulation::from_graph_json(HIGH_STEPS).unwrap();
    let r = simulate(&mut sim, 60.0, &[]).unwrap();
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    let (forward, _) = forward_and_sideways(&r);
    assert!(forward > 30.0, "{forward} m in 60 s");
}
