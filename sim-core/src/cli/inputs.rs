//! `--input name=value` (run, push-test, bench) and `--inputs file.json` (run): graph input
//! values from the command line, read by the core (`sim::inputs`).

use clap::Args;
use serde_json::Value;

use super::{error_code, error_json, read};
use crate::sim::inputs::{parse_input_keys, parse_input_setting, InputKey, MAX_INPUTS_FILE_BYTES};

#[derive(Args, Debug, Default)]
pub struct InputArgs {
    /// Set a graph input's default (as if the file said so), name=value (repeatable).
    #[arg(long = "input", value_name = "name=value")]
    pub inputs: Vec<String>,
}

impl InputArgs {
    /// The settings, each `name=value`; the error names the graph file and the setting.
    pub fn values(&self, path: &str) -> Result<Vec<(String, f32)>, (i32, Value)> {
        self.inputs
            .iter()
            .map(|s| parse_input_setting(s).map_err(|e| (1, error_json(path, &e))))
            .collect()
    }
}

/// The keys of an inputs file (exit 2 when it cannot be read or parsed, 1 when invalid).
pub fn read_keys(path: &str) -> Result<Vec<InputKey>, (i32, Value)> {
    let text = read::read_text(path, MAX_INPUTS_FILE_BYTES)?;
    parse_input_keys(&text).map_err(|e| (error_code(&e), error_json(path, &e)))
}
