//! Joint-name heuristics: which side a BVH joint is on and which body part its name says.
//! Only the limb ends (foot, hand) and the head are found by name; knees, hips, elbows and
//! shoulders are then found by walking up the skeleton (see `rig`), so naming schemes only
//! have to agree on those three words.
//!
//! Handles CMU (`LeftFoot`, `LeftAnkle`, `lhand`), Mixamo (`mixamorig:LeftFoot`), underscore
//! and dot styles (`L_Foot`, `foot_l`, `Foot.L`), camel case (`lFoot`, `LFoot`) and 3ds Max
//! Biped (`Bip01 L Foot`), glTF exports: Blender (`foot.L`) and VRM (`J_Bip_L_Foot`,
//! `J_Bip_C_Head`).

/// Side of a joint from its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

/// What a name says: its side (if any) and the rest of it, lower case, without separators.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NameParts {
    pub side: Option<Side>,
    pub part: String,
}

/// Words of a name: split at separators and at lower→upper case changes ("LeftUpLeg" →
/// left, up, leg; "LHipJoint" → l, hip, joint), after dropping a namespace ("mixamorig:").
fn words(name: &str) -> Vec<String> {
    let base = name.rsplit([':', '|']).next().unwrap_or(name);
    let chars: Vec<char> = base.chars().collect();
    let mut out = Vec::new();
    let mut cur = String::new();
    for (i, &c) in chars.iter().enumerate() {
        if !c.is_ascii_alphanumeric() {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            continue;
        }
        let prev = i.checked_sub(1).map(|p| chars[p]);
        let next = chars.get(i + 1).copied();
        let boundary = c.is_ascii_uppercase()
            && prev.is_some_and(|p| {
                p.is_ascii_lowercase()
                    || (p.is_ascii_uppercase() && next.is_some_and(|n| n.is_ascii_lowercase()))
            });
        if boundary && !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        cur.push(c.to_ascii_lowercase());
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn side_word(w: &str) -> Option<Side> {
    match w {
        "left" | "l" | "lft" => Some(Side::Left),
        "right" | "r" | "rt" | "rgt" => Some(Side::Right),
        _ => None,
    }
}

/// Words that name a skeleton or rig rather than a body part (VRM's `J_Bip_C_`: joint,
/// biped, centre).
const NOISE: [&str; 5] = ["bip01", "bip", "mixamorig", "character", "j"];

/// Split a joint name into side and part.
pub fn name_parts(name: &str) -> NameParts {
    let mut ws: Vec<String> = words(name)
        .into_iter()
        .filter(|w| !NOISE.contains(&w.as_str()))
        .collect();
    // VRM's centre marker, only between its prefix and the part: `J_Bip_C_Head`.
    if ws.len() > 1 && ws[0] == "c" && words(name).first().is_some_and(|w| w == "j") {
        ws.remove(0);
    }
    let mut side = None;
    if let Some(i) = ws.iter().position(|w| side_word(w).is_some()) {
        side = side_word(&ws[i]);
        ws.remove(i);
    } else if let Some(first) = ws.first().cloned() {
        // All lower case, glued: "lhand", "rfoot", "leftfoot".
        for (prefix, s) in [
            ("left", Side::Left),
            ("right", Side::Right),
            ("l", Side::Left),
            ("r", Side::Right),
        ] {
            if let Some(rest) = first.strip_prefix(prefix) {
                if KNOWN_PARTS.iter().any(|p| rest.starts_with(p)) {
                    side = Some(s);
                    ws[0] = rest.to_string();
                    break;
                }
            }
        }
    }
    NameParts {
        side,
        part: ws.concat(),
    }
}

/// Part words that may follow a glued side letter.
const KNOWN_PARTS: [&str; 12] = [
    "foot", "ankle", "hand", "wrist", "leg", "thigh", "knee", "hip", "arm", "shoulder", "elbow",
    "toe",
];

/// The body part a name says, for the parts found by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    Foot,
    Hand,
    Head,
}

/// Which found-by-name part `name` is, with its side (the head has none).
pub fn part_of(name: &str) -> Option<(Part, Option<Side>)> {
    let p = name_parts(name);
    let part = match p.part.as_str() {
        "foot" | "ankle" => Part::Foot,
        "hand" | "wrist" => Part::Hand,
        "head" => Part::Head,
        _ => return None,
    };
    match (part, p.side) {
        (Part::Head, None) => Some((part, None)),
        (Part::Head, Some(_)) => None,
        (_, None) => None,
        (_, side) => Some((part, side)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn common_naming_schemes() {
        use Part::*;
        use Side::*;
        for (name, want) in [
            ("LeftFoot", Some((Foot, Some(Left)))),
            ("RightAnkle", Some((Foot, Some(Right)))),
            ("mixamorig:LeftFoot", Some((Foot, Some(Left)))),
            ("L_Foot", Some((Foot, Some(Left)))),
            ("foot_r", Some((Foot, Some(Right)))),
            ("Foot.L", Some((Foot, Some(Left)))),
            ("lFoot", Some((Foot, Some(Left)))),
            ("RFoot", Some((Foot, Some(Right)))),
            ("Bip01 L Foot", Some((Foot, Some(Left)))),
            ("lhand", Some((Hand, Some(Left)))),
            ("RightWrist", Some((Hand, Some(Right)))),
            ("Head", Some((Head, None))),
            ("mixamorig:Head", Some((Head, None))),
            ("LeftHandIndex1", None),
            ("LeftToeBase", None),
            ("J_Bip_L_Foot", Some((Foot, Some(Left)))),
            ("J_Bip_R_Hand", Some((Hand, Some(Right)))),
            ("J_Bip_C_Head", Some((Head, None))),
            ("J_Bip_L_UpperLeg", None),
            ("hand.L", Some((Hand, Some(Left)))),
            ("Hips", None),
            ("LHipJoint", None),
            ("Foot", None),
        ] {
            assert_eq!(part_of(name), want, "{name}");
        }
        assert_eq!(name_parts("LHipJoint").part, "hipjoint");
        assert_eq!(name_parts("LeftUpLeg").side, Some(Side::Left));
    }
}
