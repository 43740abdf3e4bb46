//! `mnet push-test`: the robustness harness's command line (the search is
//! `crate::robustness`).

use serde_json::Value;

use super::args::Args;
use super::run::error_json;
use super::usage_error;
use crate::error::Error;
use crate::graph;
use crate::robustness::{push_test, table, PushTestConfig};

const OPTIONS: [&str; 8] = [
    "--duration",
    "--directions",
    "--phases",
    "--max",
    "--step",
    "--settle",
    "--warmup",
    "--body",
];

/// The `push-test` command: JSON with `--json`, a table (a JSON string) without.
pub fn push_test_command(argv: &[String]) -> (i32, Value) {
    let a = match Args::parse(argv, &["--json"], &OPTIONS) {
        Ok(a) => a,
        Err(e) => return usage_error(&e),
    };
    let Some(path) = a.positional.first() else {
        return usage_error("push-test needs a graph file");
    };
    let mut cfg = PushTestConfig::default();
    for (name, field) in [
        ("--duration", &mut cfg.duration),
        ("--max", &mut cfg.max_force),
        ("--step", &mut cfg.step),
        ("--settle", &mut cfg.settle),
        ("--warmup", &mut cfg.warmup),
    ] {
        match a.number(name) {
            Ok(Some(v)) => *field = v as f32,
            Ok(None) => {}
            Err(e) => return usage_error(&e),
        }
    }
    for (name, field) in [
        ("--directions", &mut cfg.directions),
        ("--phases", &mut cfg.phases),
    ] {
        match a.number(name) {
            Ok(Some(v)) if v.fract() == 0.0 && v >= 0.0 => *field = v as usize,
            Ok(Some(v)) => {
                return usage_error(&format!(
                    "{name} must be a whole number, found {}",
                    crate::input::num(v)
                ))
            }
            Ok(None) => {}
            Err(e) => return usage_error(&e),
        }
    }
    if let Some(b) = a.all("--body").last() {
        cfg.body = b.clone();
    }
    let text = match super::read::read_text(path, graph::limits::MAX_FILE_BYTES) {
        Ok(t) => t,
        Err(e) => return e,
    };
    let result = graph::load(&text).and_then(|file| push_test(&file, &cfg));
    match result {
        Ok(report) if a.flag("--json") => (0, serde_json::to_value(report).expect("serializable")),
        Ok(report) => (0, Value::String(table(&report))),
        Err(e @ Error::Parse(_)) => (2, error_json(path, &e)),
        Err(e) => (1, error_json(path, &e)),
    }
}
