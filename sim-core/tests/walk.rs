//! The paper's section 10 walk (graphs/walk.json) and a variant made only by editing values
//! (graphs/walk-high-steps.json), run in the real rapier world.

use sim_core::cli::run::simulate;
use sim_core::physics::Push;
use sim_core::sim::Simulation;

const WALK: &str = include_str!("../../graphs/walk.json");
const HIGH_STEPS: &str = include_str!("../../graphs/walk-high-steps.json");

fn forward_and_sideways(r: &sim_core::cli::run::RunReport) -> (f32, f32) {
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
}

#[test]
fn survives_200_n_pushes_from_four_sides_at_two_phases() {
    // Pushes of 0.2 s on the torso at two points of the gait cycle (0.53 s), 5 s to recover.
    for at in [5.0, 5.2] {
        for (name, force) in [
            ("front", [0.0, 0.0, -200.0]),
            ("back", [0.0, 0.0, 200.0]),
            ("left", [-200.0, 0.0, 0.0]),
            ("right", [200.0, 0.0, 0.0]),
        ] {
            let mut sim = Simulation::from_graph_json(WALK).unwrap();
            let push = Push {
                body: "torso".into(),
                at,
                force,
                duration: 0.2,
            };
            let r = simulate(&mut sim, at + 5.2, &[push]).unwrap();
            assert!(
                !r.fell,
                "push from the {name} at {at} s: fell at {:?}",
                r.fall_time
            );
        }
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
