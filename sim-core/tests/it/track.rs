//! Mocap tracking by sampling (`sim_core::track`): a snapshot goes on exactly as the run it
//! was taken from, the graph written adds the very corrections the search tried, the result
//! does not depend on the worker count, a dead end is retried from earlier, and bad clips and
//! options are refused by name.

use std::sync::Arc;

use sim_core::character::CharacterDef;
use sim_core::sim::Simulation;
use sim_core::track::{native, output, TrackOptions, TrackProblem, Tracker};

const CMU: &str = include_str!("../../../public/mocap/cmu-131_01-start-walk-stop.bvh");
const ONE_LEG: &str = include_str!("../fixtures/mocap/one-leg.bvh");

/// The first `frames` frames of a BVH clip.
fn first_frames(bvh: &str, frames: usize) -> String {
    let (head, motion) = bvh.split_once("MOTION").expect("a MOTION section");
    let mut lines = motion.lines().filter(|l| !l.trim().is_empty());
    let _frames_line = lines.next();
    let frame_time = lines.next().expect("Frame Time");
    let rows: Vec<&str> = lines.take(frames).collect();
    format!(
        "{head}MOTION\nFrames: {}\n{frame_time}\n{}\n",
        rows.len(),
        rows.join("\n")
    )
}

fn options(samples: usize, keep: usize) -> TrackOptions {
    TrackOptions {
        samples,
        keep,
        lookahead_s: 0.1,
        ..TrackOptions::default()
    }
}

/// 0.4 s of the CMU clip (48 frames at 120 Hz): four windows.
fn short_problem(samples: usize, keep: usize) -> TrackProblem {
    TrackProblem::new(
        &first_frames(CMU, 48),
        CharacterDef::humanoid(),
        "short",
        options(samples, keep),
    )
    .expect("a biped clip")
}

/// A search of `problem` on one simulation, window after window until it is done.
fn search_to_end(problem: &Arc<TrackProblem>) -> Tracker {
    let mut sim = problem.simulation().unwrap();
    let mut tracker = Tracker::new(problem.clone(), &mut sim);
    while !tracker.done() {
        let costs: Vec<f64> = (0..tracker.samples().len())
            .map(|i| tracker.cost(&mut sim, i))
            .collect();
        tracker.advance(&mut sim, &costs).unwrap();
    }
    tracker
}

fn poses(sim: &Simulation) -> Vec<f32> {
    let mut p = Vec::new();
    sim.poses_into(&mut p);
    p
}

#[test]
fn a_restored_snapshot_goes_on_exactly_as_the_run_it_came_from() {
    let walk = include_str!("../../../graphs/walk.json");
    let mut sim = Simulation::from_graph_json(walk).unwrap();
    for _ in 0..30 {
        sim.step_frame().unwrap();
    }
    let snap = sim.snapshot();
    for _ in 0..60 {
        sim.step_frame().unwrap();
    }
    let straight = poses(&sim);
    sim.restore(&snap);
    for _ in 0..60 {
        sim.step_frame().unwrap();
    }
    assert_eq!(poses(&sim), straight, "bit for bit after 60 frames");
    // and into another simulation of the same model
    let mut other = Simulation::from_graph_json(walk).unwrap();
    other.restore(&snap);
    for _ in 0..60 {
        other.step_frame().unwrap();
    }
    assert_eq!(poses(&other), straight);
}

