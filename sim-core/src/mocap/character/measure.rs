//! A biped skeleton's segment lengths, in file units and our axes (y up, left +x, facing
//! +z), each the mean of the left and right sides: the character is made symmetric.

use super::super::axes::Axes;
use super::super::parse::Bvh;
use super::super::rig::{Limb, Rig, Tip};
use super::super::skeleton::{ancestors, end_site, SkeletonPose};
use crate::error::Error;
use crate::math::Vec3;

/// Lengths of one skeleton (file units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measures {
    /// Half the distance between the hip joints.
    pub hip_half: f32,
    pub thigh: f32,
    pub shank: f32,
    /// Ankle to the foot's tip, along the ground (forward).
    pub foot_reach: f32,
    /// Height of the ankle above the foot's tip (the file's foot may be pitched).
    pub ankle_drop: f32,
    /// Hip joints to the neck's base, along up (the whole trunk).
    pub trunk: f32,
    /// Hip joints to the shoulders, along up.
    pub shoulder_rise: f32,
    pub shoulder_half: f32,
    pub upper_arm: f32,
    /// Elbow to the fingertips (the character's forearm box carries the hand).
    pub forearm: f32,
    /// Neck's base to the top of the head.
    pub head: f32,
    /// The BVH joint at the neck's base.
    pub neck_joint: usize,
}

/// Every point of joint `j`'s subtree: its joints and End Sites.
fn subtree_points(bvh: &Bvh, pose: &SkeletonPose, j: usize) -> Vec<Vec3> {
    (0..bvh.joints.len())
        .filter(|&k| ancestors(bvh, k).contains(&j))
        .flat_map(|k| [Some(pose.position[k]), end_site(bvh, pose, k)])
        .flatten()
        .collect()
}

/// The mean of a left and right length; an error naming the bone when one side is zero or
/// the two differ beyond a factor of 2 (a broken or misread skeleton, not a body).
fn pair(what: &str, names: [String; 2], lengths: [f32; 2], eps: f32) -> Result<f32, Error> {
    for k in 0..2 {
        let side = ["left", "right"][k];
        if lengths[k] < -eps {
            return Err(Error::invalid(
                format!("{side} {what} ({})", names[k]),
                "points backwards in the rest pose (given its left and right): are the left and right roles swapped?",
            ));
        }
        if lengths[k].is_nan() || lengths[k] <= eps {
            return Err(Error::invalid(
                format!("{side} {what} ({})", names[k]),
                "has zero length: the character needs a box along it",
            ));
        }
    }
    let ratio = lengths[0] / lengths[1];
    if !(0.5..=2.0).contains(&ratio) {
        return Err(Error::invalid(
            format!("{what} ({} / {})", names[0], names[1]),
            format!(
                "left is {:.3} and right {:.3} file units long: more than twice apart, the skeleton is not a symmetric biped",
                lengths[0], lengths[1]
            ),
        ));
    }
    Ok(0.5 * (lengths[0] + lengths[1]))
}

