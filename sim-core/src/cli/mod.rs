//! The `mnet` command line (native only): arguments (clap), files and printing. Every
//! command calls the core (`sim`, `graph`, `robustness`, `sampler`, `mocap`) and returns
//! its exit code and one JSON value to print; progress goes to stderr.
//!
//! Every output is JSON, so `--json` changes only `push-test` (JSON instead of a table)
//! and `--help` (the help as `{"usage"}`). Every failure prints a JSON object with an
//! `"error"` (and a `"kind"`): usage errors (clap's too) exit 2.

mod bench;
mod character_from;
mod crowd;
mod document;
mod import_bvh;
mod inputs;
mod profile;
mod push_test;
mod read;
mod run;
mod sample;
mod track;
mod usage;
mod validate;
mod values;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use serde_json::{json, Value};

/// Exit code of a bug of ours (a panic caught at the top).
pub const INTERNAL: i32 = 70;

/// Exit code of a usage error (and of a file that cannot be read).
pub const USAGE: i32 = 2;

/// Motion Networks: simulate, test, sample and check controller graphs.
#[derive(Parser, Debug)]
#[command(name = "mnet", subcommand_required = true)]
struct Cli {
    /// Print JSON (every command does; push-test prints a table without it).
    #[arg(long, global = true)]
    json: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Simulate a graph for some seconds (with pushes) and report what happened.
    Run(run::RunArgs),
    /// The largest push survived, per direction and phase of the motion.
    PushTest(push_test::PushTestArgs),
    /// Native steps per second of a graph (default: the standing character).
    Bench(bench::BenchArgs),
    /// Where a step's time goes: our phases and (in a `--features profile` build) rapier's.
    Profile(profile::ProfileArgs),
    /// Many characters running one graph in one world: speed and falls.
    Crowd(crowd::CrowdArgs),
    /// Check a graph file against the humanoid (exit 0 valid, 1 invalid, 2 unreadable).
    Validate(validate::ValidateArgs),
    /// Search a graph's exposed points for controllers that meet its objective.
    Sample(sample::SampleArgs),
    /// Run the archive's interpolated controller for some objective values.
    Interpolate(sample::InterpolateArgs),
    /// Join archives of the same problem (shards, runs).
    MergeArchives(sample::MergeArgs),
    /// The node catalog, as the editor reads it.
    Catalog,
    /// Retarget a BVH clip to the humanoid and write a graph that plays it.
    ImportBvh(import_bvh::ImportArgs),
    /// Make a character with the humanoid's names from a BVH skeleton's rest pose.
    CharacterFrom(character_from::CharacterFromArgs),
    /// Make the simulated character follow a BVH clip by sampling corrections window by
    /// window (SAMCON); writes the tracked graph.
    Track(track::TrackArgs),
    /// Keep the best of several `track --shard` graphs of one clip.
    TrackMerge(track::TrackMergeArgs),
}

/// Run one command line (without the program name). Returns the exit code and the value
/// to print on stdout (a string prints as text). A panic (a bug; the hook has already
/// printed it on stderr) still answers a JSON error, so `--json` readers always get an
/// object.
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

/// The parser: clap's, with two rules of the `mnet` command line on every option of every
/// command: an option's value may start with `-` (`--seconds -1` is refused by its range,
/// naming the flag, not taken for an unknown option), and a repeated option keeps its last
/// value (repeatable ones like `--push` keep all).
fn parser() -> clap::Command {
    Cli::command().mut_subcommands(|sub| {
        sub.args_override_self(true).mut_args(|a| {
            if a.get_long().is_some() && a.get_action().takes_values() {
                a.allow_hyphen_values(true)
            } else {
                a
            }
        })
    })
}

fn command(argv: &[String]) -> (i32, Value) {
    let json = argv.iter().any(|a| a == "--json");
    let args = std::iter::once("mnet".to_string()).chain(argv.iter().cloned());
    let cli = match parser()
        .try_get_matches_from(args)
        .and_then(|m| Cli::from_arg_matches(&m))
    {
        Ok(cli) => cli,
        Err(e) => return usage::clap_error(&e, argv, json),
    };
    match cli.command {
        Command::Run(a) => a.run(),
        Command::PushTest(a) => a.run(cli.json),
        Command::Bench(a) => a.run(),
        Command::Profile(a) => a.run(),
        Command::Crowd(a) => a.run(),
        Command::Validate(a) => a.run(),
        Command::Sample(a) => a.run(),
        Command::Interpolate(a) => a.run(),
        Command::MergeArchives(a) => a.run(),
        Command::Catalog => (0, crate::graph::catalog_json()),
        Command::ImportBvh(a) => a.run(),
        Command::CharacterFrom(a) => a.run(),
        Command::Track(a) => a.run(),
        Command::TrackMerge(a) => a.run(),
    }
}

/// An error of the core as JSON: the message and, for validation errors, every issue with
/// its place; `path` is the file it is about.
fn error_json(path: &str, e: &crate::Error) -> Value {
    match e {
        crate::Error::Invalid(issues) => {
            json!({ "file": path, "error": e.to_string(), "kind": e.kind(), "errors": issues })
        }
        _ => json!({ "file": path, "error": e.to_string(), "kind": e.kind() }),
    }
}

/// The exit code of a core error about an input file: 2 when it does not parse at all, 1
/// otherwise.
fn error_code(e: &crate::Error) -> i32 {
    if matches!(e, crate::Error::Parse(_)) {
        USAGE
    } else {
        1
    }
}

/// Write `text` to `path`; the error (exit 2) names the file and `what` it is.
fn write(path: &str, what: &str, text: &str) -> Result<(), (i32, Value)> {
    std::fs::write(path, text).map_err(|e| {
        (
            USAGE,
            json!({ "error": format!("{path}: cannot write {what}: {e}"), "kind": "write" }),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_parser_is_consistent() {
        parser().debug_assert();
    }
}
