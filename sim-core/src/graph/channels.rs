//! Channels: the control parameters of paper section 8.1 that output nodes drive.
//!
//! Syntax (see docs/graph-format.md): `[-~]*path`, where `path` is one of the patterns of
//! [`channel_specs`]; leaving off the last `/<x|y|z>` of a vector path makes a vec3 channel.
//! `-` negates; `~` mirrors across the sagittal plane.
//!
//! Everything about a channel family (its path, type, mirror rule, doc, and where in
//! [`ControlTargets`] it reads and writes) is one row of [`FAMILIES`]; parsing, writing, the
//! catalog's patterns, the picker's names and the non-finite check all derive from it.

use crate::character::CharacterDef;
use crate::control::{ControlTargets, Limb, TargetFrame, VirtualForceGains};

use super::catalog::ChannelSpec;
use super::types::PortType;

const AXES: [&str; 3] = ["x", "y", "z"];

/// Names of the virtual-force gains, in index order (`gain/<name>`).
pub(crate) const GAIN_NAMES: [&str; 12] = VirtualForceGains::NAMES;

/// What a mirrored value does on each component.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum MirrorRule {
    /// A position or velocity: x changes sign.
    Position,
    /// A rotation (angles about x, y, z): y and z change sign.
    Rotation,
    /// Stance: the other foot.
    Flip,
    /// Symmetric quantity.
    Unchanged,
}

impl MirrorRule {
    fn sign(self, axis: usize) -> bool {
        match self {
            MirrorRule::Position => axis == 0,
            MirrorRule::Rotation => axis != 0,
            MirrorRule::Flip => true,
            MirrorRule::Unchanged => false,
        }
    }
    fn describe(self) -> &'static str {
        match self {
            MirrorRule::Position => "x changes sign",
            MirrorRule::Rotation => "y and z change sign",
            MirrorRule::Flip => "flips (the other foot)",
            MirrorRule::Unchanged => "unchanged",
        }
    }
}

/// The one variable part of a family's path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Placeholder {
    /// `<joint>`: a joint of the character; vector components are its free axes.
    Joint,
    /// `<limb>`: left_foot, right_foot, left_hand, right_hand.
    Limb,
    /// `<gain>`: one of [`GAIN_NAMES`].
    Gain,
}

impl Placeholder {
    fn token(self) -> &'static str {
        match self {
            Placeholder::Joint => "<joint>",
            Placeholder::Limb => "<limb>",
            Placeholder::Gain => "<gain>",
        }
    }
}

/// How a family's value is shaped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Shape {
    Scalar,
    Bool,
    /// Three components; `path/<x|y|z>` is one of them.
    Vec3,
}

/// One family of channels: a row of the vocabulary.
struct Family {
    /// Segments of the path; at most one is a placeholder.
    path: &'static [Seg],
    shape: Shape,
    mirror: MirrorRule,
    /// Warn when only some components of the vector are driven (the others then read 0).
    warn_partial: bool,
    doc: &'static str,
    /// The value at (placeholder index, axis), if it is set (unset goals read `None`).
    get: fn(&ControlTargets, usize, usize) -> Option<f32>,
    /// Write a value at (placeholder index, axis); booleans are `value > 0.5`.
    set: fn(&mut ControlTargets, usize, usize, f32),
}

