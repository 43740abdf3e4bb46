//! Channels: the control parameters of paper section 8.1 that output nodes drive.
//!
//! Syntax (see docs/graph-format.md): `[-~]*path`, where `path` is one of the patterns of
//! [`channel_specs`]; leaving off the last `/<x|y|z>` of a vector path makes a vec3 channel.
//! `-` negates; `~` mirrors across the sagittal plane.

use crate::character::CharacterDef;
use crate::control::{ControlTargets, Limb, TargetFrame};

use super::catalog::ChannelSpec;
use super::types::PortType;

/// One component of [`ControlTargets`] that a channel writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Target {
    JointAngle(u16, u8),
    JointOffset(u16, u8),
    JointHeadingFrame(u16),
    JointStiffness(u16),
    Stiffness,
    Stance,
    DoubleSupport,
    ComVelocity(u8),
    ToeHeelRatio,
    StanceSwingRatio,
    EffectorPosition(u8, u8),
    EffectorRotation(u8, u8),
    RootPosition(u8),
    RootRotation(u8),
    Gain(u8),
}

/// Names of the virtual-force gains, in `Target::Gain` index order.
pub(crate) const GAIN_NAMES: [&str; 12] = [
    "com_kp",
    "com_kd",
    "com_velocity",
    "swing_kp",
    "swing_kd",
    "hand_kp",
    "hand_kd",
    "torso_kp",
    "torso_kd",
    "gravity_comp",
    "root_kp",
    "root_kd",
];

const AXES: [&str; 3] = ["x", "y", "z"];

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
    let axis = |s: &str| -> Result<usize, String> {
        AXES.iter()
            .position(|a| *a == s)
            .ok_or_else(|| format!("\"{s}\" is not an axis (x, y or z) in channel \"{name}\""))
    };
    // (targets per component, type, mirror rule)
    let vector = |make: &dyn Fn(u8) -> Target,
                  comp: Option<&str>,
                  allowed: &[usize]|
     -> Result<Vec<Target>, String> {
        match comp {
            None => Ok(allowed.iter().map(|a| make(*a as u8)).collect()),
            Some(c) => {
                let a = axis(c)?;
                if !allowed.contains(&a) {
                    return Err(format!(
                        "channel \"{name}\": axis {c} is not available here"
                    ));
                }
                Ok(vec![make(a as u8)])
            }
        }
    };
    let unknown = || format!("unknown channel \"{name}\"; see the catalog for channel patterns");
    let mut warning = None;
    let (targets, channel_type, rule): (Vec<Target>, PortType, MirrorRule) = match parts.as_slice()
    {
        ["joint", joint, rest @ ..] => {
            let j = character.joint_index(joint).ok_or_else(|| {
                format!("channel \"{name}\": the character has no joint \"{joint}\"")
            })?;
            let j16 = j as u16;
            let kind = character.joints[j].kind;
            let free = kind.free_axes();
            match rest {
                [what @ ("angle" | "offset"), comp @ ..] if comp.len() <= 1 => {
                    let make: &dyn Fn(u8) -> Target = if *what == "angle" {
                        &|a| Target::JointAngle(j16, a)
                    } else {
                        &|a| Target::JointOffset(j16, a)
                    };
                    let comp = comp.first().copied();
                    if let Some(c) = comp {
                        let a = axis(c)?;
                        if !free.contains(&a) {
                            let names: Vec<&str> = free.iter().map(|a| AXES[*a]).collect();
                            return Err(format!(
                                "channel \"{name}\": joint \"{joint}\" ({kind:?}) does not rotate about {c}; its axes are {}",
                                names.join(", ")
                            ));
                        }
                    } else if free.len() < 3 {
                        let names: Vec<&str> = free.iter().map(|a| AXES[*a]).collect();
                        warning = Some(format!(
                            "joint \"{joint}\" only rotates about {}; the other components of \"{name}\" are ignored",
                            names.join(", ")
                        ));
                    }
                    let t = vector(make, comp, free)?;
                    let ty = if comp.is_some() {
                        PortType::Scalar
                    } else {
                        PortType::Vec3
                    };
                    (t, ty, MirrorRule::Rotation)
                }
                ["heading_frame"] => (
                    vec![Target::JointHeadingFrame(j16)],
                    PortType::Bool,
                    MirrorRule::Unchanged,
                ),
                ["stiffness"] => (
                    vec![Target::JointStiffness(j16)],
                    PortType::Scalar,
                    MirrorRule::Unchanged,
                ),
                _ => return Err(unknown()),
            }
        }
        ["stiffness"] => (
            vec![Target::Stiffness],
            PortType::Scalar,
            MirrorRule::Unchanged,
        ),
        ["stance"] => (vec![Target::Stance], PortType::Bool, MirrorRule::Flip),
        ["double_support"] => (
            vec![Target::DoubleSupport],
            PortType::Bool,
            MirrorRule::Unchanged,
        ),
        ["toe_heel_ratio"] => (
            vec![Target::ToeHeelRatio],
            PortType::Scalar,
            MirrorRule::Unchanged,
        ),
        ["stance_swing_ratio"] => (
            vec![Target::StanceSwingRatio],
            PortType::Scalar,
            MirrorRule::Unchanged,
        ),
        ["com_velocity", comp @ ..] if comp.len() <= 1 => {
            let comp = comp.first().copied();
            (
                vector(&Target::ComVelocity, comp, &[0, 1, 2])?,
                scalar_or_vec(comp),
                MirrorRule::Position,
            )
        }
        ["effector", limb, what @ ("position" | "rotation"), comp @ ..] if comp.len() <= 1 => {
            let l = Limb::ALL
                .iter()
                .position(|l| l.name() == *limb)
                .ok_or_else(|| format!("channel \"{name}\": unknown limb \"{limb}\" (left_foot, right_foot, left_hand, right_hand)"))?
                as u8;
            let comp = comp.first().copied();
            let (make, rule): (&dyn Fn(u8) -> Target, _) = if *what == "position" {
                (
                    &move |a| Target::EffectorPosition(l, a),
                    MirrorRule::Position,
                )
            } else {
                (
                    &move |a| Target::EffectorRotation(l, a),
                    MirrorRule::Rotation,
                )
            };
            (vector(make, comp, &[0, 1, 2])?, scalar_or_vec(comp), rule)
        }
        ["root", what @ ("position" | "rotation"), comp @ ..] if comp.len() <= 1 => {
            let comp = comp.first().copied();
            let (make, rule): (&dyn Fn(u8) -> Target, _) = if *what == "position" {
                (&Target::RootPosition, MirrorRule::Position)
            } else {
                (&Target::RootRotation, MirrorRule::Rotation)
            };
            (vector(make, comp, &[0, 1, 2])?, scalar_or_vec(comp), rule)
        }
        ["gain", g] => {
            let i = GAIN_NAMES.iter().position(|n| n == g).ok_or_else(|| {
                format!(
                    "channel \"{name}\": unknown gain \"{g}\" ({})",
                    GAIN_NAMES.join(", ")
                )
            })?;
            (
                vec![Target::Gain(i as u8)],
                PortType::Scalar,
                MirrorRule::Unchanged,
            )
        }
        _ => return Err(unknown()),
    };
    let writes = targets
        .into_iter()
        .enumerate()
        .map(|(i, t)| {
            let axis = component_axis(t).unwrap_or(i);
            let flip = negate ^ (mirror && rule.sign(axis));
            (t, flip)
        })
        .collect();
    Ok(Channel {
        name: name.to_string(),
        channel_type,
        writes,
        warning,
    })
}

