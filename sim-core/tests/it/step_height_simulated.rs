//! graphs/step-height-simulated.json: the CMU clip tracked in simulation with the paper's
//! step-height edit at 0, 0.05 and 0.10 m (`mnet track --step-heights 0,0.05,0.1`).
//! Simulated at each of them it follows the whole clip without a fall, and every step it
//! lifts peaks higher at 5 cm than at 0 and higher again at 10 cm (Figure 10, simulated;
//! the last lifted step rises only 3 mm from 0 to 5 cm, docs/mocap.md).

use sim_core::character::CharacterDef;
use sim_core::track::report::replay_step_heights;
use sim_core::track::{TrackOptions, TrackProblem};

const GRAPH: &str = include_str!("../../../graphs/step-height-simulated.json");
const CMU: &str = include_str!("../../../public/mocap/cmu-131_01-start-walk-stop.bvh");

#[test]
fn lifted_steps_rise_in_the_order_of_the_step_heights_in_simulation_without_a_fall() {
    let problem = TrackProblem::new(
        CMU,
        CharacterDef::humanoid(),
        "step height",
        TrackOptions {
            step_heights: vec![0.0, 0.05, 0.1],
            ..TrackOptions::default()
        },
    )
    .unwrap();
    let replays = replay_step_heights(&problem, GRAPH).unwrap();
    assert_eq!(replays.len(), 3);
    for r in &replays {
        assert!(
            !r.fell && r.tracked_seconds == problem.clip_seconds,
            "{} m: tracked {} s of {}",
            r.step_height_m,
            r.tracked_seconds,
            problem.clip_seconds
        );
        assert!(
            r.mean_root_error_m < 0.15,
            "{} m: pelvis {} m from the clip's",
            r.step_height_m,
            r.mean_root_error_m
        );
    }
    // Every lifted step (the three walking swings) peaks in the order of the heights, and
    // at 10 cm 1 cm or more above its peak as captured.
    let lifted = |r: &sim_core::track::report::StepHeightReplay| -> Vec<(String, f32, f32)> {
        r.swing_peaks
            .iter()
            .map(|p| (p.foot.clone(), p.from_s, p.peak_m))
            .collect()
    };
    let [low, mid, high] = [0, 1, 2].map(|i| lifted(&replays[i]));
    assert_eq!(low.len(), 3, "{low:?}");
    for ((l, m), h) in low.iter().zip(&mid).zip(&high) {
        assert_eq!((&l.0, l.1), (&h.0, h.1));
        assert!(
            l.2 < m.2 && m.2 < h.2 && h.2 > l.2 + 0.01,
            "the {} swing at {} s: {} / {} / {} m",
            l.0,
            l.1,
            l.2,
            m.2,
            h.2
        );
    }
}
