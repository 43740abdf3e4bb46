//! The rapier world holding the ground and one character; stepping and blow-up detection.

use rapier3d::prelude::*;

use crate::character::{BodyPose, BuiltCharacter, CharacterDef};
use crate::error::Error;

/// Physics settings (from the graph file's `settings`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicsSettings {
    /// Physics steps per second (the paper: 1200).
    pub hz: f32,
    /// rapier's `num_solver_iterations` (substeps per step).
    pub solver_iterations: usize,
    /// Ground friction coefficient (combined with the character's by rapier's average rule).
    pub ground_friction: f32,
    /// Contact penetration tolerated before correction (m).
    pub contact_allowed_error: f32,
    /// Stiffness of ground contacts as a natural frequency (Hz).
    pub contact_hz: f32,
}

impl Default for PhysicsSettings {
    fn default() -> Self {
        Self {
            hz: 1200.0,
            solver_iterations: 4,
            ground_friction: 0.9,
            contact_allowed_error: 0.005,
            contact_hz: 60.0,
        }
    }
}

/// Speed above which a body is taken to have blown up (m/s); nothing in human motion is near.
const BLOW_UP_SPEED: f32 = 200.0;

/// One rapier world with the ground plane and a built character.
pub struct World {
    pub rapier: PhysicsWorld,
    pub ground: ColliderHandle,
    pub character: BuiltCharacter,
    pub settings: PhysicsSettings,
}

impl World {
    /// A fresh world with the character in its rest pose, feet on the ground.
    /// With `pose`, the character starts in that pose instead.
    pub fn new(def: &CharacterDef, settings: PhysicsSettings, pose: Option<&[BodyPose]>) -> Self {
        let mut rapier = PhysicsWorld::new();
        rapier.integration_parameters.dt = 1.0 / settings.hz;
        rapier.integration_parameters.num_solver_iterations = settings.solver_iterations.max(1);
        let ip = &mut rapier.integration_parameters;
        ip.normalized_allowed_linear_error = settings.contact_allowed_error;
        ip.static_contact_softness.natural_frequency = settings.contact_hz;
        // Contact recycling freezes contact points while a pair moves < 5 cm: a standing foot
        // then never refreshes its manifold and the character slowly slides and yaws.
        ip.contact_recycling = false;
        // The ground: the half-space y <= 0.
        let ground_body = rapier.insert_body(RigidBodyBuilder::fixed().build());
        let ground = rapier.insert_collider(
            ColliderBuilder::new(SharedShape::halfspace(Vector::Y))
                .friction(settings.ground_friction)
                .collision_groups(InteractionGroups::new(
                    crate::character::GROUND_GROUP,
                    crate::character::CHARACTER_GROUP,
                    InteractionTestMode::And,
                ))
                .build(),
            Some(ground_body),
        );
        let character = BuiltCharacter::build(def, &mut rapier, pose);
        World {
            rapier,
            ground,
            character,
            settings,
        }
    }

    /// Time step in seconds.
    pub fn dt(&self) -> f32 {
        self.rapier.integration_parameters.dt
    }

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

    /// Advance one step, then check that every body is finite and not running away, and that
    /// rapier quarantined nothing (it rolls a non-finite body back and disables it, so its
    /// pose alone never shows the blow-up).
    pub fn step(&mut self, def: &CharacterDef) -> Result<(), Error> {
        self.rapier.step();
        let name_of = |h: RigidBodyHandle| {
            self.character
                .bodies
                .iter()
                .position(|&b| b == h)
                .map_or_else(|| "ground".to_string(), |i| def.bodies[i].name.clone())
        };
        let q = self.rapier.quarantine();
        if !q.is_empty() {
            let bodies: Vec<String> = q
                .bodies()
                .iter()
                .map(|&h| format!("\"{}\"", name_of(h)))
                .collect();
            let what = if bodies.is_empty() {
                format!("{} collider(s)", q.colliders().len())
            } else {
                format!("body {}", bodies.join(", "))
            };
            return Err(Error::BlowUp(format!(
                "{what} went non-finite (NaN or infinite) and was stopped by the physics engine"
            )));
        }
        for (i, &h) in self.character.bodies.iter().enumerate() {
            let b = &self.rapier.bodies[h];
            let p = b.translation();
            let v = b.linvel();
            let w = b.angvel();
            let finite =
                p.is_finite() && v.is_finite() && w.is_finite() && b.rotation().is_finite();
            if !finite || v.length() > BLOW_UP_SPEED {
                return Err(Error::BlowUp(format!(
                    "body \"{}\" reached position {}, velocity {} m/s",
                    def.bodies[i].name,
                    vec3_text(p),
                    vec3_text(v)
                )));
            }
        }
        Ok(())
    }
}

/// A vector for a message: a few digits each, never a 300-digit number.
fn vec3_text(v: Vector) -> String {
    let n = |x: f32| {
        if x.is_finite() && x.abs() < 1e6 {
            format!("{x:.3}")
        } else {
            format!("{x:.3e}")
        }
    };
    format!("({}, {}, {})", n(v.x), n(v.y), n(v.z))
}
