//! The search state machine with made-up outcomes (no physics): bounds growth, the switch to
//! round two, coverage, interpolation and determinism of the draws.

use sim_core::sampler::{Candidate, Outcome, Problem, Search};

const FIXTURE: &str = include_str!("../fixtures/crouch-sampling.json");

fn problem(edit: impl FnOnce(&mut serde_json::Value)) -> Problem {
    let mut g: serde_json::Value = serde_json::from_str(FIXTURE).unwrap();
    edit(&mut g);
    Problem::from_json(&g.to_string()).unwrap_or_else(|e| panic!("{e}"))
}

/// A smooth stand-in for the crouch: height = 0.95 + offset, effort grows with depth.
fn fake(c: &Candidate) -> Outcome {
    let height = 0.95 + c.params[0];
    Outcome {
        seconds: 1.5,
        steps: 1800,
        fell: false,
        success: true,
        cost: 100.0 - 100.0 * c.params[0],
        descriptors: vec![height, 100.0],
        error: None,
    }
}

fn drive(s: &mut Search, tries: usize, f: impl Fn(&Candidate) -> Outcome) {
    let mut done = 0;
    while done < tries {
        let batch = s.next_batch(8.min(tries - done));
        for c in &batch {
            s.report(c, &f(c));
        }
        done += batch.len();
    }
}

#[test]
fn bounds_grow_after_failed_tries_up_to_the_largest() {
    let p = problem(|_| {});
    let (per_level, start, step, max) = (
        p.search.tries_per_level,
        p.search.start,
        p.search.step,
        p.search.max,
    );
    let mut s = Search::new(p, 3, None, None).unwrap();
    assert_eq!(s.progress().level, start);
    let fell = |c: &Candidate| Outcome {
        fell: true,
        ..fake(c)
    };
    drive(&mut s, per_level as usize, fell);
    assert!(
        (s.progress().level - (start + step)).abs() < 1e-12,
        "{}",
        s.progress().level
    );
    drive(&mut s, 40 * per_level as usize, fell);
    assert_eq!(s.progress().level, max);
    assert_eq!(s.progress().round, 1);
    assert_eq!(s.archive().samples.len(), 0);
    assert_eq!(s.archive().stats.fell, 41 * per_level as u64);
    // Round one draws stay within rest + level * bounds.
    let rest = s.problem().dims[0].rest;
    let (lo, hi) = (s.problem().dims[0].lo, s.problem().dims[0].hi);
    for c in s.next_batch(50) {
        assert!(c.params[0] >= rest + max * lo - 1e-12 && c.params[0] <= rest + max * hi + 1e-12);
    }
}

#[test]
fn round_two_covers_the_objective_range_and_interpolates() {
    let mut s = Search::new(problem(|_| {}), 5, None, None).unwrap();
    let mut tries = 0;
    while !s.covered() && tries < 2000 {
        drive(&mut s, 8, fake);
        tries += 8;
    }
    assert!(
        s.covered(),
        "not covered after {tries} tries: {:?}",
        s.progress()
    );
    assert_eq!(s.progress().round, 2);
    assert!(s.archive().samples.iter().any(|x| x.round == 2));
    // The stand-in is linear, so interpolating near successes lands near the request.
    for want in [0.82, 0.85, 0.88] {
        let v = s.interpolate(&[want]);
        let got = 0.95 + v[0];
        assert!(
            (got - want).abs() < 0.01,
            "asked {want}, interpolated controller gives {got}"
        );
    }
}

#[test]
fn same_seed_same_draws_other_seed_other_draws() {
    let run = |seed: u64| {
        let mut s = Search::new(problem(|_| {}), seed, None, None).unwrap();
        drive(&mut s, 64, fake);
        s.into_archive()
    };
    assert_eq!(run(9), run(9));
    assert_ne!(run(9).samples, run(10).samples);
    // Shards draw different streams.
    let mut a = Search::new(problem(|_| {}), 9, Some((0, 2)), None).unwrap();
    let mut b = Search::new(problem(|_| {}), 9, Some((1, 2)), None).unwrap();
    assert_ne!(a.next_batch(4), b.next_batch(4));
}

#[test]
fn outcomes_that_miss_the_requirements_are_not_archived() {
    let p = problem(|g| g["sampling"]["max_cost"] = serde_json::json!(95.0));
    let mut s = Search::new(p, 1, None, None).unwrap();
    drive(&mut s, 16, |c| Outcome {
        success: false,
        ..fake(c)
    });
    drive(&mut s, 16, |c| Outcome {
        error: Some("x".into()),
        ..fake(c)
    });
    drive(&mut s, 16, |c| Outcome {
        descriptors: vec![2.0, 0.0],
        ..fake(c)
    });
    // Cost 100 - 100 * offset <= 95 needs offset >= 0.05: never near the rest value -0.05.
    drive(&mut s, 16, fake);
    assert_eq!(s.archive().samples.len(), 0);
    assert_eq!(s.archive().stats.errors, 16);
    assert_eq!(s.archive().stats.tried, 64);
}
