//! The `mnet` command line, as functions the binary calls. Each command returns its exit
//! code and one JSON value to print; progress and errors go to stderr.

pub mod args;
pub mod bench;
pub mod catalog;
pub mod import_bvh;
#[cfg(not(target_arch = "wasm32"))]
pub mod push_test;
pub mod read;
pub mod run;
#[cfg(not(target_arch = "wasm32"))]
pub mod sample;
pub mod validate;

use serde_json::{json, Value};

const USAGE: &str = "usage:
  mnet run <graph.json> --seconds S [--push body=torso,at=2.0,force=X,Y,Z,duration=0.2]...
           [--record out.json [--watch node.port]...] [--kinematic | --simulate] [--json]
  mnet push-test <graph.json> [--duration 0.2] [--directions 8] [--phases 8] [--max 1000]
           [--step 10] [--settle 5] [--warmup 2] [--body torso] [--json]
  mnet bench [--seconds S] [--json]
  mnet validate <graph.json> [--json]
  mnet sample <graph.json> --out archive.json [--seed S] [--workers W] [--budget N]
              [--shard i/n] [--from archive.json] [--strategy random|cmaes]
              [--target name=value]... [--popsize N] [--sigma S] [--quiet] [--json]
  mnet interpolate <graph.json> --archive archive.json --objective name=value...
              [--out graph.json] [--json]
  mnet merge-archives <archive.json>... --out merged.json [--json]
  mnet catalog [--json]
  mnet import-bvh <clip.bvh> --out <graph.json> [--feet-ik [--swing-peak M]] [--simulate]
           [--name N] [--json]";

/// Exit code of a bug of ours (a panic caught at the top).
pub const INTERNAL: i32 = 70;

/// Run one command line (without the program name). Returns the exit code and the value
/// to print on stdout. A panic (a bug; the hook has already printed it on stderr) still
/// answers a JSON error, so `--json` readers always get an object.
pub fn dispatch(argv: &[String]) -> (i32, Value) {
    std::panic::catch_unwind(|| command(argv)).unwrap_or_else(|p| {
        let what = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        (
            INTERNAL,
            json!({ "error": format!("internal error: {what}"), "kind": "internal" }),
        )
    })
}

fn command(argv: &[String]) -> (i32, Value) {
    let Some(cmd) = argv.first() else {
        return usage_error("no command given");
    };
    let rest = &argv[1..];
    match cmd.as_str() {
        "run" => run::run(rest),
        "bench" => bench::bench(rest),
        "import-bvh" => import_bvh::import_bvh(rest),
        #[cfg(not(target_arch = "wasm32"))]
        "push-test" => push_test::push_test_command(rest),
        "validate" => match args::Args::parse(rest, &["--json"], &[]) {
            Ok(a) => match a.positional.first() {
                Some(path) => validate::validate(path),
                None => usage_error("validate needs a graph file"),
            },
            Err(e) => usage_error(&e),
        },
        "catalog" => match args::Args::parse(rest, &["--json"], &[]) {
            Ok(a) if a.positional.is_empty() => (0, catalog::catalog_json()),
            Ok(a) => usage_error(&format!("catalog takes no file, found \"{}\"", a.positional[0])),
            Err(e) => usage_error(&e),
        },
        #[cfg(not(target_arch = "wasm32"))]
        "sample" => sample::sample(rest),
        #[cfg(not(target_arch = "wasm32"))]
        "interpolate" => sample::interpolate(rest),
        #[cfg(not(target_arch = "wasm32"))]
        "merge-archives" => sample::merge_archives(rest),
        "help" | "--help" | "-h" => (0, json!({ "usage": USAGE })),
        other => usage_error(&format!("unknown command \"{other}\"")),
    }
}

/// Exit code 2 with the reason and the usage text.
pub fn usage_error(msg: &str) -> (i32, Value) {
    (2, json!({ "error": msg, "usage": USAGE }))
}
