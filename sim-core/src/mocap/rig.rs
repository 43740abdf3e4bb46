//! Which BVH joints play which part of a biped, found from the rest pose: the limb ends and
//! the head by name (`names`), everything else by walking up the skeleton from them. A joint
//! that sits where its parent sits (a zero offset, like CMU's `LHipJoint` or Mixamo twist
//! joints) belongs to the same place; the knee is the next place above the foot, the hip the
//! one above that, the pelvis the joint where both legs meet, the chest where both arms meet.

use super::names::{part_of, Part, Side};
use super::parse::Bvh;
use super::skeleton::{ancestors, SkeletonPose};
use crate::error::Error;
use crate::math::Vec3;

/// A three-place limb (hip-knee-ankle or shoulder-elbow-wrist). Each place has its topmost
/// joint (its position) and its deepest joint on the chain (whose rotation carries the link
/// below the place).
#[derive(Debug, Clone, PartialEq)]
pub struct Limb {
    pub upper: Place,
    pub mid: Place,
    pub end: Place,
    /// Where the foot points (toe joint or End Site) and the joint whose rotation carries it.
    pub tip: Option<Tip>,
}

/// Joints at one spot of a chain, topmost first.
#[derive(Debug, Clone, PartialEq)]
pub struct Place {
    pub joints: Vec<usize>,
}

impl Place {
    pub fn top(&self) -> usize {
        self.joints[0]
    }
    pub fn deepest(&self) -> usize {
        *self.joints.last().expect("a place has joints")
    }
}

/// The point a foot points at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tip {
    /// A child joint below the ankle (the toe).
    Joint { joint: usize, carried_by: usize },
    /// The End Site of a joint at the ankle.
    EndSite { of: usize },
}

/// The biped found in a BVH skeleton.
#[derive(Debug, Clone, PartialEq)]
pub struct Rig {
    pub pelvis: usize,
    /// Joint whose rotation stands for the lower back (None: halfway pelvis to chest).
    pub lower_back: Option<usize>,
    pub chest: usize,
    pub head: usize,
    /// Left, right.
    pub legs: [Limb; 2],
    pub arms: [Limb; 2],
}

/// Joints a caller names for the found-by-name roles (`character-from --role`), overriding
/// the names; `None` leaves a role to the name heuristics.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pinned {
    /// Left, right.
    pub feet: [Option<usize>; 2],
    pub hands: [Option<usize>; 2],
    pub head: Option<usize>,
}

fn find_named(bvh: &Bvh, part: Part, side: Option<Side>) -> Option<usize> {
    // The topmost match: "LeftFoot" rather than a deeper "LeftFootRoll" of the same name.
    let depth = |j: usize| ancestors(bvh, j).len();
    (0..bvh.joints.len())
        .filter(|&j| part_of(&bvh.joints[j].name) == Some((part, side)))
        .min_by_key(|&j| depth(j))
}

/// Groups of joints at the same rest position along the chain from `end` to the root.
fn places(bvh: &Bvh, rest: &SkeletonPose, end: usize, eps: f32) -> Vec<Place> {
    let mut out: Vec<Place> = Vec::new();
    let mut last: Option<Vec3> = None;
    for j in ancestors(bvh, end) {
        let p = rest.position[j];
        match (last, out.last_mut()) {
            (Some(q), Some(place)) if (p - q).length() <= eps => place.joints.insert(0, j),
            _ => out.push(Place { joints: vec![j] }),
        }
        last = Some(p);
    }
    out
}

fn limb(bvh: &Bvh, rest: &SkeletonPose, end: usize, eps: f32, what: &str) -> Result<Limb, Error> {
    let mut ps = places(bvh, rest, end, eps);
    if ps.len() < 4 {
        // Joints at one spot count once: name them, a zero-length bone is the likely cause.
        let same: Vec<String> = ps
            .iter()
            .filter(|p| p.joints.len() > 1)
            .map(|p| {
                let names: Vec<_> = p
                    .joints
                    .iter()
                    .map(|&j| format!("\"{}\"", bvh.joints[j].name))
                    .collect();
                names.join(" = ")
            })
            .collect();
        let hint = if same.is_empty() {
            String::new()
        } else {
            format!(
                " (joints at the same spot count as one: {}, a zero-length bone)",
                same.join(", ")
            )
        };
        return Err(Error::parse(format!(
            "{what} (joint \"{}\"): fewer than three joints above it; a biped's leg or arm needs a hip, knee and ankle (shoulder, elbow, wrist){hint}",
            bvh.joints[end].name
        )));
    }
    // The end place also holds zero-offset joints below the named one.
    let mut end_place = ps.remove(0);
    let mut deepest = end_place.deepest();
    loop {
        let same: Vec<usize> = bvh
            .children(deepest)
            .filter(|&c| (rest.position[c] - rest.position[end]).length() <= eps)
            .collect();
        match same.first() {
            Some(&c) => {
                end_place.joints.push(c);
                deepest = c;
            }
            None => break,
        }
    }
    // The toe: the child furthest from the ankle, or the End Site.
    let tip = bvh
        .children(deepest)
        .max_by(|&a, &b| {
            let da = (rest.position[a] - rest.position[end]).length();
            let db = (rest.position[b] - rest.position[end]).length();
            da.total_cmp(&db)
        })
        .map(|joint| Tip::Joint {
            joint,
            carried_by: deepest,
        })
        .or(bvh.joints[deepest]
            .end_site
            .filter(|o| Vec3::from(*o).length() > eps)
            .map(|_| Tip::EndSite { of: deepest }));
    Ok(Limb {
        end: end_place,
        mid: ps.remove(0),
        upper: ps.remove(0),
        tip,
    })
}

