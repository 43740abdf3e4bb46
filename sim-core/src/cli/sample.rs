//! `mnet sample`, `mnet interpolate` and `mnet merge-archives`: argument handling and
//! files only; the search is `crate::sampler`.

use serde_json::{json, Value};

use super::args::Args;
use super::run::error_json;
use super::usage_error;
use crate::error::Error;
use crate::sampler::{self, Archive, CmaesOptions, Problem, Search, Strategy};

fn read(path: &str, max: usize) -> Result<String, (i32, Value)> {
    super::read::read_text(path, max)
}

fn write(path: &str, text: &str) -> Result<(), (i32, Value)> {
    std::fs::write(path, text)
        .map_err(|e| (2, json!({ "error": format!("{path}: cannot write: {e}") })))
}

fn problem(path: &str) -> Result<Problem, (i32, Value)> {
    let text = read(path, crate::graph::limits::MAX_FILE_BYTES)?;
    Problem::from_json(&text).map_err(|e| {
        (
            if matches!(e, Error::Parse(_)) { 2 } else { 1 },
            error_json(path, &e),
        )
    })
}

fn archive(path: &str) -> Result<Archive, (i32, Value)> {
    let text = read(path, sampler::MAX_ARCHIVE_BYTES)?;
    Archive::from_json(&text).map_err(|e| (1, error_json(path, &e)))
}

/// `--shard i/n` with 0 <= i < n.
fn shard(a: &Args) -> Result<Option<(u32, u32)>, String> {
    let Some(s) = a.all("--shard").last() else {
        return Ok(None);
    };
    let parsed = s
        .split_once('/')
        .and_then(|(i, n)| Some((i.parse::<u32>().ok()?, n.parse::<u32>().ok()?)));
    match parsed {
        Some((i, n)) if n >= 1 && i < n => Ok(Some((i, n))),
        _ => Err(format!(
            "--shard must be i/n with 0 <= i < n, found \"{s}\""
        )),
    }
}

fn whole(a: &Args, name: &str, default: u64, max: u64) -> Result<u64, String> {
    match a.number(name)? {
        None => Ok(default),
        Some(x) if x >= 0.0 && x.fract() == 0.0 && x <= max as f64 => Ok(x as u64),
        Some(x) => Err(format!(
            "{name} must be a whole number from 0 to {max}, found {}",
            crate::input::num(x)
        )),
    }
}

/// The `sample` command.
pub fn sample(argv: &[String]) -> (i32, Value) {
    let opts = [
        "--seed",
        "--workers",
        "--budget",
        "--out",
        "--shard",
        "--from",
        "--strategy",
        "--target",
        "--popsize",
        "--sigma",
    ];
    let a = match Args::parse(argv, &["--json", "--quiet"], &opts) {
        Ok(a) => a,
        Err(e) => return usage_error(&e),
    };
    let Some(path) = a.positional.first() else {
        return usage_error("sample needs a graph file");
    };
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    let parsed = (|| {
        Ok::<_, String>((
            whole(&a, "--seed", 1, u64::MAX >> 11)?,
            whole(&a, "--workers", cores, 1024)?.max(1),
            whole(&a, "--budget", 1000, 100_000_000)?,
            shard(&a)?,
        ))
    })();
    let (seed, workers, budget, shard) = match parsed {
        Ok(p) => p,
        Err(e) => return usage_error(&e),
    };
    let strategy = a.all("--strategy").last().map_or("random", String::as_str);
    if !sampler::STRATEGIES.contains(&strategy) {
        return usage_error(&format!(
            "--strategy must be one of {}, found \"{strategy}\"",
            sampler::STRATEGIES.join(", ")
        ));
    }
    let tuning = (|| {
        Ok::<_, String>((
            a.options
                .contains_key("--popsize")
                .then(|| whole(&a, "--popsize", 0, 4096))
                .transpose()?
                .map(|p| p as usize),
            a.number("--sigma")?,
        ))
    })();
    let (popsize, sigma) = match tuning {
        Ok(t) => t,
        Err(e) => return usage_error(&e),
    };
    let Some(out) = a.all("--out").last().cloned() else {
        return usage_error("sample needs --out archive.json");
    };
    let body = || -> Result<Value, (i32, Value)> {
        let problem = problem(path)?;
        let from = match a.all("--from").last() {
            Some(f) => Some(archive(f)?),
            None => None,
        };
        let usage = |e: Error| usage_error(&e.to_string());
        let target = if a.all("--target").is_empty() {
            None
        } else {
            Some(sampler::parse_objectives(&problem, a.all("--target")).map_err(usage)?)
        };
        let options = CmaesOptions {
            target,
            popsize,
            sigma,
        };
        let strategy = Strategy::parse(strategy, options).map_err(usage)?;
        let mut search = Search::with_strategy(problem, seed, shard, from, &strategy)
            .map_err(|e| (1, error_json(path, &e)))?;
        let quiet = a.flag("--quiet");
        let summary = sampler::run(&mut search, budget, workers as usize, |p| {
            if !quiet {
                eprintln!("sample ({}): tried {}, successes {} ({:.1}%), round {}, bounds {:.2}, covered {}/{}, best cost {}", p.strategy, p.tried, p.successes, 100.0 * p.success_rate, p.round, p.level, p.covered_cells, p.cells, p.best_cost.iter().flatten().fold(f64::INFINITY, |a, b| a.min(*b)));
            }
        });
        let (search_progress, batch) = (search.progress(), search.batch_size());
        let archive = search.into_archive();
        write(&out, &archive.to_json())?;
        let mut v = serde_json::to_value(&summary).expect("serializable");
        v["archive"] = json!(out);
        v["archive_samples"] = json!(archive.samples.len());
        v["seed"] = json!(seed);
        v["shard"] = json!(shard.map(|(i, n)| format!("{i}/{n}")));
        if matches!(strategy, Strategy::Cmaes(_)) {
            v["target"] = json!(search_progress.target);
            v["restarts"] = json!(search_progress.restarts);
            v["popsize"] = json!(batch);
        }
        Ok(v)
    };
    match body() {
        Ok(v) => (0, v),
        Err(e) => e,
    }
}

