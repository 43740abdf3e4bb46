//! graphs/walk-mocap-swing.json: the step-height network of Figure 10 on the simulated walk.
//! The mocap's swing height plus the swing offset is the swing foot's reference; three
//! offsets give three ordered peak heights, in simulation, and the walk keeps walking.

use crate::common;

use sim_core::character::CharacterDef;
use sim_core::graph::load;
use sim_core::sim::Simulation;

use common::with_swing_offset;

const GRAPH: &str = include_str!("../../../graphs/walk-mocap-swing.json");

/// The highest point of the swinging foot in every swing after 5 s of a `seconds` run, per
/// foot (left, right), read from the stance output: left stance swings the right foot.
fn swing_peaks(graph: &str, seconds: f32) -> [Vec<f32>; 2] {
    let file = load(graph).unwrap();
    assert!(!file.settings.kinematic, "the walk is simulated");
    let def = CharacterDef::humanoid();
    let feet = [
        def.body_index("left_foot").unwrap(),
        def.body_index("right_foot").unwrap(),
    ];
    let mut sim = Simulation::from_graph(&file, def).unwrap();
    let mut peaks: [Vec<f32>; 2] = [Vec::new(), Vec::new()];
    let mut current: Option<(usize, f32)> = None;
    while sim.time() < seconds {
        sim.step_frame().unwrap();
        assert!(sim.fall_time().is_none(), "fell at {:?}", sim.fall_time());
        if sim.time() < 5.0 {
            continue;
        }
        let swinging = if sim.targets().stance_left { 1 } else { 0 };
        let y = sim.world().body(feet[swinging]).translation().y;
        current = match current {
            Some((foot, best)) if foot == swinging => Some((foot, best.max(y))),
            Some((foot, best)) => {
                peaks[foot].push(best);
                Some((swinging, y))
            }
            None => Some((swinging, y)),
        };
    }
    peaks
}

fn mean(v: &[f32]) -> f32 {
    v.iter().sum::<f32>() / v.len() as f32
}

#[test]
fn three_swing_offsets_give_three_ordered_peak_heights_while_it_walks() {
    let offsets = [0.0, 0.05, 0.1];
    let runs: Vec<[Vec<f32>; 2]> = offsets
        .iter()
        .map(|&o| swing_peaks(&with_swing_offset(GRAPH, o), 20.0))
        .collect();
    for (k, side) in ["left", "right"].into_iter().enumerate() {
        let means: Vec<f32> = runs.iter().map(|r| mean(&r[k])).collect();
        assert!(
            runs.iter().all(|r| r[k].len() >= 25),
            "{side}: too few swings"
        );
        // 5 cm more offset raised the mean peak by about 2.5 cm when this was written.
        assert!(
            means[1] - means[0] > 0.015 && means[2] - means[1] > 0.015,
            "{side} mean peaks {means:?}"
        );
        // Not an average of a few high steps: nine swings in ten clear the lower mean.
        for i in 1..runs.len() {
            let above = runs[i][k].iter().filter(|&&p| p > means[i - 1]).count();
            assert!(
                above * 10 >= runs[i][k].len() * 9,
                "{side}, offset {}: {above} of {} swings above {}",
                offsets[i],
                runs[i][k].len(),
                means[i - 1]
            );
        }
    }
}
