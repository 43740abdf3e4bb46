//! The paper's section 9 walk search: from a graph that steps in place, the
//! sampler finds a controller that walks 5 m in 10 s, and the shipped archive interpolates
//! walks of 5 m to 10 m in 10 s. Real rollouts in the real physics.

use sim_core::sampler::{run, run_interpolated, Archive, Problem, Rng, Search};

const GRAPH: &str = include_str!("../../../graphs/step-in-place.json");
const ARCHIVE: &str = include_str!("../../../graphs/step-in-place.archive.json");

#[test]
fn the_rest_values_step_in_place() {
    let problem = Problem::from_json(GRAPH).unwrap();
    let o = sim_core::sampler::rollout(&problem, &problem.rest());
    assert!(!o.fell && o.success, "{o:?}");
    let distance = o.descriptors[0];
    assert!(
        distance.abs() < 1.0,
        "stepping in place moved {distance} m in 10 s"
    );
}

#[test]
fn round_one_finds_a_five_metre_walk_from_stepping_in_place() {
    let problem = Problem::from_json(GRAPH).unwrap();
    let mut search = Search::new(problem.clone(), 1, None, None).unwrap();
    // 64 rollouts: the seed-1 run (docs/sampler.md) had its first success after 48
    run(&mut search, 64, 2, |_| {});
    let best = search
        .archive()
        .samples
        .iter()
        .map(|s| s.descriptors[0])
        .fold(f64::NAN, f64::max);
    assert!(best >= 5.0 - 0.25, "furthest success {best} m");
}

#[test]
fn the_shipped_archive_walks_five_and_ten_metres_and_the_distances_between() {
    let problem = Problem::from_json(GRAPH).unwrap();
    let archive = Archive::from_json(ARCHIVE).unwrap();
    assert_eq!(problem.objectives[0].name, "distance");
    let walk = |want: f64| {
        let r = run_interpolated(&problem, &archive, &[want]).unwrap();
        assert!(
            !r.outcome.fell && r.outcome.success,
            "asked {want} m: {:?}",
            r.outcome
        );
        (want, r.outcome.descriptors[0], r.met)
    };
    // the paper's two objectives: at least 5 m, then 10 m, in 10 s
    let five = walk(5.0);
    assert!(five.1 >= 5.0, "{five:?}");
    let ten = walk(10.0);
    assert!(ten.2, "{ten:?}");
    // and 20 requests drawn in between, as for the jump: at least 80 % within 0.25 m
    let mut rng = Rng::new(11);
    let results: Vec<_> = (0..20).map(|_| walk(rng.uniform(5.0, 10.0))).collect();
    let met = results.iter().filter(|r| r.2).count();
    eprintln!("{met} of 20 walks within 0.25 m: {results:?}");
    assert!(met >= 16, "{met} of 20 met: {results:?}");
}