/// Lowest common ancestor of two joints.
fn common_ancestor(bvh: &Bvh, a: usize, b: usize) -> usize {
    let up_a = ancestors(bvh, a);
    ancestors(bvh, b)
        .into_iter()
        .find(|j| up_a.contains(j))
        .unwrap_or(0)
}

/// Find the biped in `bvh` (rest pose `rest`), or say clearly why it is not one.
pub fn find_rig(bvh: &Bvh, rest: &SkeletonPose) -> Result<Rig, Error> {
    find_rig_pinned(bvh, rest, &Pinned::default())
}

/// [`find_rig`] with some roles' joints given rather than found by name.
pub fn find_rig_pinned(bvh: &Bvh, rest: &SkeletonPose, pinned: &Pinned) -> Result<Rig, Error> {
    let size = rest
        .position
        .iter()
        .map(|p| (*p - rest.position[0]).length())
        .fold(0.0f32, f32::max);
    let eps = (size * 1e-4).max(1e-6);
    let names: Vec<&str> = bvh.joints.iter().map(|j| j.name.as_str()).collect();
    let listing = || {
        let mut s = names
            .iter()
            .take(40)
            .copied()
            .collect::<Vec<_>>()
            .join(", ");
        if names.len() > 40 {
            s.push_str(", ...");
        }
        s
    };
    let feet = [
        pinned.feet[0].or_else(|| find_named(bvh, Part::Foot, Some(Side::Left))),
        pinned.feet[1].or_else(|| find_named(bvh, Part::Foot, Some(Side::Right))),
    ];
    let (Some(lf), Some(rf)) = (feet[0], feet[1]) else {
        let found = feet.iter().flatten().count();
        return Err(Error::parse(format!(
            "not a biped: found {found} of the two legs (no joint named like LeftFoot / LeftAnkle / L_Foot / foot.L for {}); joints: {}",
            if feet[0].is_none() { "the left leg" } else { "the right leg" },
            listing()
        )));
    };
    let legs = [
        limb(bvh, rest, lf, eps, "left leg")?,
        limb(bvh, rest, rf, eps, "right leg")?,
    ];
    let pelvis = common_ancestor(bvh, legs[0].upper.top(), legs[1].upper.top());
    let head = pinned
        .head
        .or_else(|| find_named(bvh, Part::Head, None))
        .ok_or_else(|| {
            Error::parse(format!(
                "no head: expected a joint named Head; joints: {}",
                listing()
            ))
        })?;
    let hands = [
        pinned.hands[0].or_else(|| find_named(bvh, Part::Hand, Some(Side::Left))),
        pinned.hands[1].or_else(|| find_named(bvh, Part::Hand, Some(Side::Right))),
    ];
    let (Some(lh), Some(rh)) = (hands[0], hands[1]) else {
        return Err(Error::parse(format!(
            "found the legs but not both arms (no joint named like LeftHand / LeftWrist / L_Hand for {}); joints: {}",
            if hands[0].is_none() { "the left arm" } else { "the right arm" },
            listing()
        )));
    };
    let arms = [
        limb(bvh, rest, lh, eps, "left arm")?,
        limb(bvh, rest, rh, eps, "right arm")?,
    ];
    let chest = common_ancestor(bvh, arms[0].upper.top(), arms[1].upper.top());
    let spine = ancestors(bvh, chest);
    let Some(at) = spine.iter().position(|&j| j == pelvis) else {
        return Err(Error::parse(format!(
            "the arms (meeting at \"{}\") do not hang below the pelvis (\"{}\", where the legs meet)",
            names[chest], names[pelvis]
        )));
    };
    if !ancestors(bvh, head).contains(&chest) {
        return Err(Error::parse(format!(
            "the head (\"{}\") is not above the chest (\"{}\", where the arms meet)",
            names[head], names[chest]
        )));
    }
    // Joints strictly between the pelvis and the chest, lowest first.
    let between: Vec<usize> = spine[1..at].iter().rev().copied().collect();
    let lower_back = between.get(between.len().saturating_sub(1) / 2).copied();
    Ok(Rig {
        pelvis,
        lower_back,
        chest,
        head,
        legs,
        arms,
    })
}

impl Rig {
    /// Every BVH joint the rig reads, with the part of our character it drives.
    pub fn mapped(&self) -> Vec<(usize, &'static str)> {
        let mut out = vec![
            (self.pelvis, "pelvis"),
            (self.chest, "torso"),
            (self.head, "head"),
        ];
        if let Some(j) = self.lower_back {
            out.push((j, "lowerback"));
        }
        let parts = [
            ["left_hip", "left_knee", "left_ankle"],
            ["right_hip", "right_knee", "right_ankle"],
            ["left_shoulder", "left_elbow", "left_wrist (forearm)"],
            ["right_shoulder", "right_elbow", "right_wrist (forearm)"],
        ];
        for (l, names) in self.legs.iter().chain(self.arms.iter()).zip(parts) {
            for (place, name) in [&l.upper, &l.mid, &l.end].into_iter().zip(names) {
                for &j in &place.joints {
                    out.push((j, name));
                }
            }
            if let Some(Tip::Joint { joint, .. }) = l.tip {
                if name_is_leg(names[0]) {
                    out.push((joint, "toe (foot direction)"));
                }
            }
        }
        out.sort_by_key(|m| m.0);
        out.dedup_by_key(|m| m.0);
        out
    }
}

fn name_is_leg(n: &str) -> bool {
    n.ends_with("hip")
}
