//! graphs/walk-terrain.json: the walk reading the terrain sensors, one graph for every
//! shipped world. On each world it crosses (every one but the beam: the slopes, the stairs
//! up and down, the rubble and the ice) it gets across (the COM a metre past the feature's end, `crossAt` in
//! scripts/build-worlds.mjs, as scripts/measure-worlds.mjs counts it) without a fall; on the
//! flat ground every terrain reading is 0 and it moves as walk.json does, so walk.json's push
//! limits (tests/it/walk.rs: 200 N from four sides) are its own.

use serde_json::Value;
use sim_core::sim::Simulation;

const TERRAIN: &str = include_str!("../../../graphs/walk-terrain.json");
const WALK: &str = include_str!("../../../graphs/walk.json");

/// `graph` in the shipped world `name`.
fn in_world(graph: &str, name: &str) -> Simulation {
    let mut g: Value = serde_json::from_str(graph).unwrap();
    g["world"] = Value::String(name.into());
    Simulation::from_graph_json(&g.to_string()).expect("the graph and its world load")
}

/// Runs until the COM's z passes `cross_at` (m) or `seconds` have gone, then `after` s more
/// (walking on past the feature): the time it crossed, if it did without a fall.
fn crosses(world: &str, cross_at: f32, seconds: f32, after: f32) -> Result<f32, String> {
    let mut sim = in_world(TERRAIN, world);
    let mut crossed = None;
    while sim.time() < crossed.map_or(seconds, |t| t + after) {
        sim.step_frame().unwrap();
        if let Some(t) = sim.fall_time() {
            return Err(format!(
                "{world}: fell at {t} s (crossed at {crossed:?} s), COM at {:?}",
                sim.sensors().com
            ));
        }
        if crossed.is_none() && sim.sensors().com[2] >= cross_at {
            crossed = Some(sim.time());
        }
    }
    crossed.ok_or_else(|| {
        format!(
            "{world}: COM at z = {} m after {seconds} s, short of {cross_at} m",
            sim.sensors().com[2]
        )
    })
}

/// The worlds it crosses and where they count as crossed (scripts/build-worlds.mjs).
const CROSSED: &[(&str, f32)] = &[
    ("slope-up-5", 7.5),
    ("slope-down-5", 7.5),
    ("slope-up-10", 7.5),
    ("slope-down-10", 7.5),
    ("stairs-up-10cm", 4.6),
    ("stairs-down-10cm", 4.6),
    ("stairs-up-15cm", 4.6),
    ("stairs-down-15cm", 4.6),
    ("rubble", 8.5),
    ("ice", 8.5),
];

#[test]
fn it_crosses_every_world_but_the_beam_without_a_fall() {
    let failed: Vec<String> = CROSSED
        .iter()
        .filter_map(|&(world, at)| crosses(world, at, 15.0, 3.0).err())
        .collect();
    assert!(failed.is_empty(), "{failed:#?}");
}

#[test]
fn on_the_flat_ground_it_moves_exactly_as_the_walk() {
    let mut a = Simulation::from_graph_json(TERRAIN).unwrap();
    let mut b = Simulation::from_graph_json(WALK).unwrap();
    let (mut pa, mut pb) = (Vec::new(), Vec::new());
    while a.time() < 6.0 {
        a.step_frame().unwrap();
        b.step_frame().unwrap();
    }
    a.poses_into(&mut pa);
    b.poses_into(&mut pb);
    assert_eq!(pa, pb, "poses after 6 s on the flat ground");
}
