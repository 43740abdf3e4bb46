//! Balance by virtual forces (section 4.2): a virtual force on the COM that brings its floor
//! projection over a point of the support polygon (set by the toe-heel and stance-swing
//! ratios) and tracks a desired COM velocity, turned into stance-leg joint torques by the
//! Jacobian transpose (tau_i = (com - x_i) x F for each joint from the foot up to the pelvis);
//! and a virtual torque on the root (torso orientation) distributed to the stance hip(s).

use rapier3d::prelude::*;

use crate::character::CharacterDef;
use crate::control::chain::{apply_joint_torque, chain_to, joint_position};
use crate::control::heading::HeadingFrame;
use crate::control::targets::ControlTargets;
use crate::math::{canonical, quat_from_angles};
use crate::physics::measure::SensorLayout;
use crate::physics::{CharacterMut, CharacterRef};

/// Largest horizontal COM virtual force (N); beyond it the feet would slip or tip anyway.
const MAX_COM_FORCE: f32 = 500.0;
/// Largest root (torso) virtual torque (N m).
const MAX_ROOT_TORQUE: f32 = 600.0;
/// A stance foot pressing on the ground with less than this (N) counts as in the air.
const MIN_STANCE_LOAD: f32 = 1.0;

/// Cached joint chains of the legs.
#[derive(Debug, Clone)]
pub struct Balance {
    /// For each foot: ankle, knee, hip joint indices (foot up to the root).
    leg_chains: Vec<Vec<usize>>,
    /// Half extents of each foot box.
    foot_half: Vec<[f32; 3]>,
    /// Half the lateral distance between the feet at rest.
    half_width: f32,
    /// The COM goal (floor point) and virtual force of the last step, for display.
    pub last_target: Option<Vector>,
    pub last_force: Vector,
}

impl Balance {
    pub fn new(def: &CharacterDef, layout: &SensorLayout) -> Self {
        let leg_chains = layout
            .feet
            .iter()
            .map(|&f| chain_to(def, f, layout.root))
            .collect();
        let foot_half = layout
            .feet
            .iter()
            .map(|&f| {
                let s = def.bodies[f].size;
                [s[0] * 0.5, s[1] * 0.5, s[2] * 0.5]
            })
            .collect();
        let half_width = match layout.feet.as_slice() {
            [a, b, ..] => (def.bodies[*a].center[0] - def.bodies[*b].center[0]).abs() * 0.5,
            _ => 0.0,
        };
        Self {
            leg_chains,
            foot_half,
            half_width,
            last_target: None,
            last_force: Vector::ZERO,
        }
    }

