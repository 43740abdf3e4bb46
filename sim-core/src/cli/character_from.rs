//! `mnet character-from`: the arguments and files of
//! [`crate::mocap::character::character_from_bvh`] and
//! [`crate::mocap::character::character_from_gltf`], picked by the file's extension (or a
//! GLB's magic).

use clap::Args;
use serde_json::{json, Value};

use super::{error_json, read, values, write};
use crate::mocap::{self, character::Options};

#[derive(Args, Debug)]
pub struct CharacterFromArgs {
    /// The BVH file whose rest pose gives the skeleton, or a glTF file (.glb, or .gltf with
    /// embedded buffers) whose skin's bind pose gives it.
    #[arg(value_name = "skeleton.bvh|.glb|.gltf")]
    skeleton: String,
    /// Where to write the character (mnet-character/1).
    #[arg(long, value_name = "character.json")]
    out: String,
    /// Standing height in metres [default: measured, in the unit the leg suggests].
    #[arg(long, value_parser = values::number)]
    height: Option<f64>,
    /// Total mass in kg [default: 22 h^2].
    #[arg(long, value_parser = values::number)]
    mass: Option<f64>,
    /// The character's name [default: the file's stem].
    #[arg(long)]
    name: Option<String>,
    /// Which joint plays a role found by name (left_foot, right_foot, left_hand, right_hand,
    /// head), e.g. `--role left_foot=mixamorig:LeftFoot`; repeatable.
    #[arg(long = "role", value_name = "role=joint", value_parser = values::role_pair)]
    roles: Vec<(String, String)>,
}

impl CharacterFromArgs {
    /// Exit 0 with the summary, 1 when the skeleton does not make a character (with the
    /// reason), 2 when a file cannot be read or written.
    pub fn run(self) -> (i32, Value) {
        let path = self.skeleton.as_str();
        let max = mocap::limits::MAX_FILE_BYTES.max(mocap::gltf::MAX_FILE_BYTES);
        let bytes = match read::read_bytes(path, max) {
            Ok(b) => b,
            Err(e) => return e,
        };
        let lower = path.to_ascii_lowercase();
        let gltf =
            lower.ends_with(".glb") || lower.ends_with(".gltf") || mocap::gltf::is_glb(&bytes);
        let stem = std::path::Path::new(path)
            .file_stem()
            .map_or("from-bvh".into(), |s| s.to_string_lossy().into_owned());
        let opts = Options {
            height: self.height.map(|h| h as f32),
            mass: self.mass.map(|m| m as f32),
            name: Some(self.name.unwrap_or(stem)),
            roles: self.roles.into_iter().collect(),
        };
        let made = if gltf {
            mocap::character::character_from_gltf(&bytes, &opts)
        } else {
            mocap::character::character_from_bvh(&String::from_utf8_lossy(&bytes), &opts)
        };
        let (def, summary) = match made {
            Ok(r) => r,
            Err(e) => return (1, error_json(path, &e)),
        };
        let file = serde_json::to_string_pretty(&def).expect("serializable");
        if let Err(e) = write(&self.out, "the character", &file) {
            return e;
        }
        let mut v = serde_json::to_value(summary).expect("serializable");
        v["out"] = json!(self.out);
        (0, v)
    }
}
