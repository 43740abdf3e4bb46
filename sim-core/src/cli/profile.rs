//! `mnet profile`: the arguments of [`crate::sim::profile::profile`].

use clap::Args;
use serde_json::Value;

use super::{error_code, error_json, read, values};
use crate::graph::limits::MAX_FILE_BYTES;
use crate::sim::profile::profile;
use crate::sim::Simulation;

#[derive(Args, Debug)]
pub struct ProfileArgs {
    /// The graph file.
    #[arg(value_name = "graph.json")]
    graph: String,
    /// Sim seconds timed, after 1 s of warm-up (0.1 to 600).
    #[arg(long, default_value = "10", value_parser = values::in_range(0.1, 600.0))]
    seconds: f64,
}

impl ProfileArgs {
    /// Exit 0 with the breakdown, 1 when the graph is refused or the run blows up.
    pub fn run(self) -> (i32, Value) {
        let path = self.graph.as_str();
        let text = match read::read_text(path, MAX_FILE_BYTES) {
            Ok(t) => t,
            Err(e) => return e,
        };
        let report = Simulation::from_graph_json(&text)
            .and_then(|mut sim| profile(&mut sim, self.seconds as f32));
        match report {
            Ok(r) => (0, serde_json::to_value(r).expect("serializable")),
            Err(e) => (error_code(&e), error_json(path, &e)),
        }
    }
}