    /// Limit a horizontal COM force to what the support can deliver: the zero-moment point it
    /// implies, `com - (h / g) * F / M`, must stay inside the supporting feet's soles (shrunk
    /// by a margin). More force than that only rolls the feet over their edges.
    fn zmp_limit(
        &self,
        world: CharacterRef<'_>,
        layout: &SensorLayout,
        stance: &[usize],
        frame: &HeadingFrame,
        com: Vector,
        f: Vector,
    ) -> Vector {
        const MARGIN: f32 = 1.0;
        let (mut lo, mut hi) = (Vector::splat(f32::MAX), Vector::splat(f32::MIN));
        for &k in stance {
            let b = world.body(layout.feet[k]);
            let h = self.foot_half[k];
            for (sx, sz) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)] {
                let corner = b
                    .position()
                    .transform_point(Vector::new(sx * h[0], -h[1], sz * h[2]));
                let c = frame.to_local(corner - frame.origin);
                lo = lo.min(c);
                hi = hi.max(c);
            }
        }
        let mid = (lo + hi) * 0.5;
        let half = (hi - lo) * 0.5 * MARGIN;
        let c = frame.to_local(com - frame.origin);
        let height = c.y.max(0.3);
        let scale = height / (9.81 * layout.total_mass);
        let fl = frame.to_local(f);
        // zmp = c - scale * F  =>  F = (c - zmp) / scale, with zmp clamped to the support.
        let zx = (c.x - scale * fl.x).clamp(mid.x - half.x, mid.x + half.x);
        let zz = (c.z - scale * fl.z).clamp(mid.z - half.z, mid.z + half.z);
        frame.to_world(Vector::new((c.x - zx) / scale, 0.0, (c.z - zz) / scale))
    }

    /// The desired COM floor point (world) for the current stance and ratios.
    pub fn support_point(
        &self,
        world: CharacterRef<'_>,
        layout: &SensorLayout,
        t: &ControlTargets,
        frame: &HeadingFrame,
    ) -> Vector {
        let foot_point = |k: usize| -> Vector {
            let b = world.body(layout.feet[k]);
            let h = self.foot_half[k];
            // Toe-heel ratio 0 puts the point at the heel, 1 at the toe (along the foot's z).
            let along = (t.toe_heel_ratio.clamp(0.0, 1.0) * 2.0 - 1.0) * h[2];
            b.position().transform_point(Vector::new(0.0, -h[1], along))
        };
        if layout.feet.len() < 2 {
            return foot_point(0);
        }
        // In the heading frame: x lateral (left), z forward.
        let local = |p: Vector| frame.to_local(p - frame.origin);
        let (l, r) = (local(foot_point(0)), local(foot_point(1)));
        let (stance, k, sign) = if t.stance_left {
            (l, 0, 1.0)
        } else {
            (r, 1, -1.0)
        };
        let ratio = t.stance_swing_ratio.clamp(0.0, 1.0);
        let edge = stance.x + sign * self.foot_half[k][0];
        // Sideways, stance-swing ratio 1 is the stance foot's outer edge; 0 is the midpoint
        // between the feet in double support, and in single support half the rest stance
        // width inwards of the stance foot (where the midpoint would be).
        let inner = if t.double_support {
            (l.x + r.x) * 0.5
        } else {
            stance.x - sign * self.half_width
        };
        let x = inner + (edge - inner) * ratio;
        // Forward: the toe-heel point of the stance foot, or of both feet in double support.
        let z = if t.double_support {
            (l.z + r.z) * 0.5
        } else {
            stance.z
        };
        frame.point_to_world(Vector::new(x, 0.0, z))
    }

    /// Add the balance torques for this step; returns the sum of torque magnitudes applied.
    pub fn apply(
        &mut self,
        world: &mut CharacterMut<'_>,
        def: &CharacterDef,
        layout: &SensorLayout,
        t: &ControlTargets,
        com: Vector,
        com_vel: Vector,
        foot_force: &[f32],
    ) -> f32 {
        let g = &t.gains;
        let root = world.body(layout.root);
        let frame = HeadingFrame::from_root(*root.rotation(), root.translation());
        let root_rot = *root.rotation();
        let root_angvel = root.angvel();
        let mut total = 0.0;
        let stance_legs: Vec<usize> = if t.double_support || layout.feet.len() < 2 {
            (0..layout.feet.len()).collect()
        } else {
            vec![if t.stance_left { 0 } else { 1 }]
        };
        // Only a stance foot on the ground can push against it: a torque sent through a leg
        // whose foot is in the air just spins that leg (and flings it up when a push makes
        // the stance switch before the foot lands). Grounded stance legs share equally.
        let grounded: Vec<bool> = stance_legs
            .iter()
            .map(|&k| foot_force.get(k).is_some_and(|&f| f > MIN_STANCE_LOAD))
            .collect();
        let n = grounded.iter().filter(|&&g| g).count();
        if n == 0 {
            self.last_target = None;
            self.last_force = Vector::ZERO;
            return 0.0;
        }
        let shares: Vec<f32> = grounded
            .iter()
            .map(|&g| if g { 1.0 / n as f32 } else { 0.0 })
            .collect();

        if g.com_kp > 0.0 || g.com_kd > 0.0 || g.com_velocity > 0.0 {
            let target = self.support_point(world.view(), layout, t, &frame);
            let v_des = frame.to_world(Vector::from(t.com_velocity));
            let mut f =
                (target - com) * g.com_kp - com_vel * g.com_kd + (v_des - com_vel) * g.com_velocity;
            f.y = 0.0;
            f *= layout.total_mass;
            if f.length() > MAX_COM_FORCE {
                f = f.normalize() * MAX_COM_FORCE;
            }
            f = self.zmp_limit(world.view(), layout, &stance_legs, &frame, com, f);
            self.last_target = Some(target);
            self.last_force = f;
            for (&leg, &share) in stance_legs.iter().zip(&shares) {
                for &j in &self.leg_chains[leg] {
                    let x = joint_position(world.view(), def, j);
                    // The joint torque that moves the COM as F would: the leg chain's upper
                    // part is the joint's parent, the grounded foot its child side.
                    let tau = (com - x).cross(f * share);
                    total += apply_joint_torque(world, j, tau);
                }
            }
        }

        if g.torso_kp > 0.0 || g.torso_kd > 0.0 {
            let desired = frame.rotation * quat_from_angles(t.root_rotation.unwrap_or([0.0; 3]));
            let err = canonical(desired * root_rot.inverse());
            let (axis, angle) = err.to_axis_angle();
            let mut tau = axis * angle * g.torso_kp - root_angvel * g.torso_kd;
            if tau.length() > MAX_ROOT_TORQUE {
                tau = tau.normalize() * MAX_ROOT_TORQUE;
            }
            // The root has no actuated parent: the stance hip(s) apply it (pelvis is their parent).
            for (&leg, &share) in stance_legs.iter().zip(&shares) {
                if let Some(&hip) = self.leg_chains[leg].last() {
                    total += apply_joint_torque(world, hip, tau * share);
                }
            }
        }
        total
    }
}