/// The `interpolate` command.
pub fn interpolate(argv: &[String]) -> (i32, Value) {
    let a = match Args::parse(argv, &["--json"], &["--archive", "--objective", "--out"]) {
        Ok(a) => a,
        Err(e) => return usage_error(&e),
    };
    let Some(path) = a.positional.first() else {
        return usage_error("interpolate needs a graph file");
    };
    let Some(archive_path) = a.all("--archive").last().cloned() else {
        return usage_error("interpolate needs --archive archive.json");
    };
    let body = || -> Result<Value, (i32, Value)> {
        let problem = problem(path)?;
        let archive = archive(&archive_path)?;
        let err = |e: Error| (1, error_json(&archive_path, &e));
        let target = sampler::parse_objectives(&problem, a.all("--objective")).map_err(err)?;
        let r = sampler::run_interpolated(&problem, &archive, &target).map_err(err)?;
        if let Some(out) = a.all("--out").last() {
            write(out, &problem.graph_with(&r.params).to_json())?;
        }
        let named = |names: Vec<&String>, xs: &[f64]| -> Value {
            names
                .into_iter()
                .zip(xs)
                .map(|(n, x)| (n.clone(), json!(x)))
                .collect::<serde_json::Map<_, _>>()
                .into()
        };
        Ok(json!({
            "objective": named(problem.objectives.iter().map(|o| &o.name).collect(), &r.target),
            "descriptors": named(problem.descriptors.iter().map(|d| &d.name).collect(), &r.outcome.descriptors),
            "met": r.met,
            "success": problem.accepts(&r.outcome),
            "fell": r.outcome.fell,
            "cost": r.outcome.cost,
            "error": r.outcome.error,
            "params": named(problem.dims.iter().map(|d| &d.name).collect(), &r.params),
        }))
    };
    match body() {
        Ok(v) => (0, v),
        Err(e) => e,
    }
}

/// The `merge-archives` command.
pub fn merge_archives(argv: &[String]) -> (i32, Value) {
    let a = match Args::parse(argv, &["--json"], &["--out"]) {
        Ok(a) => a,
        Err(e) => return usage_error(&e),
    };
    if a.positional.is_empty() {
        return usage_error("merge-archives needs archive files");
    }
    let Some(out) = a.all("--out").last().cloned() else {
        return usage_error("merge-archives needs --out merged.json");
    };
    let body = || -> Result<Value, (i32, Value)> {
        let parts = a
            .positional
            .iter()
            .map(|p| archive(p))
            .collect::<Result<Vec<_>, _>>()?;
        let merged = sampler::merge(parts).map_err(|e| (1, error_json(&out, &e)))?;
        write(&out, &merged.to_json())?;
        Ok(
            json!({ "archive": out, "inputs": a.positional.len(), "samples": merged.samples.len(), "tried": merged.stats.tried }),
        )
    };
    match body() {
        Ok(v) => (0, v),
        Err(e) => e,
    }
}
