//! CMA-ES as the sampler's second strategy: the state machine with made-up outcomes (order
//! of reports, generations, what it minimizes) and a short real run on the crouch graph.

use sim_core::sampler::{
    self, cmaes_cost, Candidate, CmaesOptions, Outcome, Problem, Search, Strategy,
};

const CROUCH: &str = include_str!("../../../graphs/crouch.json");

fn crouch() -> Problem {
    Problem::from_json(CROUCH).unwrap_or_else(|e| panic!("{e}"))
}

fn cmaes(options: CmaesOptions) -> Strategy {
    Strategy::Cmaes(options)
}

/// A smooth stand-in for the crouch: height = 0.95 + offset, deeper is cheaper.
fn fake(c: &Candidate) -> Outcome {
    Outcome {
        seconds: 1.5,
        steps: 1800,
        fell: false,
        success: true,
        cost: 100.0 + 100.0 * c.params[0],
        descriptors: vec![0.95 + c.params[0], 100.0],
        error: None,
    }
}

fn outcome(fell: bool, success: bool, height: f64, cost: f64) -> Outcome {
    Outcome {
        seconds: if fell { 0.5 } else { 1.5 },
        fell,
        success,
        cost,
        descriptors: vec![height, cost],
        ..fake(&Candidate {
            index: 0,
            params: vec![0.0],
            round: 1,
            level: 0.0,
            epoch: 0,
        })
    }
}

#[test]
fn one_batch_is_one_generation_and_report_order_within_it_does_not_matter() {
    let drive = |reverse: bool| {
        let mut s =
            Search::with_strategy(crouch(), 5, None, None, &cmaes(Default::default())).unwrap();
        assert_eq!(s.strategy(), "cmaes");
        // One dimension: lambda = 4 + floor(3 ln 1) = 4.
        assert_eq!(s.batch_size(), 4);
        let mut drawn = Vec::new();
        for _ in 0..10 {
            let mut batch = s.next_batch(s.batch_size());
            drawn.extend(batch.clone());
            if reverse {
                batch.reverse();
            }
            for c in &batch {
                s.report(c, &fake(c));
            }
        }
        (drawn, s.into_archive())
    };
    let (a, archive_a) = drive(false);
    let (b, _) = drive(true);
    assert_eq!(a, b, "the draws do not depend on the order of reports");
    assert!(a.iter().all(|c| c.round == 1));
    assert_eq!(archive_a.stats.tried, 40);
    // The same seed again gives the same candidates, another seed others.
    let (again, _) = drive(false);
    assert_eq!(a, again);
    let mut other =
        Search::with_strategy(crouch(), 6, None, None, &cmaes(Default::default())).unwrap();
    assert_ne!(other.next_batch(4)[0].params, a[0].params);
}

#[test]
fn it_converges_within_the_tolerance_of_the_requested_value() {
    let options = CmaesOptions {
        target: Some(vec![0.84]),
        ..Default::default()
    };
    let mut s = Search::with_strategy(crouch(), 1, None, None, &cmaes(options)).unwrap();
    for _ in 0..30 {
        let batch = s.next_batch(s.batch_size());
        for c in &batch {
            s.report(c, &fake(c));
        }
    }
    let p = s.progress();
    assert_eq!(p.target, Some(vec![0.84]));
    assert_eq!(p.strategy, "cmaes");
    // In one dimension it converges (and restarts from the rest values) within 30
    // generations; most rollouts land within the 0.01 m tolerance of the request.
    assert!(p.restarts >= Some(1), "{p:?}");
    let met = s
        .archive()
        .samples
        .iter()
        .filter(|x| (x.descriptors[0] - 0.84).abs() <= 0.01)
        .count();
    assert!(met >= 60, "{met} of 120 met 0.84 m");
    // Every success went into the archive, as random sampling's do.
    assert_eq!(s.archive().samples.len() as u64, p.successes);
    assert!(p.successes >= 60, "{} successes", p.successes);
}

