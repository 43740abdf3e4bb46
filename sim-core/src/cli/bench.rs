//! `mnet bench`: the arguments of [`crate::sim::bench::bench`].

use clap::Args;
use serde_json::Value;

use super::values;
use crate::sim::bench::bench;

#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Sim seconds timed per run (0.1 to 600).
    #[arg(long, default_value = "10", value_parser = values::in_range(0.1, 600.0))]
    seconds: f64,
    /// Runs; the median is reported (1 to 50).
    #[arg(long, default_value = "5", value_parser = values::whole_in_range(1.0, 50.0))]
    runs: usize,
}

impl BenchArgs {
    /// Exit 0 with the measurements.
    pub fn run(self) -> (i32, Value) {
        let report = bench(self.seconds as f32, self.runs);
        (0, serde_json::to_value(report).expect("serializable"))
    }
}