fn scalar_or_vec(comp: Option<&str>) -> PortType {
    if comp.is_some() {
        PortType::Scalar
    } else {
        PortType::Vec3
    }
}

/// The axis a component target writes, if it is one component of a vector.
pub(crate) fn component_axis(t: Target) -> Option<usize> {
    match t {
        Target::JointAngle(_, a)
        | Target::JointOffset(_, a)
        | Target::ComVelocity(a)
        | Target::EffectorPosition(_, a)
        | Target::EffectorRotation(_, a)
        | Target::RootPosition(a)
        | Target::RootRotation(a) => Some(a as usize),
        _ => None,
    }
}

/// The vec3 group a target belongs to and its axis (for "partly driven" warnings).
pub(crate) fn vector_group(t: Target) -> Option<(Target, usize)> {
    match t {
        Target::EffectorPosition(l, a) => Some((Target::EffectorPosition(l, 0), a as usize)),
        Target::EffectorRotation(l, a) => Some((Target::EffectorRotation(l, 0), a as usize)),
        Target::RootPosition(a) => Some((Target::RootPosition(0), a as usize)),
        Target::RootRotation(a) => Some((Target::RootRotation(0), a as usize)),
        _ => None,
    }
}

/// Readable name of a vector group (for warnings).
pub(crate) fn group_name(t: Target) -> String {
    match t {
        Target::EffectorPosition(l, _) => {
            format!("effector/{}/position", Limb::ALL[l as usize].name())
        }
        Target::EffectorRotation(l, _) => {
            format!("effector/{}/rotation", Limb::ALL[l as usize].name())
        }
        Target::RootPosition(_) => "root/position".into(),
        Target::RootRotation(_) => "root/rotation".into(),
        _ => String::new(),
    }
}