#[test]
fn candidates_drawn_past_a_generation_only_fill_the_archive() {
    let mut s = Search::with_strategy(crouch(), 2, None, None, &cmaes(Default::default())).unwrap();
    let first = s.next_batch(4);
    let extra = s.next_batch(3); // the generation is still out
    for c in extra.iter().chain(&first) {
        s.report(c, &fake(c));
    }
    // A duplicate report and a stranger of another generation change nothing.
    s.report(&first[0], &fake(&first[0]));
    let mut t = Search::with_strategy(crouch(), 2, None, None, &cmaes(Default::default())).unwrap();
    let first_t = t.next_batch(4);
    let _ = t.next_batch(3);
    for c in &first_t {
        t.report(c, &fake(c));
    }
    assert_eq!(s.next_batch(4), t.next_batch(4));
    assert_eq!(s.archive().stats.tried, 8);
}

#[test]
fn the_cost_ranks_met_then_successes_then_standing_then_falls_then_errors() {
    let p = crouch();
    let t = [0.85];
    let met_cheap = cmaes_cost(&p, &t, &outcome(false, true, 0.855, 150.0));
    let met_dear = cmaes_cost(&p, &t, &outcome(false, true, 0.85, 300.0));
    let near = cmaes_cost(&p, &t, &outcome(false, true, 0.87, 100.0));
    let far = cmaes_cost(&p, &t, &outcome(false, true, 0.89, 100.0));
    let unbalanced = cmaes_cost(&p, &t, &outcome(false, false, 0.85, 100.0));
    let fell_late = cmaes_cost(
        &p,
        &t,
        &Outcome {
            seconds: 1.2,
            ..outcome(true, false, 0.5, 100.0)
        },
    );
    let fell_early = cmaes_cost(&p, &t, &outcome(true, false, 0.5, 100.0));
    let error = cmaes_cost(
        &p,
        &t,
        &Outcome {
            error: Some("blew up".into()),
            cost: f64::NAN,
            ..outcome(false, false, f64::NAN, 0.0)
        },
    );
    let ranked = [
        met_cheap, met_dear, near, far, unbalanced, fell_late, fell_early, error,
    ];
    assert!(
        ranked.windows(2).all(|w| w[0] < w[1]),
        "not in order: {ranked:?}"
    );
}

#[test]
fn bad_settings_are_errors_that_name_them() {
    let err = Strategy::parse("annealing", Default::default()).unwrap_err();
    assert!(
        err.to_string().contains("unknown strategy \"annealing\""),
        "{err}"
    );
    let err = Strategy::parse(
        "random",
        CmaesOptions {
            popsize: Some(8),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(err.to_string().contains("cmaes strategy only"), "{err}");
    let bad = |o: CmaesOptions| {
        Search::with_strategy(crouch(), 1, None, None, &cmaes(o))
            .err()
            .expect("an error")
            .to_string()
    };
    let e = bad(CmaesOptions {
        target: Some(vec![1.2]),
        ..Default::default()
    });
    assert!(
        e.contains("target height") && e.contains("[0.8, 0.9]"),
        "{e}"
    );
    let e = bad(CmaesOptions {
        sigma: Some(-1.0),
        ..Default::default()
    });
    assert!(e.starts_with("sigma"), "{e}");
    let e = bad(CmaesOptions {
        popsize: Some(1),
        ..Default::default()
    });
    assert!(e.starts_with("popsize"), "{e}");
}

/// Real rollouts: 3 generations of 4 crouches, with 1 and with 2 workers.
#[test]
fn real_crouch_run_is_deterministic_for_a_seed_and_finds_successes() {
    let run = |workers: usize| {
        let mut s =
            Search::with_strategy(crouch(), 3, None, None, &cmaes(Default::default())).unwrap();
        let summary = sampler::run(&mut s, 12, workers, |_| {});
        assert_eq!(summary.strategy, "cmaes");
        assert_eq!(summary.tried, 12);
        s.into_archive()
    };
    let one = run(1);
    let two = run(2);
    assert_eq!(one, two, "the archive does not depend on the workers");
    assert!(
        one.samples.len() >= 3,
        "{} successes in 12 crouches",
        one.samples.len()
    );
    // The archive is the usual one: interpolating it gives a controller that runs.
    let problem = crouch();
    one.check_fits(&problem).unwrap();
    let r = sampler::run_interpolated(&problem, &one, &[0.85]).unwrap();
    assert!(!r.outcome.fell && r.outcome.error.is_none());
}
