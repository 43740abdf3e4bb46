//! Blending the targets of two controllers: numbers linearly, and what cannot be halfway
//! (a stance foot, a tracking frame, a goal that one side leaves off) from the side with
//! the larger weight.

use crate::control::ControlTargets;

/// `cur` becomes `old * (1 - w) + cur * w`.
pub(super) fn blend(cur: &mut ControlTargets, old: &ControlTargets, w: f32) {
    let mix = |a: f32, b: f32| a + (b - a) * w;
    let mix3 = |a: [f32; 3], b: [f32; 3]| [mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2])];
    let pick = |a: Option<[f32; 3]>, b: Option<[f32; 3]>| match (a, b) {
        (Some(a), Some(b)) => Some(mix3(a, b)),
        _ if w < 0.5 => a,
        _ => b,
    };
    for (c, o) in cur.joints.iter_mut().zip(&old.joints) {
        c.angle = mix3(o.angle, c.angle);
        c.offset = mix3(o.offset, c.offset);
        c.stiffness = mix(o.stiffness, c.stiffness);
        if w < 0.5 {
            c.frame = o.frame;
        }
    }
    cur.stiffness = mix(old.stiffness, cur.stiffness);
    if w < 0.5 {
        cur.stance_left = old.stance_left;
        cur.double_support = old.double_support;
    }
    cur.com_velocity = mix3(old.com_velocity, cur.com_velocity);
    cur.toe_heel_ratio = mix(old.toe_heel_ratio, cur.toe_heel_ratio);
    cur.stance_swing_ratio = mix(old.stance_swing_ratio, cur.stance_swing_ratio);
    for (c, o) in cur.effectors.iter_mut().zip(&old.effectors) {
        c.position = pick(o.position, c.position);
        c.rotation = pick(o.rotation, c.rotation);
    }
    cur.root_rotation = pick(old.root_rotation, cur.root_rotation);
    cur.root_position = pick(old.root_position, cur.root_position);
    for i in 0..crate::control::VirtualForceGains::NAMES.len() {
        let o = *old.gains.get(i);
        let c = cur.gains.get_mut(i);
        *c = mix(o, *c);
    }
}

/// The weight of the new controller `elapsed` seconds into a blend of `length`: smooth
/// (zero slope at both ends), 1 for a blend of length 0.
pub(super) fn weight(elapsed: f32, length: f32) -> f32 {
    if !(length > 0.0) {
        return 1.0;
    }
    let x = (elapsed / length).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halfway_numbers_mix_and_switches_follow_the_heavier_side() {
        let mut old = ControlTargets::rest(2);
        old.joints[0].angle = [1.0, 0.0, 0.0];
        old.stance_left = true;
        old.root_position = Some([0.0, 1.0, 0.0]);
        let mut cur = ControlTargets::rest(2);
        cur.joints[0].angle = [0.0, 0.0, 2.0];
        cur.stance_left = false;
        let mut early = cur.clone();
        blend(&mut early, &old, 0.25);
        assert_eq!(early.joints[0].angle, [0.75, 0.0, 0.5]);
        assert!(early.stance_left);
        assert_eq!(early.root_position, Some([0.0, 1.0, 0.0]));
        let mut late = cur.clone();
        blend(&mut late, &old, 0.75);
        assert!(!late.stance_left);
        assert_eq!(late.root_position, None);
        let mut done = cur.clone();
        blend(&mut done, &old, 1.0);
        assert_eq!(done, cur);
    }

    #[test]
    fn the_weight_is_smooth_and_ends_at_one() {
        assert_eq!(weight(0.0, 0.5), 0.0);
        assert_eq!(weight(0.25, 0.5), 0.5);
        assert_eq!(weight(0.5, 0.5), 1.0);
        assert_eq!(weight(9.0, 0.5), 1.0);
        assert_eq!(weight(0.0, 0.0), 1.0);
    }
}