#[derive(Debug, Clone, Copy)]
enum Seg {
    Lit(&'static str),
    Var(Placeholder),
}

use Placeholder as P;
use Seg::{Lit as L, Var as V};

fn frame_of(on: bool) -> TargetFrame {
    if on {
        TargetFrame::Heading
    } else {
        TargetFrame::Local
    }
}

/// The vocabulary. Order is the catalog's order.
static FAMILIES: [Family; 14] = [
    Family {
        path: &[L("joint"), V(P::Joint), L("angle")],
        shape: Shape::Vec3,
        mirror: MirrorRule::Rotation,
        warn_partial: false,
        doc: "desired joint angles about the joint's free axes x, y, z (radians)",
        get: |t, j, a| t.joints.get(j).map(|jt| jt.angle[a]),
        set: |t, j, a, v| {
            if let Some(jt) = t.joints.get_mut(j) {
                jt.angle[a] = v
            }
        },
    },
    Family {
        path: &[L("joint"), V(P::Joint), L("offset")],
        shape: Shape::Vec3,
        mirror: MirrorRule::Rotation,
        warn_partial: false,
        doc: "offsets added to the joint's reference angles before tracking (radians)",
        get: |t, j, a| t.joints.get(j).map(|jt| jt.offset[a]),
        set: |t, j, a, v| {
            if let Some(jt) = t.joints.get_mut(j) {
                jt.offset[a] = v
            }
        },
    },
    Family {
        path: &[L("joint"), V(P::Joint), L("heading_frame")],
        shape: Shape::Bool,
        mirror: MirrorRule::Unchanged,
        warn_partial: false,
        doc: "true: track the joint relative to the character (heading) frame instead of its parent",
        get: |_, _, _| None,
        set: |t, j, _, v| {
            if let Some(jt) = t.joints.get_mut(j) {
                jt.frame = frame_of(v > 0.5)
            }
        },
    },
    Family {
        path: &[L("joint"), V(P::Joint), L("stiffness")],
        shape: Shape::Scalar,
        mirror: MirrorRule::Unchanged,
        warn_partial: false,
        doc: "per-joint stiffness multiplier (scales kp and kd)",
        get: |t, j, _| t.joints.get(j).map(|jt| jt.stiffness),
        set: |t, j, _, v| {
            if let Some(jt) = t.joints.get_mut(j) {
                jt.stiffness = v
            }
        },
    },
    Family {
        path: &[L("stiffness")],
        shape: Shape::Scalar,
        mirror: MirrorRule::Unchanged,
        warn_partial: false,
        doc: "global stiffness multiplier for all joints",
        get: |t, _, _| Some(t.stiffness),
        set: |t, _, _, v| t.stiffness = v,
    },
    Family {
        path: &[L("stance")],
        shape: Shape::Bool,
        mirror: MirrorRule::Flip,
        warn_partial: false,
        doc: "stance state: true = the left foot is the stance foot",
        get: |_, _, _| None,
        set: |t, _, _, v| t.stance_left = v > 0.5,
    },
    Family {
        path: &[L("double_support")],
        shape: Shape::Bool,
        mirror: MirrorRule::Unchanged,
        warn_partial: false,
        doc: "both feet are stance feet",
        get: |_, _, _| None,
        set: |t, _, _, v| t.double_support = v > 0.5,
    },
    Family {
        path: &[L("com_velocity")],
        shape: Shape::Vec3,
        mirror: MirrorRule::Position,
        warn_partial: false,
        doc: "desired COM velocity in the character frame (x lateral, z forward), m/s",
        get: |t, _, a| Some(t.com_velocity[a]),
        set: |t, _, a, v| t.com_velocity[a] = v,
    },
    Family {
        path: &[L("toe_heel_ratio")],
        shape: Shape::Scalar,
        mirror: MirrorRule::Unchanged,
        warn_partial: false,
        doc: "where along the foot the COM should be: 0 heel, 0.5 middle, 1 toes",
        get: |t, _, _| Some(t.toe_heel_ratio),
        set: |t, _, _, v| t.toe_heel_ratio = v,
    },
    Family {
        path: &[L("stance_swing_ratio")],
        shape: Shape::Scalar,
        mirror: MirrorRule::Unchanged,
        warn_partial: false,
        doc: "how far the COM should move over the stance foot: 0 centred, 1 its outer edge",
        get: |t, _, _| Some(t.stance_swing_ratio),
        set: |t, _, _, v| t.stance_swing_ratio = v,
    },
    Family {
        path: &[L("effector"), V(P::Limb), L("position")],
        shape: Shape::Vec3,
        mirror: MirrorRule::Position,
        warn_partial: true,
        doc: "IK goal position of a limb (left_foot, right_foot, left_hand, right_hand) in the character frame, m",
        get: |t, l, a| t.effectors[l].position.map(|p| p[a]),
        set: |t, l, a, v| t.effectors[l].position.get_or_insert([0.0; 3])[a] = v,
    },
    Family {
        path: &[L("effector"), V(P::Limb), L("rotation")],
        shape: Shape::Vec3,
        mirror: MirrorRule::Rotation,
        warn_partial: true,
        doc: "IK goal rotation of a limb's end body in the character frame (radians)",
        get: |t, l, a| t.effectors[l].rotation.map(|r| r[a]),
        set: |t, l, a, v| t.effectors[l].rotation.get_or_insert([0.0; 3])[a] = v,
    },
    Family {
        path: &[L("root"), L("position")],
        shape: Shape::Vec3,
        mirror: MirrorRule::Position,
        warn_partial: true,
        doc: "root (pelvis) position goal in the character frame, m",
        get: |t, _, a| t.root_position.map(|p| p[a]),
        set: |t, _, a, v| t.root_position.get_or_insert([0.0; 3])[a] = v,
    },
    Family {
        path: &[L("root"), L("rotation")],
        shape: Shape::Vec3,
        mirror: MirrorRule::Rotation,
        warn_partial: true,
        doc: "root orientation goal in the heading frame (radians)",
        get: |t, _, a| t.root_rotation.map(|r| r[a]),
        set: |t, _, a, v| t.root_rotation.get_or_insert([0.0; 3])[a] = v,
    },
];

/// The gains family is kept apart only because its placeholder is not a body part.
static GAIN: Family = Family {
    path: &[L("gain"), V(P::Gain)],
    shape: Shape::Scalar,
    mirror: MirrorRule::Unchanged,
    warn_partial: false,
    doc: "a virtual-force gain (0 disables the term)",
    get: |t, g, _| Some(*t.gains.get(g)),
    set: |t, g, _, v| *t.gains.get_mut(g) = v,
};

fn families() -> impl Iterator<Item = (usize, &'static Family)> {
    FAMILIES.iter().chain(std::iter::once(&GAIN)).enumerate()
}

fn family(id: u8) -> &'static Family {
    FAMILIES.get(id as usize).unwrap_or(&GAIN)
}

