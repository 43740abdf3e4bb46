//! The sampler on the real simulation: the crouch fixture's pelvis height follows a sampled
//! root goal, so the search must cover the height range and the interpolated controller
//! must crouch to a requested height it was never sampled at.

use sim_core::cli::dispatch;
use sim_core::sampler::{self, merge, Archive, Problem, Search};

const FIXTURE: &str = include_str!("../fixtures/crouch-sampling.json");

fn problem(seconds: Option<f64>) -> Problem {
    let mut p = Problem::from_json(FIXTURE).unwrap_or_else(|e| panic!("{e}"));
    if let Some(s) = seconds {
        p.seconds = s;
    }
    p
}

fn sample(
    p: Problem,
    seed: u64,
    shard: Option<(u32, u32)>,
    budget: u64,
    workers: usize,
) -> Archive {
    let mut s = Search::new(p, seed, shard, None).unwrap();
    sampler::run(&mut s, budget, workers, |_| {});
    s.into_archive()
}

#[test]
fn same_seed_same_archive_whatever_the_workers() {
    let one = sample(problem(Some(0.5)), 4, None, 16, 1);
    let two = sample(problem(Some(0.5)), 4, None, 16, 2);
    assert_eq!(one.stats.tried, 16);
    assert!(!one.samples.is_empty(), "no success in 16 short crouches");
    assert_eq!(one, two, "1 and 2 workers gave different archives");
}

#[test]
fn covers_the_height_range_and_interpolates_new_heights() {
    let p = problem(None);
    let mut s = Search::new(p.clone(), 2, None, None).unwrap();
    let summary = sampler::run(&mut s, 300, 2, |_| {});
    assert!(summary.covered, "{summary:?}");
    let archive = s.into_archive();
    assert!(archive.samples.iter().any(|x| x.round == 2));
    for want in [0.815, 0.842, 0.877] {
        assert!(archive
            .samples
            .iter()
            .all(|x| (x.descriptors[0] - want).abs() > 1e-4));
        let r = sampler::run_interpolated(&p, &archive, &[want]).unwrap();
        let got = r.outcome.descriptors[0];
        assert!(
            r.met && (got - want).abs() <= 0.01,
            "asked {want} m, the interpolated crouch gave {got} m ({r:?})"
        );
    }
}

#[test]
fn shards_merge_in_any_order_and_archives_check_their_world() {
    let a = sample(problem(Some(0.5)), 7, Some((0, 2)), 8, 1);
    let b = sample(problem(Some(0.5)), 7, Some((1, 2)), 8, 1);
    assert_ne!(a.samples, b.samples);
    let ab = merge(vec![a.clone(), b.clone()]).unwrap();
    assert_eq!(ab, merge(vec![b.clone(), a.clone()]).unwrap());
    assert_eq!(ab.samples.len(), a.samples.len() + b.samples.len());
    assert_eq!(ab.stats.tried, 16);
    assert_eq!(ab.shard, None);
    // A different rollout length is a different environment.
    let e = merge(vec![a.clone(), sample(problem(Some(0.6)), 7, None, 1, 1)]).unwrap_err();
    assert!(e.to_string().contains("environment"), "{e}");
    // Another solver, another start pose: the archive does not fit.
    let mut g: serde_json::Value = serde_json::from_str(FIXTURE).unwrap();
    g["sampling"]["rollout"]["seconds"] = serde_json::json!(0.5);
    g["settings"]["solver_iterations"] = serde_json::json!(2);
    let e = a
        .check_fits(&Problem::from_json(&g.to_string()).unwrap())
        .unwrap_err();
    assert!(e.to_string().contains("environment"), "{e}");
    g["settings"]["solver_iterations"] = serde_json::json!(4);
    g["nodes"][0]["params"]["value"] = serde_json::json!(0.3);
    let e = a
        .check_fits(&Problem::from_json(&g.to_string()).unwrap())
        .unwrap_err();
    assert!(e.to_string().contains("initial_state"), "{e}");
    assert!(a.check_fits(&problem(Some(0.5))).is_ok());
}

fn args(s: &[&str]) -> Vec<String> {
    s.iter().map(|x| x.to_string()).collect()
}

#[test]
fn cli_sample_interpolate_and_merge() {
    let dir = std::env::temp_dir().join(format!("mnet-sampler-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let graph = dir.join("crouch.json");
    let mut g: serde_json::Value = serde_json::from_str(FIXTURE).unwrap();
    g["sampling"]["rollout"]["seconds"] = serde_json::json!(0.5);
    std::fs::write(&graph, g.to_string()).unwrap();
    let (graph, out0, out1, merged) = (
        graph.to_str().unwrap().to_string(),
        dir.join("a0.json").to_str().unwrap().to_string(),
        dir.join("a1.json").to_str().unwrap().to_string(),
        dir.join("m.json").to_str().unwrap().to_string(),
    );
    for (i, out) in [&out0, &out1].iter().enumerate() {
        let shard = format!("{i}/2");
        let (code, v) = dispatch(&args(&[
            "sample",
            &graph,
            "--seed",
            "3",
            "--workers",
            "2",
            "--budget",
            "8",
            "--shard",
            &shard,
            "--out",
            out,
            "--quiet",
            "--json",
        ]));
        assert_eq!(code, 0, "{v}");
        assert_eq!(v["tried"], 8);
        assert!(v["rollouts_per_second"].as_f64().unwrap() > 0.0);
        assert_eq!(v["shard"], shard);
    }
    let (code, v) = dispatch(&args(&[
        "merge-archives",
        &out0,
        &out1,
        "--out",
        &merged,
        "--json",
    ]));
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["tried"], 16);
    let (code, v) = dispatch(&args(&[
        "interpolate",
        &graph,
        "--archive",
        &merged,
        "--objective",
        "height=0.89",
        "--json",
    ]));
    assert_eq!(code, 0, "{v}");
    assert!(v["descriptors"]["height"].as_f64().is_some(), "{v}");
    assert_eq!(v["objective"]["height"], 0.89);
    // Bad input: a clear message and no panic.
    let (code, v) = dispatch(&args(&[
        "interpolate",
        &graph,
        "--archive",
        &merged,
        "--objective",
        "depth=1",
    ]));
    assert_eq!(code, 1);
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .contains("no objective \"depth\"; the objectives are height"),
        "{v}"
    );
    let (code, v) = dispatch(&args(&["interpolate", &graph, "--archive", &merged]));
    assert_eq!(code, 1);
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .contains("give a value for height"),
        "{v}"
    );
    let (code, v) = dispatch(&args(&["sample", &graph, "--shard", "2/2", "--out", &out0]));
    assert_eq!(code, 2);
    assert!(v["error"].as_str().unwrap().contains("0 <= i < n"), "{v}");
    let (code, _) = dispatch(&args(&[
        "interpolate",
        &graph,
        "--archive",
        &graph,
        "--objective",
        "height=1",
    ]));
    assert_eq!(code, 1, "a graph is not an archive");
    std::fs::remove_dir_all(&dir).ok();
}
