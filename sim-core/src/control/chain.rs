//! Joint chains and joint torques: the building blocks of the virtual-force controllers.

use rapier3d::prelude::*;

use crate::character::CharacterDef;
use crate::physics::{CharacterMut, CharacterRef};

/// The joints from a body up to (not including) a stationary ancestor, nearest first.
pub fn chain_to(def: &CharacterDef, from_body: usize, stop_body: usize) -> Vec<usize> {
    let mut out = Vec::new();
    let mut cur = from_body;
    while cur != stop_body {
        match def.parent_joint_of(cur) {
            Some(j) => {
                out.push(j);
                cur = def.body_index(&def.joints[j].parent).expect("validated");
            }
            None => break,
        }
    }
    out
}

/// World position of joint `j` (its anchor on the child body).
pub fn joint_position(world: CharacterRef<'_>, def: &CharacterDef, j: usize) -> Vector {
    let child = world.character.joints[j].child;
    let b = &world.rapier.bodies[child];
    let ci = def.body_index(&def.joints[j].child).expect("validated");
    let c = def.bodies[ci].center;
    let a = def.joints[j].anchor;
    let local = Vector::new(a[0] - c[0], a[1] - c[1], a[2] - c[2]);
    b.position().transform_point(local)
}

/// Apply an internal joint torque: `+tau` on the parent body, `-tau` on the child.
/// Returns its magnitude (for the total-torque sensor).
pub fn apply_joint_torque(world: &mut CharacterMut<'_>, j: usize, tau: Vector) -> f32 {
    let h = world.character.joints[j];
    world.rapier.bodies[h.parent].add_torque(tau, true);
    world.rapier.bodies[h.child].add_torque(-tau, true);
    tau.length()
}