/// One component of [`ControlTargets`] that a channel writes: a family, the placeholder's
/// index (joint, limb or gain; 0 when the family has none) and the axis (0 for scalars).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct Target {
    family: u8,
    index: u16,
    axis: u8,
}

impl Target {
    /// The channel name of this component, e.g. `joint/left_knee/angle/x`.
    pub(crate) fn name(self, character: &CharacterDef) -> String {
        let f = family(self.family);
        let mut s = path_text(f, |p| index_name(p, self.index as usize, character));
        if f.shape == Shape::Vec3 {
            s.push('/');
            s.push_str(AXES[self.axis as usize]);
        }
        s
    }
}

fn index_name(p: Placeholder, i: usize, character: &CharacterDef) -> String {
    match p {
        P::Joint => character
            .joints
            .get(i)
            .map_or("?", |j| j.name.as_str())
            .to_string(),
        P::Limb => Limb::ALL[i].name().to_string(),
        P::Gain => GAIN_NAMES[i].to_string(),
    }
}

fn path_text(f: &Family, mut var: impl FnMut(Placeholder) -> String) -> String {
    let parts: Vec<String> = f
        .path
        .iter()
        .map(|s| match *s {
            Seg::Lit(l) => l.to_string(),
            Seg::Var(p) => var(p),
        })
        .collect();
    parts.join("/")
}

/// A parsed channel: the components it writes and how each is transformed.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Channel {
    /// The name as written (with prefixes).
    pub name: String,
    pub channel_type: PortType,
    /// One entry per component: target and whether the value changes sign (bools: flips).
    pub writes: Vec<(Target, bool)>,
    /// Free axes of the joint, when a vec3 joint channel drives a joint with fewer.
    pub warning: Option<String>,
}

