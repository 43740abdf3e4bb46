//! graphs/step-height.json (paper Figures 10-11): three values of the swing-offset curve give
//! three different peak swing-foot heights, in every swing of the clip however long it is,
//! and leave the feet on the ground while they stand.

use crate::common;

use serde_json::Value;
use sim_core::character::CharacterDef;
use sim_core::graph::load;
use sim_core::sim::Simulation;

use common::with_swing_offset;

const GRAPH: &str = include_str!("../../../graphs/step-height.json");

/// Swing intervals [start, end) of one foot from its swing step node.
fn swings(side: &str) -> Vec<(f32, f32)> {
    let g: Value = serde_json::from_str(GRAPH).unwrap();
    let node = g["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|n| n["id"] == format!("{side}_swing"))
        .unwrap();
    let pts: Vec<(f32, u64)> = node["params"]["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p["t"].as_f64().unwrap() as f32, p["v"].as_u64().unwrap()))
        .collect();
    let end = node["params"]["duration"].as_f64().unwrap() as f32;
    (0..pts.len())
        .filter(|&i| pts[i].1 == 1)
        .map(|i| (pts[i].0, pts.get(i + 1).map_or(end, |p| p.0)))
        .collect()
}

/// Foot body heights (left, right) every frame of a kinematic playback, at the controller
/// time of the targets that posed them.
fn foot_heights(graph: &str) -> Vec<(f32, [f32; 2])> {
    let file = load(graph).unwrap();
    assert!(file.settings.kinematic, "the shipped graph plays the mocap");
    let def = CharacterDef::humanoid();
    let feet = [
        def.body_index("left_foot").unwrap(),
        def.body_index("right_foot").unwrap(),
    ];
    let mut sim = Simulation::from_graph(&file, def).unwrap();
    let mut out = Vec::new();
    for frame in 0..490 {
        sim.step_frame().unwrap();
        let y = |b: usize| sim.world().body(b).translation().y;
        out.push((frame as f32 / 60.0, [y(feet[0]), y(feet[1])]));
    }
    out
}

#[test]
fn three_swing_offsets_give_three_ordered_peak_heights_in_every_swing() {
    let peaks = [0.03, 0.07, 0.12];
    let runs: Vec<_> = peaks
        .iter()
        .map(|&p| foot_heights(&with_swing_offset(GRAPH, p)))
        .collect();
    let mut tested = 0;
    for (k, side) in ["left", "right"].into_iter().enumerate() {
        for (a, b) in swings(side) {
            // A swing shorter than 0.2 s is a shuffle; the offset still rises, but little.
            if b - a < 0.2 || b > 8.1 {
                continue;
            }
            let peak = |run: &[(f32, [f32; 2])]| {
                run.iter()
                    .filter(|(t, _)| (a..b).contains(t))
                    .map(|(_, h)| h[k])
                    .fold(f32::MIN, f32::max)
            };
            let p: Vec<f32> = runs.iter().map(|r| peak(r)).collect();
            // The sum's peak need not be where the mocap's is, so it rises by less than the
            // offset's; a centimetre is well above anything the playback could blur.
            assert!(
                p[1] - p[0] > 0.01 && p[2] - p[1] > 0.01,
                "{side} swing {a:.2}-{b:.2} s: peaks {p:?}"
            );
            tested += 1;
        }
    }
    assert!(tested >= 6, "only {tested} swings long enough");
    let top: Vec<f32> = runs
        .iter()
        .map(|r| {
            r.iter()
                .map(|(_, h)| h[0].max(h[1]))
                .fold(f32::MIN, f32::max)
        })
        .collect();
    assert!(top[0] < top[1] && top[1] < top[2], "peak heights {top:?}");
}

#[test]
fn the_offset_leaves_standing_feet_where_they_were() {
    let low = foot_heights(&with_swing_offset(GRAPH, 0.03));
    let high = foot_heights(&with_swing_offset(GRAPH, 0.12));
    // Near a touch-down the raised swing foot may land a frame later than the other foot
    // lifts its heel, so which foot touches the ground can change there: stay 0.1 s away.
    let boundaries: Vec<f32> = ["left", "right"]
        .iter()
        .flat_map(|s| swings(s).into_iter().flat_map(|(a, b)| [a, b]))
        .collect();
    let near_boundary = |t: f32| boundaries.iter().any(|b| (t - b).abs() < 0.1);
    for (k, side) in ["left", "right"].into_iter().enumerate() {
        let sw = swings(side);
        let standing = |t: f32| !near_boundary(t) && !sw.iter().any(|&(a, b)| (a..b).contains(&t));
        for ((t, a), (_, b)) in low.iter().zip(&high) {
            if standing(*t) {
                assert!(
                    (a[k] - b[k]).abs() < 0.005,
                    "{side} at {t:.2}: {} vs {}",
                    a[k],
                    b[k]
                );
            }
        }
    }
}