pub fn measure(bvh: &Bvh, rig: &Rig, rest: &SkeletonPose, axes: &Axes) -> Result<Measures, Error> {
    let p = |j: usize| axes.direction(rest.position[j]);
    let name = |j: usize| format!("\"{}\"", bvh.joints[j].name);
    let bone = |a: usize, b: usize| format!("{} to {}", name(a), name(b));
    let span = (p(rig.head) - p(rig.legs[0].end.top())).length();
    let eps = (span * 1e-3).max(1e-9);
    let both = |f: &dyn Fn(&Limb) -> (String, f32), what: &str, limbs: &[Limb; 2]| {
        let (l, r) = (f(&limbs[0]), f(&limbs[1]));
        pair(what, [l.0, r.0], [l.1, r.1], eps)
    };
    let seg = |a: usize, b: usize| (bone(a, b), (p(b) - p(a)).length());
    let thigh = both(&|l| seg(l.upper.top(), l.mid.top()), "thigh", &rig.legs)?;
    let shank = both(&|l| seg(l.mid.top(), l.end.top()), "shank", &rig.legs)?;
    let upper_arm = both(&|l| seg(l.upper.top(), l.mid.top()), "upper arm", &rig.arms)?;
    let fingertips = |l: &Limb| {
        let elbow = p(l.mid.top());
        let far = subtree_points(bvh, rest, l.end.top())
            .into_iter()
            .map(|q| (axes.direction(q) - elbow).length())
            .fold(0.0f32, f32::max);
        (bone(l.mid.top(), l.end.top()), far)
    };
    let forearm = both(&fingertips, "forearm and hand", &rig.arms)?;
    // The foot's tip: the furthest forward point below the ankle (toe joint or End Site).
    let tip = |l: &Limb| -> (String, Vec3) {
        let ankle = l.end.top();
        let points = match l.tip {
            Some(Tip::Joint { joint, .. }) => subtree_points(bvh, rest, joint),
            Some(Tip::EndSite { of }) => end_site(bvh, rest, of).into_iter().collect(),
            None => Vec::new(),
        };
        let best = points
            .into_iter()
            .map(|q| axes.direction(q))
            .max_by(|a, b| a.z.total_cmp(&b.z))
            .unwrap_or(p(ankle));
        (format!("{} to its toe", name(ankle)), best)
    };
    let reach = |l: &Limb| {
        let (n, t) = tip(l);
        (n, t.z - p(l.end.top()).z)
    };
    let foot_reach = both(&reach, "foot", &rig.legs)?;
    let drop = |l: &Limb| p(l.end.top()).y - tip(l).1.y;
    let ankle_drop = (0.5 * (drop(&rig.legs[0]) + drop(&rig.legs[1]))).max(0.0);
    let hips = [0, 1].map(|k| p(rig.legs[k].upper.top()));
    let hip_half = 0.5 * (hips[0].x - hips[1].x);
    if hip_half.is_nan() || hip_half <= eps {
        return Err(Error::invalid(
            format!(
                "hips ({} / {})",
                name(rig.legs[0].upper.top()),
                name(rig.legs[1].upper.top())
            ),
            "the left hip is not to the left of the right one in the rest pose",
        ));
    }
    let shoulders = [0, 1].map(|k| p(rig.arms[k].upper.top()));
    if shoulders[0].x - shoulders[1].x < -eps {
        // The legs set left and right: arms the other way round are a misread (or a
        // `roles` override that swapped one pair).
        return Err(Error::invalid(
            format!(
                "shoulders ({} / {})",
                name(rig.arms[0].upper.top()),
                name(rig.arms[1].upper.top())
            ),
            "the left arm is on the right of the right one, given the legs: the left and right of the hands and feet disagree",
        ));
    }
    let shoulder_half = 0.5 * (shoulders[0].x - shoulders[1].x).max(0.0);
    let hip_y = 0.5 * (hips[0].y + hips[1].y);
    let shoulder_rise = 0.5 * (shoulders[0].y + shoulders[1].y) - hip_y;
    // The neck's base: the first joint above the chest (towards the head) apart from it.
    let chest = p(rig.chest);
    let up: Vec<usize> = ancestors(bvh, rig.head);
    let below_head = up.iter().position(|&j| j == rig.chest).unwrap_or(0);
    let neck_joint = up[..below_head]
        .iter()
        .rev()
        .copied()
        .find(|&j| (p(j) - chest).length() > eps)
        .unwrap_or(rig.head);
    let neck_y = p(neck_joint).y;
    let top = subtree_points(bvh, rest, rig.head)
        .into_iter()
        .map(|q| axes.direction(q).y)
        .fold(f32::MIN, f32::max);
    let head = top - neck_y;
    let trunk = neck_y - hip_y;
    for (what, len, at) in [
        ("head", head, rig.head),
        ("trunk (hips to neck)", trunk, neck_joint),
    ] {
        if len.is_nan() || len <= eps {
            return Err(Error::invalid(
                format!("{what} ({})", name(at)),
                "has no height in the rest pose: the character needs a box along it",
            ));
        }
    }
    Ok(Measures {
        hip_half,
        thigh,
        shank,
        foot_reach,
        ankle_drop,
        trunk,
        shoulder_rise,
        shoulder_half,
        upper_arm,
        forearm,
        head,
        neck_joint,
    })
}

impl Measures {
    /// Every length times `s` (file units to metres).
    pub fn scaled(&self, s: f32) -> Measures {
        Measures {
            hip_half: self.hip_half * s,
            thigh: self.thigh * s,
            shank: self.shank * s,
            foot_reach: self.foot_reach * s,
            ankle_drop: self.ankle_drop * s,
            trunk: self.trunk * s,
            shoulder_rise: self.shoulder_rise * s,
            shoulder_half: self.shoulder_half * s,
            upper_arm: self.upper_arm * s,
            forearm: self.forearm * s,
            head: self.head * s,
            neck_joint: self.neck_joint,
        }
    }
}