/// Parse `name` against `character`. The error is a sentence for the node's issue.
pub(crate) fn parse(name: &str, character: &CharacterDef) -> Result<Channel, String> {
    let mut negate = false;
    let mut mirror = false;
    let mut path = name;
    loop {
        if let Some(rest) = path.strip_prefix('-') {
            negate = !negate;
            path = rest;
        } else if let Some(rest) = path.strip_prefix('~') {
            mirror = !mirror;
            path = rest;
        } else {
            break;
        }
    }
    let parts: Vec<&str> = path.split('/').collect();
    let unknown = || format!("unknown channel \"{name}\"; see the catalog for channel patterns");
    // The family whose literal segments match; a vector may have one more part, its axis.
    let (id, f) = families()
        .find(|(_, f)| {
            let n = f.path.len();
            let fits = parts.len() == n || (f.shape == Shape::Vec3 && parts.len() == n + 1);
            fits && f.path.iter().zip(&parts).all(|(seg, part)| match seg {
                Seg::Lit(l) => l == part,
                Seg::Var(_) => true,
            })
        })
        .ok_or_else(unknown)?;
    let mut index = 0usize;
    let mut allowed: &[usize] = &[0, 1, 2];
    let mut joint = None;
    for (seg, part) in f.path.iter().zip(&parts) {
        let Seg::Var(p) = seg else { continue };
        index = match p {
            P::Joint => {
                let j = character.joint_index(part).ok_or_else(|| {
                    format!("channel \"{name}\": the character has no joint \"{part}\"")
                })?;
                allowed = character.joints[j].kind.free_axes();
                joint = Some((j, *part));
                j
            }
            P::Limb => Limb::ALL.iter().position(|l| l.name() == *part).ok_or_else(|| {
                format!("channel \"{name}\": unknown limb \"{part}\" (left_foot, right_foot, left_hand, right_hand)")
            })?,
            P::Gain => GAIN_NAMES.iter().position(|n| n == part).ok_or_else(|| {
                format!("channel \"{name}\": unknown gain \"{part}\" ({})", GAIN_NAMES.join(", "))
            })?,
        };
    }
    let axis_names = |axes: &[usize]| axes.iter().map(|a| AXES[*a]).collect::<Vec<_>>().join(", ");
    let mut warning = None;
    let (axes, channel_type): (Vec<usize>, PortType) = match (f.shape, parts.get(f.path.len())) {
        (Shape::Scalar, _) => (vec![0], PortType::Scalar),
        (Shape::Bool, _) => (vec![0], PortType::Bool),
        (Shape::Vec3, Some(c)) => {
            let a = AXES.iter().position(|x| x == c).ok_or_else(|| {
                format!("\"{c}\" is not an axis (x, y or z) in channel \"{name}\"")
            })?;
            if !allowed.contains(&a) {
                return Err(match joint {
                    Some((j, jn)) => format!(
                        "channel \"{name}\": joint \"{jn}\" ({:?}) does not rotate about {c}; its axes are {}",
                        character.joints[j].kind,
                        axis_names(allowed)
                    ),
                    None => format!("channel \"{name}\": axis {c} is not available here"),
                });
            }
            (vec![a], PortType::Scalar)
        }
        (Shape::Vec3, None) => {
            if let Some((_, jn)) = joint.filter(|_| allowed.len() < 3) {
                warning = Some(format!(
                    "joint \"{jn}\" only rotates about {}; the other components of \"{name}\" are ignored",
                    axis_names(allowed)
                ));
            }
            (allowed.to_vec(), PortType::Vec3)
        }
    };
    let writes = axes
        .into_iter()
        .map(|axis| {
            let t = Target {
                family: id as u8,
                index: index as u16,
                axis: axis as u8,
            };
            (t, negate ^ (mirror && f.mirror.sign(axis)))
        })
        .collect();
    Ok(Channel {
        name: name.to_string(),
        channel_type,
        writes,
        warning,
    })
}

/// The axis a component target writes, if it is one component of a vector.
pub(crate) fn component_axis(t: Target) -> Option<usize> {
    (family(t.family).shape == Shape::Vec3).then_some(t.axis as usize)
}

