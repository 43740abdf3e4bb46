//! Joining the archives of shards (or of separate runs) of the same search.

use super::archive::Archive;
use crate::error::Error;

/// One archive holding every success of `parts`, which must describe the same search
/// (same points, descriptors, environment and start). Samples are ordered by (shard, try)
/// and exact duplicates dropped; counts are added up; the best-cost curve is rebuilt over
/// try indices. The result does not depend on the order of `parts`.
pub fn merge(parts: Vec<Archive>) -> Result<Archive, Error> {
    let mut parts = parts.into_iter();
    let Some(mut out) = parts.next() else {
        return Err(Error::invalid(
            "merge-archives",
            "give at least one archive",
        ));
    };
    for (i, a) in parts.enumerate() {
        a.check_same(
            &out,
            &format!("the first archive (archive {} differs)", i + 2),
        )?;
        // Counts read from files: saturate rather than wrap (or panic in a debug build).
        let (s, o) = (&a.stats, &mut out.stats);
        o.tried = o.tried.saturating_add(s.tried);
        o.fell = o.fell.saturating_add(s.fell);
        o.errors = o.errors.saturating_add(s.errors);
        o.simulated_seconds += s.simulated_seconds;
        for r in 0..2 {
            o.rounds[r].tried = o.rounds[r].tried.saturating_add(s.rounds[r].tried);
            o.rounds[r].successes = o.rounds[r].successes.saturating_add(s.rounds[r].successes);
        }
        out.seed = out.seed.min(a.seed);
        out.samples.extend(a.samples);
    }
    out.shard = None;
    out.samples.sort_by(|a, b| {
        (a.shard, a.index, a.round)
            .cmp(&(b.shard, b.index, b.round))
            .then_with(|| {
                a.params
                    .iter()
                    .zip(&b.params)
                    .map(|(x, y)| x.total_cmp(y))
                    .find(|o| o.is_ne())
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
    });
    out.samples
        .dedup_by(|a, b| a.params == b.params && a.descriptors == b.descriptors);
    let mut by_try: Vec<(u64, f64)> = out.samples.iter().map(|s| (s.index, s.cost)).collect();
    by_try.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    out.stats.best_curve.clear();
    for (index, cost) in by_try {
        if out.stats.best_curve.last().is_none_or(|b| cost < b[1]) {
            out.stats
                .best_curve
                .push([index.saturating_add(1) as f64, cost]);
        }
    }
    Ok(out)
}
