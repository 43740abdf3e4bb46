//! The parameterized controller: given objective values, the archive's RBF interpolation,
//! written into the graph and run as one rollout.

use std::collections::BTreeMap;

use serde::Serialize;

use super::archive::Archive;
use super::problem::Problem;
use super::rbf;
use super::rollout::{rollout, Outcome};
use crate::error::Error;
use crate::graph::GraphFile;

/// One interpolated controller and what it did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Interpolated {
    /// The requested objective values, in the problem's objective order.
    pub target: Vec<f64>,
    /// The interpolated values of the dimensions.
    pub params: Vec<f64>,
    pub outcome: Outcome,
    /// The rollout is a success and every objective is within its tolerance.
    pub met: bool,
}

/// Objective values from `name=value` pairs, in the problem's objective order; every
/// objective must be given once.
pub fn parse_objectives(problem: &Problem, pairs: &[String]) -> Result<Vec<f64>, Error> {
    let mut values: Vec<Option<f64>> = vec![None; problem.objectives.len()];
    let names: Vec<&str> = problem.objectives.iter().map(|o| o.name.as_str()).collect();
    for pair in pairs {
        let bad = |msg: String| Error::invalid(format!("objective \"{pair}\""), msg);
        let (name, value) = pair
            .split_once('=')
            .ok_or_else(|| bad("write name=value".into()))?;
        let k = names.iter().position(|n| *n == name).ok_or_else(|| {
            bad(format!(
                "no objective \"{name}\"; the objectives are {}",
                names.join(", ")
            ))
        })?;
        let x: f64 = value
            .trim()
            .parse()
            .ok()
            .filter(|x: &f64| x.is_finite())
            .ok_or_else(|| bad(format!("\"{value}\" is not a number")))?;
        if values[k].replace(x).is_some() {
            return Err(bad(format!("\"{name}\" is given twice")));
        }
    }
    let missing: Vec<&str> = names
        .iter()
        .zip(&values)
        .filter(|(_, v)| v.is_none())
        .map(|(n, _)| *n)
        .collect();
    if !missing.is_empty() {
        return Err(Error::invalid(
            "objectives",
            format!("give a value for {}", missing.join(", ")),
        ));
    }
    Ok(values.into_iter().flatten().collect())
}

/// Objective values from a JSON object `{"name": value, ...}` (the browser's sliders).
pub fn parse_objective_object(problem: &Problem, json: &str) -> Result<Vec<f64>, Error> {
    let map: serde_json::Map<String, serde_json::Value> = serde_json::from_str(json)
        .map_err(|e| Error::parse(format!("objectives: expected {{\"name\": value}}: {e}")))?;
    let pairs: Vec<String> = map.iter().map(|(k, v)| format!("{k}={v}")).collect();
    parse_objectives(problem, &pairs)
}

/// The archive fits the problem and holds something to interpolate.
fn usable(problem: &Problem, archive: &Archive) -> Result<(), Error> {
    archive.check_fits(problem)?;
    if archive.samples.is_empty() {
        return Err(Error::invalid(
            "archive samples",
            "the archive holds no successes to interpolate",
        ));
    }
    Ok(())
}

/// The graph with the archive's interpolation at `target` written in: the parameterized
/// controller at those objective values (the browser hot-swaps it into the running
/// character).
pub fn interpolated_graph(
    problem: &Problem,
    archive: &Archive,
    target: &[f64],
) -> Result<GraphFile, Error> {
    usable(problem, archive)?;
    Ok(problem.graph_with(&interpolate(problem, archive, target)))
}

/// What `mnet interpolate` reports: objective, descriptor and parameter values by name,
/// whether the rollout met the objective and how it went.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InterpolationReport {
    pub objective: BTreeMap<String, f64>,
    pub descriptors: BTreeMap<String, f64>,
    pub met: bool,
    /// The rollout is a success (the problem accepts it), whatever the objective.
    pub success: bool,
    pub fell: bool,
    pub cost: f64,
    /// Why the rollout stopped early, if it did.
    pub error: Option<String>,
    pub params: BTreeMap<String, f64>,
}

impl InterpolationReport {
    /// The report of `r`, one of `problem`'s interpolated controllers.
    pub fn new(problem: &Problem, r: &Interpolated) -> Self {
        fn named<'a>(names: impl Iterator<Item = &'a String>, xs: &[f64]) -> BTreeMap<String, f64> {
            names.cloned().zip(xs.iter().copied()).collect()
        }
        Self {
            objective: named(problem.objectives.iter().map(|o| &o.name), &r.target),
            descriptors: named(
                problem.descriptors.iter().map(|d| &d.name),
                &r.outcome.descriptors,
            ),
            met: r.met,
            success: problem.accepts(&r.outcome),
            fell: r.outcome.fell,
            cost: r.outcome.cost,
            error: r.outcome.error.clone(),
            params: named(problem.dims.iter().map(|d| &d.name), &r.params),
        }
    }
}

/// Interpolate the archive at `target`, run it and judge it.
pub fn run_interpolated(
    problem: &Problem,
    archive: &Archive,
    target: &[f64],
) -> Result<Interpolated, Error> {
    usable(problem, archive)?;
    let params = interpolate(problem, archive, target);
    let outcome = rollout(problem, &params);
    let met = problem.accepts(&outcome)
        && problem
            .objectives
            .iter()
            .zip(target)
            .all(|(o, want)| (outcome.descriptors[o.descriptor] - want).abs() <= o.tolerance);
    Ok(Interpolated {
        target: target.to_vec(),
        params,
        outcome,
        met,
    })
}

/// The RBF interpolation of `archive`'s successes at objective values `target` (the rest
/// values when the archive is empty).
pub fn interpolate(problem: &Problem, archive: &Archive, target: &[f64]) -> Vec<f64> {
    if archive.samples.is_empty() {
        return problem.rest();
    }
    let points: Vec<Vec<f64>> = archive
        .samples
        .iter()
        .map(|s| problem.objective_point(&s.descriptors))
        .collect();
    let refs: Vec<&[f64]> = points.iter().map(Vec::as_slice).collect();
    let scale: Vec<f64> = problem.objectives.iter().map(|o| o.max - o.min).collect();
    let w = rbf::weights(
        &refs,
        target,
        &scale,
        problem.search.k,
        problem.search.rbf_width,
    );
    let params: Vec<&[f64]> = archive
        .samples
        .iter()
        .map(|s| s.params.as_slice())
        .collect();
    rbf::blend(&params, &w)
}