/// The vec3 group a target belongs to and its axis (for "partly driven" warnings).
pub(crate) fn vector_group(t: Target) -> Option<(Target, usize)> {
    family(t.family)
        .warn_partial
        .then_some((Target { axis: 0, ..t }, t.axis as usize))
}

/// Readable name of a vector group (for warnings).
pub(crate) fn group_name(t: Target) -> String {
    path_text(family(t.family), |p| match p {
        P::Limb => Limb::ALL[t.index as usize].name().to_string(),
        P::Gain => GAIN_NAMES[t.index as usize].to_string(),
        P::Joint => format!("joint {}", t.index),
    })
}

/// Write one scalar component (bools: `value > 0.5`).
#[inline]
pub(crate) fn write(targets: &mut ControlTargets, target: Target, value: f32) {
    (family(target.family).set)(targets, target.index as usize, target.axis as usize, value)
}

/// The channel name of the first value in `targets` that is set and not finite. A NaN or
/// infinite target would otherwise reach rapier, which quarantines the body and leaves the
/// character frozen.
pub fn first_non_finite(targets: &ControlTargets, character: &CharacterDef) -> Option<String> {
    for (id, f) in families() {
        let count = match f.path.iter().find_map(|s| match s {
            Seg::Var(p) => Some(*p),
            Seg::Lit(_) => None,
        }) {
            Some(P::Joint) => character.joints.len().min(targets.joints.len()),
            Some(P::Limb) => Limb::ALL.len(),
            Some(P::Gain) => GAIN_NAMES.len(),
            None => 1,
        };
        let axes = if f.shape == Shape::Vec3 { 3 } else { 1 };
        for index in 0..count {
            for axis in 0..axes {
                if (f.get)(targets, index, axis).is_some_and(|v| !v.is_finite()) {
                    let t = Target {
                        family: id as u8,
                        index: index as u16,
                        axis: axis as u8,
                    };
                    return Some(t.name(character));
                }
            }
        }
    }
    None
}

/// Every channel pattern, for the catalog: each vector family as one component and whole.
pub(crate) fn channel_specs() -> Vec<ChannelSpec> {
    let mut out = Vec::new();
    for (_, f) in families() {
        let pattern = path_text(f, |p| match p {
            P::Gain => format!("<{}>", GAIN_NAMES.join("|")),
            other => other.token().to_string(),
        });
        let spec = |pattern: String, channel_type, doc: String| ChannelSpec {
            pattern,
            channel_type,
            mirror: f.mirror.describe(),
            doc,
        };
        match f.shape {
            Shape::Vec3 => {
                out.push(spec(
                    format!("{pattern}/<x|y|z>"),
                    PortType::Scalar,
                    format!("one component: {}", f.doc),
                ));
                out.push(spec(pattern, PortType::Vec3, f.doc.to_string()));
            }
            Shape::Scalar => out.push(spec(pattern, PortType::Scalar, f.doc.to_string())),
            Shape::Bool => out.push(spec(pattern, PortType::Bool, f.doc.to_string())),
        }
    }
    out
}

