//! A character made from a skeleton's rest pose (BVH, or a glTF file's skin): the humanoid's
//! bodies, joints, limits and names (so every graph written for the humanoid drives it) at
//! the skeleton's segment lengths, with de Leva's segment masses; gains left out (derived
//! from the bodies). See docs/character-format.md, "From a skeleton".
//!
//! ```text
//! BVH text --parse--> Bvh ---------------------.
//! glTF bytes --skin, bind pose (mocap::gltf)--> Skeleton --rig (names + roles)--> Rig
//!      --measure (file units, left/right averaged)--> Measures --units or --height--> metres
//!      --lay out on the humanoid, masses--> CharacterDef, with placement, bone bodies, body binds
//! ```

mod bind;
mod bones;
mod layout;
mod mass;
mod measure;
mod roles;

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::parse::Bvh;
use super::{axes, parse, rig, skeleton};
use crate::character::CharacterDef;
use crate::error::Error;

pub use bind::BodyBind;
pub use bones::{BoneBody, Placement};
pub use roles::ROLES;

/// A skeleton from any file: names, parents and rest offsets (a [`Bvh`] without channels
/// for glTF), and what its file says beyond that.
#[derive(Debug, Clone, PartialEq)]
pub struct Skeleton {
    pub bvh: Bvh,
    /// Each joint's index among the file's own joints (the skin's `joints` for glTF, file
    /// order for BVH); None for a joint the reader added (a node joining the skin's trees).
    pub file_joint: Vec<Option<usize>>,
    /// Metres per file unit and its name, where the format fixes it (glTF: metres).
    pub unit: Option<(f32, &'static str)>,
    /// What the reader chose, for the summary (which skin of several).
    pub notes: Vec<String>,
    /// The character's name when the options give none.
    pub default_name: &'static str,
}

impl Skeleton {
    pub fn from_bvh(bvh: Bvh) -> Skeleton {
        Skeleton {
            file_joint: (0..bvh.joints.len()).map(Some).collect(),
            bvh,
            unit: None,
            notes: Vec::new(),
            default_name: "from-bvh",
        }
    }
}

/// A height the skeleton may measure, or `--height` may ask for (metres).
pub const HEIGHT_RANGE: (f32, f32) = (1.0, 2.3);
/// A total mass `--mass` may ask for (kg).
pub const MASS_RANGE: (f32, f32) = (10.0, 300.0);
/// Body mass index of the default mass (`22 h^2` kg).
const DEFAULT_BMI: f32 = 22.0;

/// What a caller may choose; every field may be left out.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Options {
    /// Standing height in metres [default: measured, in the unit the leg length suggests].
    pub height: Option<f32>,
    /// Total mass in kg [default: 22 h^2].
    pub mass: Option<f32>,
    /// The character's name [default: "from-bvh" or "from-gltf"].
    pub name: Option<String>,
    /// Role -> joint name, overriding which joint plays a found-by-name role (see [`ROLES`]).
    #[serde(default)]
    pub roles: BTreeMap<String, String>,
}

/// What was made, for people and for `--json`.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
#[ts(rename = "CharacterFromSummary")]
pub struct Summary {
    pub name: String,
    /// Metres, the soles to the top of the head.
    pub height: f32,
    pub mass: f32,
    /// Metres per file unit, and where it came from.
    pub scale: f32,
    pub units: &'static str,
    pub bodies: Vec<BodySummary>,
    /// File joint → the part of the character it measures (`bvh`: the joint's name, for
    /// glTF too).
    pub joints_mapped: Vec<super::MappedJoint>,
    /// Where the file's world space lies in the character at rest.
    pub placement: Placement,
    /// Every joint of the file (of the skin read, for glTF), in the file's order, with the
    /// body that carries it.
    pub bone_bodies: Vec<BoneBody>,
    /// Every body's rest fix-up, in the character's body order: a placed bone the body
    /// carries is moved by it onto the body's rest pose (a T-pose's arms onto the hanging
    /// arm boxes).
    pub body_bind: Vec<BodyBind>,
    /// What the reader chose (which of several skins), in words.
    pub notes: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
#[ts(rename = "CharacterFromBody")]
pub struct BodySummary {
    pub name: String,
    pub size: [f32; 3],
    pub mass: f32,
}

fn check_range(what: &str, v: f32, (lo, hi): (f32, f32), unit: &str) -> Result<(), Error> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(Error::invalid(
            what,
            format!("must be {lo} to {hi} {unit}, found {v}"),
        ))
    }
}

/// The character of BVH text `text`, validated, with its gains left out (the file to
/// write), and its summary.
pub fn character_from_bvh(text: &str, opts: &Options) -> Result<(CharacterDef, Summary), Error> {
    check_options(opts)?;
    character_from_skeleton(&Skeleton::from_bvh(parse::parse(text)?), opts)
}

