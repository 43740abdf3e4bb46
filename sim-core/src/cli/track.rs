//! `mnet track` and `mnet track-merge`: the arguments and files of [`crate::track`].

use clap::Args;
use serde_json::{json, Value};

use super::{error_json, read, usage::usage_error, values, write};
use crate::character::{CharacterDef, MAX_CHARACTER_BYTES};
use crate::sampler::rng::stream_seed;
use crate::track::{self, TrackOptions, TrackProblem};

#[derive(Args, Debug)]
pub struct TrackArgs {
    /// The BVH clip.
    #[arg(value_name = "clip.bvh")]
    bvh: String,
    /// Where to write the tracked graph.
    #[arg(long, value_name = "graph.json")]
    out: String,
    #[arg(long, default_value = "1", value_parser = values::whole_up_to(u64::MAX >> 11))]
    seed: u64,
    /// Rollouts in parallel [default: the cores]; the result does not depend on it.
    #[arg(long, value_parser = values::whole_up_to(1024))]
    workers: Option<u64>,
    /// Rollouts to try at most; too few for the clip's windows is an error saying so.
    #[arg(long, value_parser = values::whole_up_to(100_000_000))]
    budget: Option<u64>,
    /// Samples per window.
    #[arg(long, default_value_t = TrackOptions::default().samples as u64, value_parser = values::whole_up_to(10_000))]
    samples: u64,
    /// States kept per window.
    #[arg(long, default_value_t = TrackOptions::default().keep as u64, value_parser = values::whole_up_to(200))]
    keep: u64,
    /// Window length (s).
    #[arg(long, default_value = "0.1", value_parser = values::number)]
    window: f64,
    /// Scale of the sampled corrections (1: each channel's own spread).
    #[arg(long, default_value = "1", value_parser = values::number)]
    spread: f64,
    /// How far past each window a sample is simulated to judge it (s).
    #[arg(long, default_value = "0.6", value_parser = values::number)]
    lookahead: f64,
    /// Shard i of n (0 <= i < n): a search of its own seed; `track-merge` keeps the best.
    #[arg(long, value_name = "i/n", value_parser = values::shard)]
    shard: Option<(u32, u32)>,
    /// Track the clip with the paper's step-height edit at each of these heights (m), one
    /// search each: the graph's input `step_height` (its default the first) blends their
    /// corrections, giving each height exactly its own.
    #[arg(long, value_name = "m,m,...", value_delimiter = ',', value_parser = values::number)]
    step_heights: Vec<f64>,
    /// A character file (mnet-character/1) to track with instead of the humanoid.
    #[arg(long, value_name = "character.json")]
    character: Option<String>,
    /// The graph's name [default: the clip file's stem].
    #[arg(long)]
    name: Option<String>,
    /// No progress lines on stderr.
    #[arg(long)]
    quiet: bool,
}

fn stem(path: &str) -> String {
    std::path::Path::new(path)
        .file_stem()
        .map_or("mocap".into(), |s| s.to_string_lossy().into_owned())
}

fn character(path: Option<&str>) -> Result<CharacterDef, (i32, Value)> {
    match path {
        None => Ok(CharacterDef::humanoid()),
        Some(p) => CharacterDef::from_json(&read::read_text(p, MAX_CHARACTER_BYTES)?)
            .map_err(|e| (1, error_json(p, &e))),
    }
}

