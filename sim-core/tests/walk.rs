//! The paper's section 10 walk (graphs/walk.json) and a variant made only by editing values
//! (graphs/walk-high-steps.json), run in the real rapier world.

use rayon::prelude::*;
use sim_core::cli::run::simulate;
use sim_core::graph;
use sim_core::robustness::{run_trial, PushTestConfig, Trial};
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
fn survives_200_n_pushes_from_four_sides_at_eight_phases() {
    // The harness's trial (`mnet push-test`): a 0.2 s torso push in the heading frame, 5 s to
    // recover, at 8 points of the gait cycle after 5 s of walking, from the front, left, back
    // and right.
    let file = graph::load(WALK).unwrap();
    let cfg = PushTestConfig::default();
    let period = graph::stance_period(&file).unwrap().seconds;
    let trials: Vec<(&str, Trial)> = (0..8)
        .flat_map(|k| {
            let at = 5.0 + k as f32 / 8.0 * period;
            [
                ("front", 0.0),
                ("left", 90.0),
                ("back", 180.0),
                ("right", 270.0),
            ]
            .map(|(name, deg): (&str, f32)| {
                let trial = Trial {
                    angle: deg.to_radians(),
                    at,
                    force: 200.0,
                };
                (name, trial)
            })
        })
        .collect();
    let fell: Vec<String> = trials
        .par_iter()
        .filter_map(|(name, trial)| {
            let o = run_trial(&file, &cfg, *trial).unwrap();
            (!o.survived).then(|| format!("{name} at {:.3} s fell at {:?}", trial.at, o.fall_time))
        })
        .collect();
    assert!(fell.is_empty(), "pushes that toppled it: {fell:?}");
}

#[test]
fn the_slower_higher_stepping_variant_still_walks() {
    let mut sim = Simulation::from_graph_json(HIGH_STEPS).unwrap();
    let r = simulate(&mut sim, 60.0, &[]).unwrap();
    assert!(!r.fell, "fell at {:?}", r.fall_time);
    let (forward, _) = forward_and_sideways(&r);
    assert!(forward > 30.0, "{forward} m in 60 s");
}