/// The character of a glTF 2.0 file's skin (`.glb` or `.gltf` bytes), as
/// [`character_from_bvh`].
pub fn character_from_gltf(bytes: &[u8], opts: &Options) -> Result<(CharacterDef, Summary), Error> {
    check_options(opts)?;
    character_from_skeleton(&super::gltf::skeleton(bytes)?, opts)
}

fn check_options(opts: &Options) -> Result<(), Error> {
    if let Some(h) = opts.height {
        check_range("height", h, HEIGHT_RANGE, "m")?;
    }
    if let Some(m) = opts.mass {
        check_range("mass", m, MASS_RANGE, "kg")?;
    }
    Ok(())
}

/// The character of any skeleton (the BVH and glTF front ends' shared work).
pub fn character_from_skeleton(
    skel: &Skeleton,
    opts: &Options,
) -> Result<(CharacterDef, Summary), Error> {
    check_options(opts)?;
    let bvh = &skel.bvh;
    let rest = skeleton::pose(bvh, None);
    let pinned = roles::pinned(bvh, &opts.roles)?;
    let rig = rig::find_rig_pinned(bvh, &rest, &pinned)?;
    let axes = axes::axes(&rig, &rest, 1.0)?;
    let file = measure::measure(bvh, &rig, &rest, &axes)?;
    let humanoid = CharacterDef::humanoid();
    // Height in file units: lay the skeleton out at scale 1 and read its top.
    let unscaled = layout::lay_out(&file, &humanoid, 0.0);
    let file_height = top_of(&unscaled);
    let (scale, units) = match opts.height {
        Some(h) => (h / file_height, "--height"),
        None if skel.unit.is_some() => {
            let (s, unit) = skel.unit.unwrap_or((1.0, "m"));
            check_standing(file_height * s, unit)?;
            (s, unit)
        }
        None => {
            let Some((s, unit)) = axes::unit_of_leg(axes.leg_length) else {
                return Err(Error::invalid(
                    "skeleton",
                    format!(
                        "its leg (hip to ankle) is {} file units long: no unit (m, cm, mm, in, CMU) makes that a human leg; give the height in metres (--height)",
                        axes.leg_length
                    ),
                ));
            };
            check_standing(file_height * s, unit)?;
            (s, unit)
        }
    };
    let height = file_height * scale;
    let mass = opts.mass.unwrap_or(DEFAULT_BMI * height * height);
    let mut def = layout::lay_out(&file.scaled(scale), &humanoid, height);
    def.name = opts
        .name
        .clone()
        .unwrap_or_else(|| skel.default_name.into());
    let format = if skel.unit.is_some() {
        "glTF skin"
    } else {
        "BVH skeleton"
    };
    def.notes = format!(
        "Made by mnet character-from from a {format} ({units}, {scale} m per file unit): the humanoid's bodies, joints and limits at the skeleton's lengths, {height:.3} m, {mass:.1} kg split by de Leva (1996); gains derived from the bodies."
    );
    for b in def.bodies.iter_mut() {
        b.mass = mass::segment_mass(&b.name, mass, &humanoid);
    }
    // Nothing half-made: the file must load as it is written.
    def.clone().checked().map_err(|e| {
        Error::invalid(
            "made character",
            format!("the character made from this skeleton does not validate: {e}"),
        )
    })?;
    let mut joints_mapped: Vec<_> = rig
        .mapped()
        .into_iter()
        .map(|(j, to)| super::MappedJoint {
            bvh: bvh.joints[j].name.clone(),
            to,
        })
        .collect();
    joints_mapped.push(super::MappedJoint {
        bvh: bvh.joints[file.neck_joint].name.clone(),
        to: "neck",
    });
    let placement = bones::placement(&rig, &rest, &axes, scale, &def);
    let bone_bodies = bones::bone_bodies(
        bvh,
        &skel.file_joint,
        &rig,
        &rest,
        file.neck_joint,
        &placement,
        &def,
    );
    let body_bind = bind::body_bind(&rig, &rest, file.neck_joint, &placement, &def);
    let summary = Summary {
        name: def.name.clone(),
        height,
        mass: def.total_mass(),
        scale,
        units,
        bodies: def
            .bodies
            .iter()
            .map(|b| BodySummary {
                name: b.name.clone(),
                size: b.size,
                mass: b.mass,
            })
            .collect(),
        joints_mapped,
        placement,
        bone_bodies,
        body_bind,
        notes: skel.notes.clone(),
    };
    Ok((def, summary))
}

