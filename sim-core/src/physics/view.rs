//! One character of a world: the shared rapier world seen through that character's handles.
//! Sensors and controllers work on these views, so one world can hold many characters (a
//! crowd) and each controller still only ever touches its own bodies.

use rapier3d::prelude::*;

use crate::character::{BuiltCharacter, CharacterDef};
use crate::error::Error;

use super::terrain::Terrain;
use super::world::{vec3_text, PhysicsSettings};

/// Read access to one character and the world it is in.
#[derive(Clone, Copy)]
pub struct CharacterRef<'w> {
    pub rapier: &'w PhysicsWorld,
    pub character: &'w BuiltCharacter,
    /// The body of the ground plane and the terrain (contacts with anything else are not
    /// ground contacts).
    pub ground_body: RigidBodyHandle,
    pub terrain: &'w Terrain,
    pub settings: &'w PhysicsSettings,
}

/// Write access to one character's bodies and joints in a shared world.
pub struct CharacterMut<'w> {
    pub rapier: &'w mut PhysicsWorld,
    pub character: &'w BuiltCharacter,
    pub ground_body: RigidBodyHandle,
    pub terrain: &'w Terrain,
    pub settings: &'w PhysicsSettings,
}

impl<'w> CharacterRef<'w> {
    /// Time step in seconds.
    pub fn dt(&self) -> f32 {
        self.rapier.integration_parameters.dt
    }

    /// Body `i` of this character (definition order).
    pub fn body(&self, i: usize) -> &'w RigidBody {
        &self.rapier.bodies[self.character.bodies[i]]
    }

    /// Append the world pose of every body: 7 floats each (px, py, pz, qx, qy, qz, qw), in
    /// body order.
    pub fn append_poses(&self, out: &mut Vec<f32>) {
        for &h in &self.character.bodies {
            let b = &self.rapier.bodies[h];
            let p = b.translation();
            let q = b.rotation();
            out.extend_from_slice(&[p.x, p.y, p.z, q.x, q.y, q.z, q.w]);
        }
    }

    /// Every force and torque put on the bodies this step must be finite: a non-finite one
    /// (an infinite gain, a NaN from a controller) would be quarantined by rapier, which
    /// silently freezes the body instead of failing.
    pub fn check_forces(&self, def: &CharacterDef) -> Result<(), Error> {
        for (i, &h) in self.character.bodies.iter().enumerate() {
            let b = &self.rapier.bodies[h];
            let (f, t) = (b.user_force(), b.user_torque());
            if !(f.is_finite() && t.is_finite()) {
                return Err(Error::BlowUp(format!(
                    "body \"{}\" was given a non-finite force {} or torque {} (a gain or a push out of range?)",
                    def.bodies[i].name,
                    vec3_text(f),
                    vec3_text(t)
                )));
            }
        }
        Ok(())
    }
}

impl CharacterMut<'_> {
    /// The same character, read only.
    pub fn view(&self) -> CharacterRef<'_> {
        CharacterRef {
            rapier: self.rapier,
            character: self.character,
            ground_body: self.ground_body,
            terrain: self.terrain,
            settings: self.settings,
        }
    }

    pub fn dt(&self) -> f32 {
        self.rapier.integration_parameters.dt
    }

    /// Body `i` of this character (definition order).
    pub fn body(&self, i: usize) -> &RigidBody {
        &self.rapier.bodies[self.character.bodies[i]]
    }

    /// Clear the forces and torques accumulated for the previous step.
    pub fn reset_forces(&mut self) {
        for &h in &self.character.bodies {
            let b = &mut self.rapier.bodies[h];
            b.reset_forces(false);
            b.reset_torques(false);
        }
    }

    /// Add a force (world frame, N) at the centre of mass of body `i`.
    pub fn add_force(&mut self, i: usize, f: Vector) {
        self.rapier.bodies[self.character.bodies[i]].add_force(f, true);
    }
}
