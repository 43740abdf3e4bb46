//! Motion capture import (paper sections 5 and 9): BVH files retargeted to the character
//! and turned into dense trajectories a graph can play.
//!
//! ```text
//! text --parse--> Bvh --rig (names + structure)--> Rig --axes, scale--> Axes
//!      --retarget every frame--> FrameSample --clip (60 Hz, contacts, stance)--> Clip
//!      --graph--> mnet-graph file (the current format)
//! ```

pub mod axes;
pub mod character;
pub mod clip;
pub mod contacts;
pub mod gltf;
pub mod graph;
pub mod limits;
pub mod names;
pub mod parse;
pub mod retarget;
pub mod rig;
pub mod skeleton;

use serde::Serialize;

use crate::character::CharacterDef;
use crate::error::Error;
use crate::math::Vec3;

pub use clip::Clip;

/// What an import did, for people and for `--json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Frames of the imported clip (at `frame_rate`).
    pub frames: usize,
    pub frame_rate: f32,
    pub duration_s: f32,
    pub source_frames: usize,
    pub source_frame_rate: f32,
    /// BVH joint → the part of the character it drives.
    pub joints_mapped: Vec<MappedJoint>,
    /// BVH joints nothing reads (fingers, toes' ends, twist helpers).
    pub joints_ignored: Vec<String>,
    /// Metres per file unit.
    pub scale: f32,
    /// The unit the leg length suggests (m, cm, mm, in, CMU units or unknown).
    pub units: &'static str,
    /// Hip-to-ankle leg length in file units.
    pub leg_length: f32,
    /// Steps of each foot detected from the contacts (touch-downs after a swing).
    pub steps: [usize; 2],
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct MappedJoint {
    pub bvh: String,
    pub to: &'static str,
}

/// A clip and its summary.
#[derive(Debug, Clone)]
pub struct Import {
    pub clip: Clip,
    pub summary: Summary,
}

/// Import a BVH file's text for character `def` at `rate` samples per second.
pub fn import(text: &str, def: &CharacterDef, rate: f32) -> Result<Import, Error> {
    let bvh = parse::parse(text)?;
    let rest = skeleton::pose(&bvh, None);
    let rig = rig::find_rig(&bvh, &rest)?;
    let target = retarget::Target::new(def)?;
    let axes = axes::axes(&rig, &rest, target.leg_length)?;
    let rt = retarget::Retarget::new(&bvh, &rig, &axes, &rest, &target);
    let samples: Vec<_> = (0..bvh.frames)
        .map(|k| retarget::frame(&bvh, &rig, &axes, &rt, &skeleton::pose(&bvh, Some(k))))
        .collect();
    if samples.len() < 2 {
        return Err(Error::parse(
            "the clip has a single frame: there is no motion to import",
        ));
    }
    // Our rest stance: straight legs under the hips. The file's rest legs may splay (CMU),
    // so measure from its hips: the pelvis stands a hip drop plus a leg above the ankles.
    let p = |j: usize| axes.point(rest.position[j]);
    let hip = |k: usize| p(rig.legs[k].upper.top()) - p(rig.pelvis);
    let flat = |v: Vec3| Vec3::new(v.x, 0.0, v.z);
    let geometry = clip::RestGeometry {
        pelvis_over_ankle: target.leg_length - 0.5 * (hip(0).y + hip(1).y),
        hip_from_pelvis: [flat(hip(0)), flat(hip(1))],
    };
    let clip = clip::build(&samples, bvh.frame_time, rate, &geometry);
    let mapped = rig.mapped();
    let steps = [0, 1].map(|k| {
        let c = &clip.feet[k].contact;
        (1..c.len()).filter(|&i| c[i] && !c[i - 1]).count()
    });
    let summary = Summary {
        frames: clip.frames,
        frame_rate: rate,
        duration_s: clip.duration(),
        source_frames: bvh.frames,
        source_frame_rate: 1.0 / bvh.frame_time,
        joints_mapped: mapped
            .iter()
            .map(|&(j, to)| MappedJoint {
                bvh: bvh.joints[j].name.clone(),
                to,
            })
            .collect(),
        joints_ignored: (0..bvh.joints.len())
            .filter(|j| !mapped.iter().any(|m| m.0 == *j))
            .map(|j| bvh.joints[j].name.clone())
            .collect(),
        scale: axes.scale,
        units: axes::guess_units(axes.leg_length),
        leg_length: axes.leg_length,
        steps,
    };
    Ok(Import { clip, summary })
}

/// Import a BVH file's text into a graph file (pretty JSON) for the built-in humanoid at
/// 60 Hz, with its summary: what `mnet import-bvh` and the wasm `import_bvh` do. The graph
/// is loaded and compiled before it is returned, so no import hands out a graph that the
/// core would refuse (values out of range, a clip too long for a trajectory).
pub fn import_graph(
    text: &str,
    name: &str,
    opts: &graph::GraphOptions,
) -> Result<(String, Summary), Error> {
    let def = CharacterDef::humanoid();
    let imported = import(text, &def, 60.0)?;
    let json = graph::graph_json(&imported.clip, name, opts);
    crate::graph::load(&json)
        .and_then(|file| crate::graph::compile(&file, &def))
        .map_err(|e| {
            Error::invalid(
                "imported graph",
                format!("the graph made from this clip does not validate: {e}"),
            )
        })?;
    Ok((json, imported.summary))
}