/// A standing height in a known unit must be a person's.
fn check_standing(h: f32, unit: &str) -> Result<(), Error> {
    if (HEIGHT_RANGE.0..=HEIGHT_RANGE.1).contains(&h) {
        return Ok(());
    }
    Err(Error::invalid(
        "skeleton",
        format!(
            "in {unit} it stands {h:.2} m tall, not a person's {} to {} m; give the height in metres (--height)",
            HEIGHT_RANGE.0, HEIGHT_RANGE.1
        ),
    ))
}

/// Highest point of any body at rest.
fn top_of(def: &CharacterDef) -> f32 {
    def.bodies
        .iter()
        .map(|b| b.center[1] + 0.5 * b.size[1])
        .fold(f32::MIN, f32::max)
}

/// [`character_from_bvh`] with JSON options (`{"height", "mass", "name", "roles"}`, each
/// optional), answering `{"character": {...}, "summary": {...}}`: the wasm binding's work.
pub fn character_from_bvh_json(text: &str, options_json: &str) -> Result<String, Error> {
    let opts = options_of(options_json)?;
    answer_json(character_from_bvh(text, &opts)?)
}

/// The names of a skeleton file's own joints, in file order (BVH) or the order of the skin
/// [`character_from_gltf`] reads (glTF), as the `roles` option takes them: what the editor's
/// role pickers list. JSON array of strings.
pub fn skeleton_joints_json(bytes: &[u8], gltf: bool) -> Result<String, Error> {
    let skel = if gltf {
        super::gltf::skeleton(bytes)?
    } else {
        let text = std::str::from_utf8(bytes)
            .map_err(|e| Error::parse(format!("BVH file: not UTF-8 text: {e}")))?;
        Skeleton::from_bvh(parse::parse(text)?)
    };
    let names: Vec<&str> = skel
        .bvh
        .joints
        .iter()
        .zip(&skel.file_joint)
        .filter(|(_, own)| own.is_some())
        .map(|(j, _)| j.name.as_str())
        .collect();
    Ok(serde_json::to_string(&names).expect("serializable"))
}

/// [`character_from_gltf`] with JSON options, answering as [`character_from_bvh_json`].
pub fn character_from_gltf_json(bytes: &[u8], options_json: &str) -> Result<String, Error> {
    let opts = options_of(options_json)?;
    answer_json(character_from_gltf(bytes, &opts)?)
}

fn options_of(options_json: &str) -> Result<Options, Error> {
    if options_json.trim().is_empty() {
        return Ok(Options::default());
    }
    serde_json::from_str(options_json)
        .map_err(|e| Error::parse(format!("character-from options: {e}")))
}

fn answer_json((def, summary): (CharacterDef, Summary)) -> Result<String, Error> {
    // Serialized directly (not through a JSON value, which would widen the f32s to f64
    // digits): the character reads as the same text `mnet character-from` writes.
    Ok(format!(
        "{{\"character\":{},\"summary\":{}}}",
        serde_json::to_string(&def).expect("serializable"),
        serde_json::to_string(&summary).expect("serializable")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    const CMU: &str = include_str!("../../../../public/mocap/cmu-131_01-start-walk-stop.bvh");

    #[test]
    fn the_cmu_skeleton_is_symmetric_on_the_ground_and_loads() {
        let (def, s) = character_from_bvh(CMU, &Options::default()).unwrap();
        let lowest = def
            .bodies
            .iter()
            .map(|b| b.center[1] - 0.5 * b.size[1])
            .fold(f32::MAX, f32::min);
        assert!(lowest.abs() < 1e-5, "{lowest}");
        assert!((top_of(&def) - s.height).abs() < 1e-4);
        for b in def.bodies.iter().filter(|b| b.name.starts_with("left_")) {
            let r = &def.bodies[def.body_index(&b.name.replace("left_", "right_")).unwrap()];
            assert_eq!(b.size, r.size);
            assert_eq!(b.center[0], -r.center[0]);
        }
        assert!(def.joints.iter().all(|j| j.kp.is_none()));
        CharacterDef::from_json(&serde_json::to_string(&def).unwrap()).unwrap();
    }

    #[test]
    fn height_and_mass_options_scale_it() {
        let opts = Options {
            height: Some(2.0),
            mass: Some(90.0),
            name: Some("big".into()),
            ..Options::default()
        };
        let (def, s) = character_from_bvh(CMU, &opts).unwrap();
        assert!((s.height - 2.0).abs() < 1e-4 && (def.total_mass() - 90.0).abs() < 1e-3);
        let e = character_from_bvh(
            CMU,
            &Options {
                height: Some(9.0),
                ..Options::default()
            },
        );
        assert!(e.unwrap_err().to_string().contains("height"));
    }
}
