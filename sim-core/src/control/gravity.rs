//! Gravity compensation (section 4.2): for each compensated joint, the torque that cancels
//! the moment of gravity on everything below it, so tracking gains can stay low. Applied to
//! the upper body, and to the swing leg in single support.

use rapier3d::prelude::*;

use crate::character::CharacterDef;
use crate::control::chain::{apply_joint_torque, chain_to, joint_position};
use crate::control::targets::ControlTargets;
use crate::physics::measure::SensorLayout;
use crate::physics::CharacterMut;

/// Subtrees and which joints are compensated.
#[derive(Debug, Clone)]
pub struct GravityComp {
    /// For each joint: the bodies below it.
    subtree: Vec<Vec<usize>>,
    upper_body: Vec<usize>,
    /// For each foot: its leg joints.
    legs: Vec<Vec<usize>>,
}

impl GravityComp {
    pub fn new(def: &CharacterDef, layout: &SensorLayout) -> Self {
        let subtree = (0..def.joints.len())
            .map(|j| {
                let child = def.body_index(&def.joints[j].child).expect("validated");
                (0..def.bodies.len())
                    .filter(|&b| b == child || chain_to(def, b, layout.root).contains(&j))
                    .collect()
            })
            .collect();
        let legs: Vec<Vec<usize>> = layout
            .feet
            .iter()
            .map(|&f| chain_to(def, f, layout.root))
            .collect();
        let upper_body = (0..def.joints.len())
            .filter(|j| !legs.iter().any(|l| l.contains(j)))
            .collect();
        Self {
            subtree,
            upper_body,
            legs,
        }
    }

    /// Add the compensation torques, scaled by `gains.gravity_comp`; returns their sum.
    pub fn apply(
        &self,
        world: &mut CharacterMut<'_>,
        def: &CharacterDef,
        t: &ControlTargets,
        gravity: Vector,
    ) -> f32 {
        let k = t.gains.gravity_comp;
        if k == 0.0 {
            return 0.0;
        }
        let mut joints: Vec<usize> = self.upper_body.clone();
        if !t.double_support && self.legs.len() >= 2 {
            joints.extend(&self.legs[if t.stance_left { 1 } else { 0 }]);
        }
        let mut total = 0.0;
        for j in joints {
            let x = joint_position(world.view(), def, j);
            let mut moment = Vector::ZERO;
            for &b in &self.subtree[j] {
                let body = world.body(b);
                moment += (body.center_of_mass() - x).cross(gravity * def.bodies[b].mass);
            }
            // Cancel gravity's moment on the child side: child += -moment.
            total += apply_joint_torque(world, j, moment * k);
        }
        total
    }
}