/// Every concrete channel name for `character` (scalar and bool components and vec3 forms,
/// without prefixes), e.g. for the editor's channel picker.
pub fn channel_names(character: &CharacterDef) -> Vec<String> {
    let placeholder = |f: &Family| {
        f.path.iter().find_map(|s| match s {
            Seg::Var(p) => Some(*p),
            Seg::Lit(_) => None,
        })
    };
    let mut out = Vec::new();
    let mut push = |f: &Family, value: &str, axes: &[usize]| {
        let base = path_text(f, |_| value.to_string());
        if f.shape == Shape::Vec3 {
            for a in axes {
                out.push(format!("{base}/{}", AXES[*a]));
            }
        }
        out.push(base);
    };
    // A joint's channels together, then the others in the vocabulary's order.
    for j in &character.joints {
        for (_, f) in families().filter(|(_, f)| placeholder(f) == Some(P::Joint)) {
            push(f, &j.name, j.kind.free_axes());
        }
    }
    for (_, f) in families() {
        match placeholder(f) {
            Some(P::Joint) => {}
            Some(P::Limb) => Limb::ALL.iter().for_each(|l| push(f, l.name(), &[0, 1, 2])),
            Some(P::Gain) => GAIN_NAMES.iter().for_each(|g| push(f, g, &[])),
            None => push(f, "", &[0, 1, 2]),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn h() -> CharacterDef {
        CharacterDef::humanoid()
    }

    fn family_target(path: &str) -> Target {
        let (id, _) = families()
            .find(|(_, f)| path_text(f, |p| p.token().to_string()) == path)
            .unwrap();
        Target {
            family: id as u8,
            index: 0,
            axis: 0,
        }
    }

    fn joint_angle(joint: u16, axis: u8) -> Target {
        Target {
            index: joint,
            axis,
            ..family_target("joint/<joint>/angle")
        }
    }

    #[test]
    fn parses_components_and_vectors() {
        let c = parse("joint/left_knee/angle/x", &h()).unwrap();
        assert_eq!(c.channel_type, PortType::Scalar);
        let k = h().joint_index("left_knee").unwrap() as u16;
        assert_eq!(c.writes, vec![(joint_angle(k, 0), false)]);
        let v = parse("effector/left_foot/position", &h()).unwrap();
        assert_eq!(v.channel_type, PortType::Vec3);
        assert_eq!(v.writes.len(), 3);
    }

    #[test]
    fn mirror_and_negate() {
        let hip = h().joint_index("right_hip").unwrap() as u16;
        assert_eq!(
            parse("~joint/right_hip/angle/x", &h()).unwrap().writes,
            vec![(joint_angle(hip, 0), false)]
        );
        assert_eq!(
            parse("~joint/right_hip/angle/z", &h()).unwrap().writes,
            vec![(joint_angle(hip, 2), true)]
        );
        assert_eq!(
            parse("-joint/right_hip/angle/x", &h()).unwrap().writes,
            vec![(joint_angle(hip, 0), true)]
        );
        assert_eq!(
            parse("-~joint/right_hip/angle/z", &h()).unwrap().writes,
            vec![(joint_angle(hip, 2), false)]
        );
        let p = parse("~effector/right_foot/position", &h()).unwrap();
        assert_eq!(
            p.writes.iter().map(|w| w.1).collect::<Vec<_>>(),
            vec![true, false, false]
        );
        assert_eq!(
            parse("~stance", &h()).unwrap().writes,
            vec![(family_target("stance"), true)]
        );
    }

    #[test]
    fn errors_name_the_problem() {
        assert!(parse("joint/left_knee/angle/y", &h())
            .unwrap_err()
            .contains("does not rotate about y"));
        assert!(parse("joint/left_toe/angle/x", &h())
            .unwrap_err()
            .contains("no joint \"left_toe\""));
        assert!(parse("gain/foo", &h())
            .unwrap_err()
            .contains("unknown gain"));
        assert!(parse("effector/tail/position", &h())
            .unwrap_err()
            .contains("unknown limb"));
        assert!(parse("", &h()).is_err());
        assert!(parse("joint/left_hip/angle/x/y", &h()).is_err());
        assert!(parse("com_velocity/w", &h()).is_err());
    }

    #[test]
    fn a_non_finite_value_is_named_by_its_channel() {
        let def = h();
        let mut t = ControlTargets::rest(def.joints.len());
        assert_eq!(first_non_finite(&t, &def), None);
        for name in [
            "joint/left_knee/angle/x",
            "gain/root_kd",
            "effector/right_hand/rotation/z",
            "root/position/y",
            "toe_heel_ratio",
        ] {
            let mut bad = t.clone();
            let c = parse(name, &def).unwrap();
            write(&mut bad, c.writes[0].0, f32::NAN);
            assert_eq!(first_non_finite(&bad, &def).as_deref(), Some(name));
        }
        write(&mut t, parse("stance", &def).unwrap().writes[0].0, 0.0);
        assert!(!t.stance_left);
    }

    #[test]
    fn every_listed_name_parses() {
        for name in channel_names(&h()) {
            parse(&name, &h()).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }
}
