//! Bisection over force levels, all directions in lockstep: each round runs every pending
//! direction's middle force at every phase in one parallel batch. A level passes when every
//! phase survives it. The result is the last passing level below the first failing one, so
//! the limit was seen to survive and limit + step was seen to fall (unless at the maximum).

#[cfg(not(target_arch = "wasm32"))]
use rayon::prelude::*;

use super::rollout::{direction_vector, run_trial, Trial};
use super::{direction_name, DirectionLimit, PushTestConfig};
use crate::error::Error;
use crate::graph::GraphFile;

/// Bisection state of one direction, in force levels (level k is k * step newtons).
struct Bracket {
    angle: f32,
    /// Highest level known to pass (0: no push, checked once for all directions).
    lo: u32,
    /// Lowest level known to fail; `top + 1` (untested) at first.
    hi: u32,
    failed_phases: Vec<usize>,
}

pub(super) fn search(
    file: &GraphFile,
    cfg: &PushTestConfig,
    push_times: &[f32],
) -> Result<(Vec<DirectionLimit>, usize), Error> {
    let top = (cfg.max_force / cfg.step + 1e-3).floor() as u32;
    let last = push_times.iter().copied().fold(0.0, f32::max);
    // Without a push the graph must stay up for the longest trial, or no force means anything.
    let calm = run_trial(
        file,
        cfg,
        Trial {
            angle: 0.0,
            at: last,
            force: 0.0,
        },
    )?;
    if let Some(t) = calm.fall_time {
        return Err(Error::invalid(
            "graph",
            format!("it falls at {t:.2} s without any push, so there is no push limit to find"),
        ));
    }
    let mut rollouts = 1;
    let n = cfg.directions;
    let mut brackets: Vec<Bracket> = (0..n)
        .map(|k| Bracket {
            angle: k as f32 * std::f32::consts::TAU / n as f32,
            lo: 0,
            hi: top + 1,
            failed_phases: Vec::new(),
        })
        .collect();
    loop {
        let pending: Vec<(usize, u32)> = brackets
            .iter()
            .enumerate()
            .filter(|(_, b)| b.hi - b.lo > 1)
            .map(|(i, b)| (i, b.lo + (b.hi - b.lo) / 2))
            .collect();
        if pending.is_empty() {
            break;
        }
        let trials: Vec<(usize, u32, usize)> = pending
            .iter()
            .flat_map(|&(i, level)| (0..push_times.len()).map(move |p| (i, level, p)))
            .collect();
        // `collect` keeps the order of `trials`, whatever thread ran each one. The browser's
        // core (one Web Worker, no threads) runs them one after the other.
        #[cfg(not(target_arch = "wasm32"))]
        let each = trials.par_iter();
        #[cfg(target_arch = "wasm32")]
        let each = trials.iter();
        let outcomes = each
            .map(|&(i, level, p)| {
                let trial = Trial {
                    angle: brackets[i].angle,
                    at: push_times[p],
                    force: level as f32 * cfg.step,
                };
                run_trial(file, cfg, trial)
            })
            .collect::<Result<Vec<_>, Error>>()?;
        rollouts += trials.len();
        for &(i, level) in &pending {
            let failed: Vec<usize> = trials
                .iter()
                .zip(&outcomes)
                .filter(|((j, _, _), o)| *j == i && !o.survived)
                .map(|((_, _, p), _)| *p)
                .collect();
            let b = &mut brackets[i];
            if failed.is_empty() {
                b.lo = level;
            } else {
                b.hi = level;
                b.failed_phases = failed;
            }
        }
    }
    let limits = brackets
        .into_iter()
        .enumerate()
        .map(|(k, b)| {
            let reached_max = b.lo == top;
            DirectionLimit {
                name: direction_name(k, n),
                angle_deg: b.angle.to_degrees(),
                heading_vector: direction_vector(b.angle),
                limit_n: b.lo as f32 * cfg.step,
                reached_max,
                fails_at_n: (!reached_max).then(|| b.hi as f32 * cfg.step),
                failed_phases: b.failed_phases,
            }
        })
        .collect();
    Ok((limits, rollouts))
}