fn clip_text(path: &str) -> Result<String, (i32, Value)> {
    let bytes = read::read_bytes(path, crate::mocap::limits::MAX_FILE_BYTES)?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

impl TrackArgs {
    /// Exit 0 with the report (the graph written, also when the search stopped before the
    /// clip's end: `stopped` says where and why), 1 when the clip cannot be tracked at all,
    /// 2 for a file that cannot be read or written or options that do not fit.
    pub fn run(self) -> (i32, Value) {
        let path = self.bvh.as_str();
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
        let workers = self.workers.unwrap_or(cores).max(1) as usize;
        let seed = match self.shard {
            Some((i, n)) if n > 1 => stream_seed(self.seed, i as u64),
            _ => self.seed,
        };
        let options = TrackOptions {
            seed,
            window_s: self.window as f32,
            lookahead_s: self.lookahead as f32,
            samples: self.samples as usize,
            keep: self.keep as usize,
            budget: self.budget,
            spread: self.spread as f32,
            step_heights: self.step_heights.iter().map(|&h| h as f32).collect(),
        };
        let result = (|| {
            let def = character(self.character.as_deref())?;
            let text = clip_text(path)?;
            let name = self.name.clone().unwrap_or_else(|| stem(path));
            let problem = TrackProblem::new(&text, def, &name, options).map_err(|e| match e {
                crate::Error::Invalid(_) => usage_error(&e.to_string()),
                _ => (1, error_json(path, &e)),
            })?;
            let quiet = self.quiet;
            let tracked = track::native::track(problem, workers, |p| {
                if !quiet {
                    let pass = match p.step_height {
                        Some(h) if p.passes > 1 => {
                            format!("step height {h} m ({} of {}), ", p.pass + 1, p.passes)
                        }
                        _ => String::new(),
                    };
                    eprintln!(
                        "track: {pass}window {}/{}, {:.2} s of the clip, best cost {:.4}, \
                         rollouts {}, dead ends retried {}",
                        p.window,
                        p.windows,
                        p.tracked_seconds,
                        p.best_cost,
                        p.rollouts,
                        p.backtracks
                    );
                }
            })
            .map_err(|e| (1, error_json(path, &e)))?;
            write(&self.out, "the tracked graph", &tracked.graph)?;
            let mut v = serde_json::to_value(&tracked.report).expect("serializable");
            v["out"] = json!(self.out);
            Ok(v)
        })();
        result.map_or_else(|e| e, |v| (0, v))
    }
}

#[derive(Args, Debug)]
pub struct TrackMergeArgs {
    /// The clip the shards tracked.
    #[arg(value_name = "clip.bvh")]
    bvh: String,
    /// The shards' tracked graphs.
    #[arg(value_name = "graph.json", required = true)]
    graphs: Vec<String>,
    /// Where to write the best of them.
    #[arg(long, value_name = "graph.json")]
    out: String,
    /// The character the shards tracked with.
    #[arg(long, value_name = "character.json")]
    character: Option<String>,
}

impl TrackMergeArgs {
    /// Replay every shard's graph against the clip and keep the best (the most of the clip
    /// tracked, then the pelvis closest to the clip's): exit 0 with its replay.
    pub fn run(self) -> (i32, Value) {
        let result = (|| {
            let def = character(self.character.as_deref())?;
            let text = clip_text(&self.bvh)?;
            let problem = TrackProblem::new(&text, def, &stem(&self.bvh), TrackOptions::default())
                .map_err(|e| (1, error_json(&self.bvh, &e)))?;
            let mut best: Option<(track::report::Replay, String, String)> = None;
            for g in &self.graphs {
                let graph = read::read_text(g, crate::graph::limits::MAX_FILE_BYTES)?;
                let r =
                    track::report::replay(&problem, &graph).map_err(|e| (1, error_json(g, &e)))?;
                let better = best.as_ref().is_none_or(|(b, _, _)| {
                    (r.tracked_seconds, -r.mean_root_error_m)
                        > (b.tracked_seconds, -b.mean_root_error_m)
                });
                if better {
                    best = Some((r, graph, g.clone()));
                }
            }
            let (replay, graph, from) = best.expect("at least one graph");
            write(&self.out, "the best tracked graph", &graph)?;
            let mut v = serde_json::to_value(&replay).expect("serializable");
            v["from"] = json!(from);
            v["out"] = json!(self.out);
            Ok(v)
        })();
        result.map_or_else(|e| e, |v| (0, v))
    }
}
