//! `mnet import-bvh <file.bvh> --out <graph.json> [--feet-ik [--swing-peak M]] [--simulate]
//! [--name N] [--json]`: retarget a BVH clip to the humanoid and write a graph that plays it.

use serde_json::{json, Value};

use super::args::Args;
use super::usage_error;
use crate::mocap::{self, graph::GraphOptions};

/// The `import-bvh` command: exit 0 with the summary, 1 when the file is not a usable BVH
/// biped (with the reason), 2 when a file cannot be read or written.
pub fn import_bvh(argv: &[String]) -> (i32, Value) {
    let a = match Args::parse(
        argv,
        &["--json", "--feet-ik", "--simulate"],
        &["--out", "--swing-peak", "--name"],
    ) {
        Ok(a) => a,
        Err(e) => return usage_error(&e),
    };
    let (Some(path), Some(out)) = (a.positional.first(), a.all("--out").last()) else {
        return usage_error("import-bvh needs a BVH file and --out <graph.json>");
    };
    let swing_peak = match a.number("--swing-peak") {
        Ok(v) => v.unwrap_or(0.0) as f32,
        Err(e) => return usage_error(&e),
    };
    let opts = GraphOptions {
        feet_ik: a.flag("--feet-ik"),
        swing_peak,
        kinematic: !a.flag("--simulate"),
    };
    let bytes = match super::read::read_bytes(path, mocap::limits::MAX_FILE_BYTES) {
        Ok(b) => b,
        Err(e) => return e,
    };
    let stem = std::path::Path::new(path)
        .file_stem()
        .map_or("mocap".into(), |s| s.to_string_lossy().into_owned());
    let name = a.all("--name").last().cloned().unwrap_or(stem);
    let (graph, summary) = match mocap::import_graph(&String::from_utf8_lossy(&bytes), &name, &opts)
    {
        Ok(r) => r,
        Err(e) => return (1, super::run::error_json(path, &e)),
    };
    if let Err(e) = std::fs::write(out, graph) {
        return (
            2,
            json!({ "error": format!("{out}: cannot write the graph: {e}") }),
        );
    }
    let mut v = serde_json::to_value(summary).expect("serializable");
    v["out"] = json!(out);
    (0, v)
}
