//! Root position virtual force (section 4.2, applied to the root): a force on the pelvis
//! towards its position goal, F = M (kp (goal - root) - kd (v_root - v_feet)), made by the
//! joints of the planted legs (Jacobian transpose: tau_j = (root - x_j) x F, shared by the
//! legs). Tracking the IK pose by PD alone lags a fast root trajectory such as a jump's
//! push-off; this term drives the root itself. The torques are internal, so only the ground
//! can change the character's momentum; in the air the force just reshapes the legs, and the
//! velocity is taken relative to the feet for that reason.

use rapier3d::prelude::*;

use crate::character::CharacterDef;
use crate::control::chain::{apply_joint_torque, joint_position};
use crate::control::effectors::Effectors;
use crate::control::targets::ControlTargets;
use crate::physics::CharacterMut;

/// Largest root virtual force (N): about three body weights, a strong two-legged push.
pub const MAX_ROOT_FORCE: f32 = 2000.0;
/// Largest downward root force as a share of the weight (the feet must stay loaded).
const MAX_PULL_DOWN: f32 = 0.5;
/// Horizontal force per newton of load on the feet (below the ground's friction of 0.9).
const FRICTION: f32 = 0.6;

/// Add the root force's joint torques for this step; returns the sum of their magnitudes.
pub fn apply(
    world: &mut CharacterMut<'_>,
    def: &CharacterDef,
    targets: &ControlTargets,
    effectors: &Effectors,
    root: usize,
    total_mass: f32,
) -> f32 {
    let g = &targets.gains;
    if g.root_kp <= 0.0 && g.root_kd <= 0.0 {
        return 0.0;
    }
    let Some((goal, legs)) = effectors.root_goal() else {
        return 0.0;
    };
    if legs.is_empty() {
        return 0.0;
    }
    let r = world.body(root);
    let p = r.translation();
    let mut feet_vel = Vector::ZERO;
    for &l in legs {
        if let Some(&ankle) = effectors.chain(l).first() {
            let foot = world.character.joints[ankle].child;
            feet_vel += world.rapier.bodies[foot].linvel() / legs.len() as f32;
        }
    }
    let mut f = ((goal - p) * g.root_kp - (r.linvel() - feet_vel) * g.root_kd) * total_mass;
    if f.length() > MAX_ROOT_FORCE {
        f = f.normalize() * MAX_ROOT_FORCE;
    }
    // The ground only pushes: pulling the root down by more than part of the weight would
    // lift the feet, and sideways the force is bounded by friction on what is left.
    let weight = total_mass * 9.81;
    f.y = f.y.max(-MAX_PULL_DOWN * weight);
    let horizontal = Vector::new(f.x, 0.0, f.z);
    let bound = FRICTION * (weight + f.y);
    if horizontal.length() > bound {
        let h = horizontal.normalize() * bound;
        f = Vector::new(h.x, f.y, h.z);
    }
    let share = f / legs.len() as f32;
    let mut total = 0.0;
    for &l in legs {
        for &j in effectors.chain(l) {
            let x = joint_position(world.view(), def, j);
            // As for the COM force: the leg's upper side is each joint's parent.
            total += apply_joint_torque(world, j, (p - x).cross(share));
        }
    }
    total
}