#[test]
fn the_tracked_graph_adds_the_corrections_the_search_tried() {
    let problem = Arc::new(short_problem(8, 2));
    let tracker = search_to_end(&problem);
    let corrections = tracker.best_corrections();
    assert_eq!(corrections.len(), 1, "one pass");
    assert!(
        corrections[0].iter().flatten().any(|&c| c != 0.0),
        "the search corrected something"
    );
    // the search's way: the corrections added to the targets frame by frame
    let curves = problem.correction_curves(&corrections[0], None);
    let mut searched = problem.simulation().unwrap();
    for _ in 0..problem.frames {
        problem.step_corrected(&mut searched, &curves).unwrap();
    }
    // the file's way: the graph written, compiled and run as `mnet run` runs it
    let text = output::graph_json(&problem, &corrections).unwrap();
    let mut replayed = Simulation::from_graph_json(&text).unwrap();
    for _ in 0..problem.frames {
        replayed.step_frame().unwrap();
    }
    assert_eq!(poses(&replayed), poses(&searched));
    let g: serde_json::Value = serde_json::from_str(&text).unwrap();
    let ids: Vec<&str> = g["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["id"].as_str().unwrap())
        .collect();
    for id in [
        "left_knee_x_correction",
        "left_knee_x_corrected",
        "fb_sagittal",
        "fb_heading_out",
        // the feedback on the tracked motion, zero along it (the replay above is the search's)
        "path_sagittal_d_deviation",
        "path_ankle_left_out",
    ] {
        assert!(ids.contains(&id), "{id} in the tracked graph");
    }
}

#[test]
fn a_dead_end_is_retried_from_earlier_with_twice_the_samples_then_stops_by_name() {
    // 0.8 s of the clip: eight windows.
    let problem = Arc::new(
        TrackProblem::new(
            &first_frames(CMU, 96),
            CharacterDef::humanoid(),
            "dead-end",
            options(8, 2),
        )
        .unwrap(),
    );
    let mut sim = problem.simulation().unwrap();
    let mut tracker = Tracker::new(problem.clone(), &mut sim);
    let real = |tracker: &mut Tracker, sim: &mut Simulation| {
        let costs: Vec<f64> = (0..tracker.samples().len())
            .map(|i| tracker.cost(sim, i))
            .collect();
        tracker.advance(sim, &costs).unwrap()
    };
    for _ in 0..5 {
        real(&mut tracker, &mut sim);
    }
    let first_draws = tracker.samples().to_vec();
    // Every sample of window 6 fails: the search goes back three windows, draws anew with
    // twice the samples, and goes on from there.
    let p = tracker.advance(&mut sim, &[f64::INFINITY; 8]).unwrap();
    assert_eq!((p.window, p.backtracks, p.stopped.clone()), (2, 1, None));
    assert_eq!(tracker.samples().len(), 16);
    for _ in 0..3 {
        real(&mut tracker, &mut sim);
    }
    assert_eq!(tracker.progress().window, 5);
    assert_eq!(
        tracker.samples().len(),
        16,
        "still twice up to the dead end"
    );
    assert_ne!(tracker.samples()[..8], first_draws[..], "fresh draws");
    // The same window failing again goes back twice as far (here to the start, where nothing
    // is left to go back to: a dead end there stops the search, and says so).
    let p = tracker.advance(&mut sim, &[f64::INFINITY; 16]).unwrap();
    assert_eq!((p.window, p.backtracks, p.stopped), (0, 2, None));
    let n = tracker.samples().len();
    let p = tracker.advance(&mut sim, &vec![f64::INFINITY; n]).unwrap();
    assert_eq!(p.backtracks, 2);
    let why = p.stopped.unwrap();
    assert!(
        why.contains("window 1 ") && why.contains("2 of 8 dead ends already retried"),
        "{why}"
    );
    assert!(tracker.done() && tracker.samples().is_empty());
}

#[test]
fn the_result_does_not_depend_on_the_worker_count() {
    let one = native::track(short_problem(8, 2), 1, |_| {}).unwrap();
    let two = native::track(short_problem(8, 2), 2, |_| {}).unwrap();
    assert_eq!(one.graph, two.graph);
    assert_eq!(one.report.replay, two.report.replay);
    assert_eq!(one.report.rollouts, two.report.rollouts);
    let r = &one.report;
    assert_eq!(r.windows, 4);
    assert!((r.replay.clip_seconds - 0.4).abs() < 1e-6);
    // 8 samples and the 2 kept states' replays per window
    assert_eq!(r.rollouts, 4 * (8 + 2));
    assert!(r.replay.mean_root_error_m.is_finite() && r.replay.mean_joint_error_rad > 0.0);
}

#[test]
fn clips_and_options_it_cannot_track_are_refused_by_name() {
    let err = |bvh: &str, o: TrackOptions| {
        TrackProblem::new(bvh, CharacterDef::humanoid(), "x", o)
            .err()
            .expect("refused")
            .to_string()
    };
    let short = first_frames(CMU, 48);
    let e = err(ONE_LEG, TrackOptions::default());
    assert!(e.contains("leg") || e.contains("foot"), "{e}");
    let e = err(
        &short,
        TrackOptions {
            samples: 3,
            ..options(8, 2)
        },
    );
    assert!(e.contains("samples") && e.contains('8'), "{e}");
    let e = err(
        &short,
        TrackOptions {
            keep: 0,
            ..options(8, 2)
        },
    );
    assert!(e.contains("keep"), "{e}");
    let e = err(
        &short,
        TrackOptions {
            window_s: f32::NAN,
            ..options(8, 2)
        },
    );
    assert!(e.contains("window"), "{e}");
    let e = err(
        &short,
        TrackOptions {
            budget: Some(20),
            ..options(8, 2)
        },
    );
    assert!(e.contains("budget") && e.contains("per window"), "{e}");
    for (heights, why) in [
        (vec![0.0, 0.05, 0.1, 0.15, 0.2], "at most 4"),
        (vec![0.05, -0.01], "0 to 0.2 m"),
        (vec![f32::NAN], "0 to 0.2 m"),
        (vec![0.05, 0.05], "twice"),
    ] {
        let e = err(
            &short,
            TrackOptions {
                step_heights: heights,
                ..options(8, 2)
            },
        );
        assert!(e.contains("step heights") && e.contains(why), "{e}");
    }
}

#[test]
fn a_clip_tracked_at_two_step_heights_replays_at_each_as_its_pass_rolled_it_out() {
    // 5.5 s of the clip: it walks from 4.2 s (left, then right at 4.7 s).
    let problem = Arc::new(
        TrackProblem::new(
            &first_frames(CMU, 660),
            CharacterDef::humanoid(),
            "lifted",
            TrackOptions {
                step_heights: vec![0.1, 0.0],
                ..options(8, 2)
            },
        )
        .unwrap(),
    );
    assert_eq!(problem.variants.len(), 2);
    // Only the walk's steps are lifted: not the side steps, shuffles or the lone step out of
    // the turn before it.
    let t = |k: usize| k as f32 / problem.anim_hz;
    let first = |side: usize| (0..problem.frames).find(|&k| problem.lifted_steps[side][k]);
    let (left, right) = (first(0).unwrap(), first(1).unwrap());
    assert!(
        (t(left) - 4.2).abs() < 0.05 && (t(right) - 4.7).abs() < 0.05,
        "lifted from {} (left) and {} s (right)",
        t(left),
        t(right)
    );
    // The edit is in the playback the search follows: the lifted foot rises higher.
    let foot = problem.def.body_index("left_foot").unwrap();
    let peak = |v: usize| {
        let r = &problem.variants[v].reference;
        (0..problem.frames)
            .filter(|&k| problem.lifted_steps[0][k])
            .map(|k| r.at(k)[foot * 7 + 1])
            .fold(f32::MIN, f32::max)
    };
    assert!(
        peak(0) > peak(1) + 0.02,
        "lifted {} against {}",
        peak(0),
        peak(1)
    );
    let same = problem.first_lifted_window().unwrap();
    assert_eq!(
        same,
        (left.min(right) - problem.lookahead_frames) / problem.window_frames
    );
    // One pass per height, with the same seed: they are the same search until the first
    // lifted frame comes into a rollout's look-ahead, so the second pass takes the first's
    // up there (or starts over, where the first stopped before it).
    let mut sim = problem.simulation().unwrap();
    let mut tracker = Tracker::new(problem.clone(), &mut sim);
    let (mut reached, mut second_from) = (0, None);
    while !tracker.done() {
        let costs: Vec<f64> = (0..tracker.samples().len())
            .map(|i| tracker.cost(&mut sim, i))
            .collect();
        let p = tracker.advance(&mut sim, &costs).unwrap();
        match p.pass {
            0 => reached = reached.max(p.window),
            _ => _ = second_from.get_or_insert(p.window),
        }
    }
    assert_eq!(second_from, Some(if reached >= same { same } else { 0 }));
    let p = tracker.progress();
    assert!(
        p.done && (p.pass, p.passes, p.step_height) == (1, 2, Some(0.0)),
        "{p:?}"
    );
    // So few samples may not get through the side step; it goes on a second at least.
    assert!(p.tracked_seconds >= 1.0, "{p:?}");
    let corrections = tracker.best_corrections();
    assert_eq!(corrections.len(), 2);
    assert_eq!(corrections[0][..=same], corrections[1][..=same]);
    let text = output::graph_json(&problem, &corrections).unwrap();
    let g: serde_json::Value = serde_json::from_str(&text).unwrap();
    let input = g["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|n| n["type"] == "input")
        .expect("the step_height input");
    assert_eq!(input["params"]["name"], "step_height");
    assert_eq!(input["params"]["default"], 0.1);
    assert_eq!(
        (
            input["params"]["min"].as_f64(),
            input["params"]["max"].as_f64()
        ),
        (Some(0.0), Some(0.1))
    );
    // Each channel's corrections, lowest height first, blended by the input.
    let node = |id: &str| {
        g["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|n| n["id"] == id)
    };
    for (d, c) in problem.corrected.iter().enumerate() {
        // Lowest first: 0 m is the second pass's, 0.1 m the first's.
        for (k, pass) in [(0, 1), (1, 0)] {
            let samples = node(&format!("{}_correction_{k}", c.node)).expect("per height");
            let values: Vec<f32> = corrections[pass].iter().map(|row| row[d]).collect();
            let written: Vec<f32> = samples["params"]["values"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap() as f32)
                .collect();
            assert_eq!(written, values, "{} at height {k}", c.node);
        }
        let blend = node(&format!("{}_correction_to_1", c.node)).expect("a blend");
        assert_eq!(blend["type"], "mix");
    }
    assert!(node("step_height_weight_1").is_some());
    // The whole clip, lifted step included (past a fall both go on the same way).
    for (v, h) in [(0, 0.1), (1, 0.0)] {
        let curves = problem.correction_curves(&corrections[v], None);
        let mut searched = problem.simulation().unwrap();
        problem.variants[v].start(&mut searched).unwrap();
        let mut replayed = Simulation::from_graph_json(&text).unwrap();
        replayed.set_input("step_height", h).unwrap();
        for _ in 0..problem.frames {
            let a = problem
                .step_corrected(&mut searched, &curves)
                .map_err(|e| e.to_string());
            let b = replayed.step_frame().map_err(|e| e.to_string());
            assert_eq!(a, b, "at {h} m");
        }
        assert_eq!(poses(&replayed), poses(&searched), "at {h} m");
    }
}
