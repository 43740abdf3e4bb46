//! The shipped jump archive: for 20 jump distances drawn at random in
//! 0.3-1.0 m, at least 16 interpolated jumps land within 0.1 m of the request, balanced,
//! without a bad contact. Fails when the core has moved away from the archive (then make it
//! again: docs/sampler.md).

use sim_core::sampler::{run_interpolated, Archive, Problem, Rng};

#[test]
fn interpolated_jumps_land_within_a_tenth_of_a_metre() {
    let problem = Problem::from_json(include_str!("../../../graphs/jump.json")).unwrap();
    let archive = Archive::from_json(include_str!("../../../graphs/jump.archive.json")).unwrap();
    assert_eq!(problem.objectives[0].name, "distance");
    let mut rng = Rng::new(7);
    let mut met = Vec::new();
    while met.len() < 20 {
        let want = rng.uniform(0.3, 1.0);
        if archive
            .samples
            .iter()
            .any(|s| (s.descriptors[0] - want).abs() < 1e-4)
        {
            continue;
        }
        let r = run_interpolated(&problem, &archive, &[want]).unwrap();
        met.push((want, r.outcome.descriptors[0], r.met));
    }
    let hits = met.iter().filter(|m| m.2).count();
    eprintln!("{hits} of 20 interpolated jumps met their distance");
    assert!(hits >= 16, "{hits} of 20 met: {met:?}");
}
