//! `mnet validate`: read the file and print [`crate::graph::validation_report`].

use clap::Args;
use serde_json::Value;

use super::read;
use crate::graph::{self, limits::MAX_FILE_BYTES, Verdict};

#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// The graph file.
    #[arg(value_name = "graph.json")]
    graph: String,
}

impl ValidateArgs {
    /// Exit 0 valid, 1 invalid (the report lists the errors), 2 unreadable.
    pub fn run(self) -> (i32, Value) {
        let path = self.graph.as_str();
        let report = match read::read_bytes(path, MAX_FILE_BYTES) {
            Ok(bytes) => graph::validation_report(path, &bytes),
            Err((_, e)) => graph::unreadable_report(path, e["error"].as_str().unwrap_or_default()),
        };
        let code = match report.verdict {
            Verdict::Valid => 0,
            Verdict::Invalid => 1,
            Verdict::Unreadable => 2,
        };
        (code, report.json)
    }
}
