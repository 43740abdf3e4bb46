//! `mnet import-bvh`: the arguments and files of [`crate::mocap::import_graph`].

use clap::Args;
use serde_json::{json, Value};

use super::{error_json, read, values, write};
use crate::mocap::{self, graph::GraphOptions};

#[derive(Args, Debug)]
pub struct ImportArgs {
    /// The BVH clip.
    #[arg(value_name = "clip.bvh")]
    bvh: String,
    /// Where to write the graph.
    #[arg(long, value_name = "graph.json")]
    out: String,
    /// Place the feet by IK on the clip's contacts.
    #[arg(long)]
    feet_ik: bool,
    /// With --feet-ik: lift each swing foot this much higher at mid-swing (m).
    #[arg(long, default_value = "0", value_parser = values::number)]
    swing_peak: f64,
    /// Simulate the dynamics instead of playing the clip kinematically.
    #[arg(long)]
    simulate: bool,
    /// The graph's name [default: the file's stem].
    #[arg(long)]
    name: Option<String>,
}

impl ImportArgs {
    /// Exit 0 with the summary, 1 when the file is not a usable BVH biped (with the reason),
    /// 2 when a file cannot be read or written.
    pub fn run(self) -> (i32, Value) {
        let path = self.bvh.as_str();
        let opts = GraphOptions {
            feet_ik: self.feet_ik,
            swing_peak: self.swing_peak as f32,
            kinematic: !self.simulate,
        };
        let bytes = match read::read_bytes(path, mocap::limits::MAX_FILE_BYTES) {
            Ok(b) => b,
            Err(e) => return e,
        };
        let stem = std::path::Path::new(path)
            .file_stem()
            .map_or("mocap".into(), |s| s.to_string_lossy().into_owned());
        let name = self.name.unwrap_or(stem);
        let text = String::from_utf8_lossy(&bytes);
        let (graph, summary) = match mocap::import_graph(&text, &name, &opts) {
            Ok(r) => r,
            Err(e) => return (1, error_json(path, &e)),
        };
        if let Err(e) = write(&self.out, "the graph", &graph) {
            return e;
        }
        let mut v = serde_json::to_value(summary).expect("serializable");
        v["out"] = json!(self.out);
        (0, v)
    }
}