/// Write one scalar component (bools: `value > 0.5`).
#[inline]
pub(crate) fn write(targets: &mut ControlTargets, target: Target, value: f32) {
    let on = value > 0.5;
    match target {
        Target::JointAngle(j, a) => {
            if let Some(jt) = targets.joints.get_mut(j as usize) {
                jt.angle[a as usize] = value;
            }
        }
        Target::JointOffset(j, a) => {
            if let Some(jt) = targets.joints.get_mut(j as usize) {
                jt.offset[a as usize] = value;
            }
        }
        Target::JointHeadingFrame(j) => {
            if let Some(jt) = targets.joints.get_mut(j as usize) {
                jt.frame = if on {
                    TargetFrame::Heading
                } else {
                    TargetFrame::Local
                };
            }
        }
        Target::JointStiffness(j) => {
            if let Some(jt) = targets.joints.get_mut(j as usize) {
                jt.stiffness = value;
            }
        }
        Target::Stiffness => targets.stiffness = value,
        Target::Stance => targets.stance_left = on,
        Target::DoubleSupport => targets.double_support = on,
        Target::ComVelocity(a) => targets.com_velocity[a as usize] = value,
        Target::ToeHeelRatio => targets.toe_heel_ratio = value,
        Target::StanceSwingRatio => targets.stance_swing_ratio = value,
        Target::EffectorPosition(l, a) => {
            targets.effectors[l as usize]
                .position
                .get_or_insert([0.0; 3])[a as usize] = value
        }
        Target::EffectorRotation(l, a) => {
            targets.effectors[l as usize]
                .rotation
                .get_or_insert([0.0; 3])[a as usize] = value
        }
        Target::RootPosition(a) => {
            targets.root_position.get_or_insert([0.0; 3])[a as usize] = value
        }
        Target::RootRotation(a) => {
            targets.root_rotation.get_or_insert([0.0; 3])[a as usize] = value
        }
        Target::Gain(g) => {
            let gains = &mut targets.gains;
            let field = match g {
                0 => &mut gains.com_kp,
                1 => &mut gains.com_kd,
                2 => &mut gains.com_velocity,
                3 => &mut gains.swing_kp,
                4 => &mut gains.swing_kd,
                5 => &mut gains.hand_kp,
                6 => &mut gains.hand_kd,
                7 => &mut gains.torso_kp,
                8 => &mut gains.torso_kd,
                9 => &mut gains.gravity_comp,
                10 => &mut gains.root_kp,
                _ => &mut gains.root_kd,
            };
            *field = value;
        }
    }
}

/// Every channel pattern, for the catalog.
pub(crate) fn channel_specs() -> Vec<ChannelSpec> {
    use PortType::*;
    let c = |pattern, channel_type, mirror, doc| ChannelSpec {
        pattern,
        channel_type,
        mirror,
        doc,
    };
    let rot = "y and z change sign";
    let pos = "x changes sign";
    let same = "unchanged";
    vec![
        c("joint/<joint>/angle/<x|y|z>", Scalar, rot, "desired joint angle about one of the joint's free axes (radians)"),
        c("joint/<joint>/angle", Vec3, rot, "desired joint angles about x, y, z (radians)"),
        c("joint/<joint>/offset/<x|y|z>", Scalar, rot, "offset added to the joint's reference angle before tracking (radians)"),
        c("joint/<joint>/offset", Vec3, rot, "offsets about x, y, z (radians)"),
        c("joint/<joint>/heading_frame", Bool, same, "true: track the joint relative to the character (heading) frame instead of its parent"),
        c("joint/<joint>/stiffness", Scalar, same, "per-joint stiffness multiplier (scales kp and kd)"),
        c("stiffness", Scalar, same, "global stiffness multiplier for all joints"),
        c("stance", Bool, "flips (the other foot)", "stance state: true = the left foot is the stance foot"),
        c("double_support", Bool, same, "both feet are stance feet"),
        c("com_velocity/<x|y|z>", Scalar, pos, "desired COM velocity in the character frame (x lateral, z forward), m/s"),
        c("com_velocity", Vec3, pos, "desired COM velocity vector in the character frame, m/s"),
        c("toe_heel_ratio", Scalar, same, "where along the foot the COM should be: 0 heel, 0.5 middle, 1 toes"),
        c("stance_swing_ratio", Scalar, same, "how far the COM should move over the stance foot: 0 centred, 1 its outer edge"),
        c("effector/<limb>/position/<x|y|z>", Scalar, pos, "IK goal position of a limb (left_foot, right_foot, left_hand, right_hand) in the character frame, m"),
        c("effector/<limb>/position", Vec3, pos, "IK goal position vector of a limb, m"),
        c("effector/<limb>/rotation/<x|y|z>", Scalar, rot, "IK goal rotation of a limb's end body in the character frame (radians)"),
        c("effector/<limb>/rotation", Vec3, rot, "IK goal rotation vector of a limb's end body (radians)"),
        c("root/position/<x|y|z>", Scalar, pos, "root (pelvis) position goal in the character frame, m"),
        c("root/position", Vec3, pos, "root position goal vector, m"),
        c("root/rotation/<x|y|z>", Scalar, rot, "root orientation goal in the heading frame (radians)"),
        c("root/rotation", Vec3, rot, "root orientation goal vector (radians)"),
        c("gain/<com_kp|com_kd|com_velocity|swing_kp|swing_kd|hand_kp|hand_kd|torso_kp|torso_kd|gravity_comp|root_kp|root_kd>", Scalar, same, "a virtual-force gain (0 disables the term)"),
    ]
}

