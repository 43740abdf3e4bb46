//! Analytic two-link IK (hip-knee-ankle, shoulder-elbow-wrist) for the end-effector channels.
//!
//! The limb hangs along -y at rest and its middle hinge bends about the limb's own x axis.
//! `bend_sign` says which way: +1 for a knee (the lower link rotates +x, the knee points
//! forward), -1 for an elbow (the lower link rotates -x, the elbow points back).

use crate::math::{Quat, Vec3};

/// A solved limb: rotation of the upper link in the reference frame the positions were given
/// in, and the hinge angle of the middle joint (about x).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimbSolution {
    pub upper: Quat,
    pub hinge: f32,
    /// Whether the goal was within reach (otherwise the limb points at it, stretched).
    pub reached: bool,
}

/// Solve a two-link limb with links `l1`, `l2` from `root` to `goal`. `lateral` is the
/// direction the limb's x axis should stay closest to (the character's left).
pub fn solve_two_link(
    root: Vec3,
    goal: Vec3,
    l1: f32,
    l2: f32,
    bend_sign: f32,
    lateral: Vec3,
) -> LimbSolution {
    let d_vec = goal - root;
    let max = (l1 + l2) * 0.9999;
    let min = (l1 - l2).abs() + 1e-4;
    let raw = d_vec.length();
    let reached = raw <= max && raw >= min;
    let d = raw.clamp(min, max);
    let u = if raw > 1e-6 {
        d_vec / raw
    } else {
        Vec3::new(0.0, -1.0, 0.0)
    };
    // Law of cosines: interior angle at the middle joint, and the upper link's angle off u.
    let cos_mid = ((l1 * l1 + l2 * l2 - d * d) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let hinge = (std::f32::consts::PI - libm::acosf(cos_mid)) * bend_sign;
    let cos_up = ((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d)).clamp(-1.0, 1.0);
    let alpha = libm::acosf(cos_up);
    // Frame of the limb pointing along u: y up the limb (-u), x as close to `lateral` as can be.
    let y = -u;
    let mut x = lateral - y * lateral.dot(y);
    if x.length_squared() < 1e-8 {
        x = Vec3::new(0.0, 0.0, 1.0).cross(y);
    }
    let x = x.normalize();
    let z = x.cross(y);
    let frame = Quat::from_mat3(&rapier3d::math::Matrix::from_cols(x, y, z));
    // Swing the upper link away from u so the middle joint bends the chosen way.
    let upper = frame * Quat::from_rotation_x(-alpha * bend_sign);
    LimbSolution {
        upper: upper.normalize(),
        hinge,
        reached,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Forward kinematics of the same limb model.
    fn end_point(root: Vec3, s: &LimbSolution, l1: f32, l2: f32) -> Vec3 {
        let mid = root + s.upper * Vec3::new(0.0, -l1, 0.0);
        let lower = s.upper * Quat::from_rotation_x(s.hinge);
        mid + lower * Vec3::new(0.0, -l2, 0.0)
    }

    #[test]
    fn reaches_goals_in_front_behind_and_aside() {
        let root = Vec3::new(0.09, 0.925, 0.0);
        for goal in [
            Vec3::new(0.09, 0.2, 0.3),
            Vec3::new(0.15, 0.5, -0.2),
            Vec3::new(0.3, 0.4, 0.1),
            Vec3::new(0.09, 0.7, 0.35),
        ] {
            let s = solve_two_link(root, goal, 0.42, 0.43, 1.0, Vec3::X);
            assert!(s.reached);
            let e = end_point(root, &s, 0.42, 0.43);
            assert!((e - goal).length() < 1e-3, "goal {goal:?} got {e:?}");
            assert!(s.hinge >= 0.0, "knee bends forward");
        }
    }

    #[test]
    fn knee_points_forward_and_elbow_back() {
        let root = Vec3::new(0.0, 1.0, 0.0);
        let goal = Vec3::new(0.0, 0.3, 0.0);
        let knee = solve_two_link(root, goal, 0.42, 0.43, 1.0, Vec3::X);
        let mid = root + knee.upper * Vec3::new(0.0, -0.42, 0.0);
        assert!(mid.z > 0.05, "knee forward: {mid:?}");
        let elbow = solve_two_link(root, goal, 0.42, 0.43, -1.0, Vec3::X);
        let mid = root + elbow.upper * Vec3::new(0.0, -0.42, 0.0);
        assert!(mid.z < -0.05, "elbow back: {mid:?}");
        assert!(elbow.hinge <= 0.0);
    }

    #[test]
    fn out_of_reach_points_at_the_goal() {
        let root = Vec3::ZERO;
        let goal = Vec3::new(0.0, -3.0, 1.0);
        let s = solve_two_link(root, goal, 0.42, 0.43, 1.0, Vec3::X);
        assert!(!s.reached);
        let e = end_point(root, &s, 0.42, 0.43);
        let dir = (e - root).normalize();
        assert!(dir.dot(goal.normalize()) > 0.999);
        assert!(s.hinge.abs() < 0.05);
    }
}
