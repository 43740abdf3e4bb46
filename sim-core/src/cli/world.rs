//! `--world <world.json>`: the world file that replaces a graph's own world for one command
//! (`run`, `push-test`, `sample`, `interpolate`, `bench`, `crowd`).

use clap::Args;
use serde_json::Value;

use super::{error_code, error_json, read};
use crate::world::MAX_WORLD_BYTES;

#[derive(Args, Debug, Default)]
pub struct WorldArg {
    /// A world file (mnet-world/1) to run in instead of the graph's own world.
    #[arg(long, value_name = "world.json")]
    world: Option<String>,
}

impl WorldArg {
    /// The graph text `text` (of the file `graph`) with the `--world` file in it, or as it is
    /// without the flag; an error names the file at fault.
    /// The graph file `graph` read (within MAX_FILE_BYTES) with the `--world` file in it.
    pub fn read_graph(&self, graph: &str) -> Result<String, (i32, Value)> {
        read::read_text(graph, crate::graph::limits::MAX_FILE_BYTES)
            .and_then(|t| self.apply(graph, t))
    }

    pub fn apply(&self, graph: &str, text: String) -> Result<String, (i32, Value)> {
        let Some(path) = &self.world else {
            return Ok(text);
        };
        let world_text = read::read_text(path, MAX_WORLD_BYTES)?;
        let world =
            crate::world::load(&world_text).map_err(|e| (error_code(&e), error_json(path, &e)))?;
        crate::graph::with_world(&text, &world).map_err(|e| (error_code(&e), error_json(graph, &e)))
    }
}