/// Every concrete channel name for `character` (scalar and bool components and vec3 forms,
/// without prefixes), e.g. for the editor's channel picker.
pub fn channel_names(character: &CharacterDef) -> Vec<String> {
    let mut out = Vec::new();
    for j in &character.joints {
        for what in ["angle", "offset"] {
            out.push(format!("joint/{}/{what}", j.name));
            for a in j.kind.free_axes() {
                out.push(format!("joint/{}/{what}/{}", j.name, AXES[*a]));
            }
        }
        out.push(format!("joint/{}/heading_frame", j.name));
        out.push(format!("joint/{}/stiffness", j.name));
    }
    for s in [
        "stiffness",
        "stance",
        "double_support",
        "toe_heel_ratio",
        "stance_swing_ratio",
        "com_velocity",
    ] {
        out.push(s.to_string());
    }
    for a in AXES {
        out.push(format!("com_velocity/{a}"));
    }
    let mut vectors: Vec<String> = Limb::ALL
        .iter()
        .flat_map(|l| ["position", "rotation"].map(|w| format!("effector/{}/{w}", l.name())))
        .collect();
    vectors.push("root/position".into());
    vectors.push("root/rotation".into());
    for v in vectors {
        for a in AXES {
            out.push(format!("{v}/{a}"));
        }
        out.push(v);
    }
    for g in GAIN_NAMES {
        out.push(format!("gain/{g}"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn h() -> CharacterDef {
        CharacterDef::humanoid()
    }

    #[test]
    fn parses_components_and_vectors() {
        let c = parse("joint/left_knee/angle/x", &h()).unwrap();
        assert_eq!(c.channel_type, PortType::Scalar);
        let k = h().joint_index("left_knee").unwrap() as u16;
        assert_eq!(c.writes, vec![(Target::JointAngle(k, 0), false)]);
        let v = parse("effector/left_foot/position", &h()).unwrap();
        assert_eq!(v.channel_type, PortType::Vec3);
        assert_eq!(v.writes.len(), 3);
    }

    #[test]
    fn mirror_and_negate() {
        let hip = h().joint_index("right_hip").unwrap() as u16;
        assert_eq!(
            parse("~joint/right_hip/angle/x", &h()).unwrap().writes,
            vec![(Target::JointAngle(hip, 0), false)]
        );
        assert_eq!(
            parse("~joint/right_hip/angle/z", &h()).unwrap().writes,
            vec![(Target::JointAngle(hip, 2), true)]
        );
        assert_eq!(
            parse("-joint/right_hip/angle/x", &h()).unwrap().writes,
            vec![(Target::JointAngle(hip, 0), true)]
        );
        assert_eq!(
            parse("-~joint/right_hip/angle/z", &h()).unwrap().writes,
            vec![(Target::JointAngle(hip, 2), false)]
        );
        let p = parse("~effector/right_foot/position", &h()).unwrap();
        assert_eq!(
            p.writes.iter().map(|w| w.1).collect::<Vec<_>>(),
            vec![true, false, false]
        );
        assert_eq!(
            parse("~stance", &h()).unwrap().writes,
            vec![(Target::Stance, true)]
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
    fn every_listed_name_parses() {
        for name in channel_names(&h()) {
            parse(&name, &h()).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }
}
