//! The rapier world holding the ground, the terrain and its characters; stepping and
//! blow-up detection.

use std::sync::Arc;

use rapier3d::prelude::*;

use crate::character::{BodyPose, BuiltCharacter, CharacterDef};
use crate::error::Error;

use super::terrain::Terrain;
use super::view::{CharacterMut, CharacterRef};

/// Physics settings (from the graph file's `settings`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicsSettings {
    /// Physics steps per second (the paper: 1200).
    pub hz: f32,
    /// rapier's `num_solver_iterations` (substeps per step).
    pub solver_iterations: usize,
    /// Ground plane friction coefficient (the world's). Every terrain collider combines its
    /// friction with a body's by rapier's `Min` rule, so ice is slippery for any sole.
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

/// One rapier world with the ground plane, the world's terrain and its characters (one for a
/// [`crate::sim::Simulation`], many for a [`crate::sim::Crowd`]). Characters collide with the
/// terrain and with each other; each is reached through [`World::character`] /
/// [`World::character_mut`].
pub struct World {
    pub rapier: PhysicsWorld,
    /// The ground plane's collider.
    pub ground: ColliderHandle,
    /// The fixed body carrying the ground plane and every terrain piece: a contact with a
    /// collider of this body is a contact with the ground.
    pub ground_body: RigidBodyHandle,
    pub terrain: Arc<Terrain>,
    pub characters: Vec<BuiltCharacter>,
    pub settings: PhysicsSettings,
}

impl World {
    /// A fresh world with one character in its rest pose, feet on the ground.
    /// With `pose`, the character starts in that pose instead.
    pub fn new(
        def: &CharacterDef,
        settings: PhysicsSettings,
        terrain: &Arc<Terrain>,
        pose: Option<&[BodyPose]>,
    ) -> Self {
        let mut world = Self::empty(settings, terrain);
        world.add_character(def, pose, Vector::ZERO);
        world
    }

    /// A world with the ground, the terrain and no character.
    pub fn empty(settings: PhysicsSettings, terrain: &Arc<Terrain>) -> Self {
        let mut rapier = PhysicsWorld::new();
        rapier.integration_parameters.dt = 1.0 / settings.hz;
        rapier.integration_parameters.num_solver_iterations = settings.solver_iterations.max(1);
        let ip = &mut rapier.integration_parameters;
        ip.normalized_allowed_linear_error = settings.contact_allowed_error;
        ip.static_contact_softness.natural_frequency = settings.contact_hz;
        // Contact recycling freezes contact points while a pair moves < 5 cm: a standing foot
        // then never refreshes its manifold and the character slowly slides and yaws.
        ip.contact_recycling = false;
        // The ground: the half-space y <= 0, then the terrain's pieces on the same fixed body.
        let ground_body = rapier.insert_body(RigidBodyBuilder::fixed().build());
        let ground_collider = |shape: SharedShape, friction: f32| {
            ColliderBuilder::new(shape)
                .friction(friction)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .collision_groups(InteractionGroups::new(
                    crate::character::GROUND_GROUP,
                    crate::character::CHARACTER_GROUP,
                    InteractionTestMode::And,
                ))
        };
        let ground = rapier.insert_collider(
            ground_collider(SharedShape::halfspace(Vector::Y), settings.ground_friction).build(),
            Some(ground_body),
        );
        for p in terrain.pieces() {
            let c = ground_collider(p.shape.clone(), p.friction)
                .position(p.pose)
                .build();
            rapier.insert_collider(c, Some(ground_body));
        }
        World {
            rapier,
            ground,
            ground_body,
            terrain: terrain.clone(),
            characters: Vec::new(),
            settings,
        }
    }

    /// Add a character in `pose` (or at rest), moved by `offset` (m, world frame); returns
    /// its index. Its bodies collide with the ground and every other character's.
    pub fn add_character(
        &mut self,
        def: &CharacterDef,
        pose: Option<&[BodyPose]>,
        offset: Vector,
    ) -> usize {
        // No offset: the poses are used exactly as given (adding zero could flip a -0.0).
        let moved: Option<Vec<BodyPose>> = (offset != Vector::ZERO).then(|| {
            (0..def.bodies.len())
                .map(|i| match pose.and_then(|p| p.get(i)) {
                    Some(p) => BodyPose {
                        position: p.position + offset,
                        rotation: p.rotation,
                    },
                    None => BodyPose {
                        position: Vector::from(def.bodies[i].center) + offset,
                        rotation: Rotation::IDENTITY,
                    },
                })
                .collect()
        });
        let pose = moved.as_deref().or(pose);
        let lifted = self.lifted(def, pose);
        let pose = lifted.as_deref().or(pose);
        let built = BuiltCharacter::build(def, &mut self.rapier, pose);
        self.characters.push(built);
        self.characters.len() - 1
    }

    /// `pose` (or the rest pose) raised onto the terrain under it; `None` when it needs no
    /// lift (always on flat ground, so those poses are used exactly as given).
    fn lifted(&self, def: &CharacterDef, pose: Option<&[BodyPose]>) -> Option<Vec<BodyPose>> {
        if self.terrain.is_flat() {
            return None;
        }
        let base: Vec<BodyPose> = (0..def.bodies.len())
            .map(|i| match pose.and_then(|p| p.get(i)) {
                Some(p) => *p,
                None => BodyPose {
                    position: Vector::from(def.bodies[i].center),
                    rotation: Rotation::IDENTITY,
                },
            })
            .collect();
        let lift = self.terrain.lift(def, &base);
        (lift > 0.0).then(|| {
            base.into_iter()
                .map(|mut p| {
                    p.position.y += lift;
                    p
                })
                .collect()
        })
    }

    /// Time step in seconds.
    pub fn dt(&self) -> f32 {
        self.rapier.integration_parameters.dt
    }

    /// Character `k`, read only.
    pub fn character(&self, k: usize) -> CharacterRef<'_> {
        CharacterRef {
            rapier: &self.rapier,
            character: &self.characters[k],
            ground_body: self.ground_body,
            terrain: &self.terrain,
            settings: &self.settings,
        }
    }

    /// Character `k`, to put forces on.
    pub fn character_mut(&mut self, k: usize) -> CharacterMut<'_> {
        CharacterMut {
            rapier: &mut self.rapier,
            character: &self.characters[k],
            ground_body: self.ground_body,
            terrain: &self.terrain,
            settings: &self.settings,
        }
    }

    /// Body `i` of the first character: the only one in a single simulation's world.
    pub fn body(&self, i: usize) -> &RigidBody {
        &self.rapier.bodies[self.characters[0].bodies[i]]
    }

    /// Advance one step, then check that every body is finite and not running away, and that
    /// rapier quarantined nothing (it rolls a non-finite body back and disables it, so its
    /// pose alone never shows the blow-up). Every character is built from `def` (for the
    /// names in messages); with several, the message starts with the character's index.
    pub fn step(&mut self, def: &CharacterDef) -> Result<(), Error> {
        self.rapier.step();
        let many = self.characters.len() > 1;
        let name = |k: usize, i: usize| {
            if many {
                format!("character {k} body \"{}\"", def.bodies[i].name)
            } else {
                format!("body \"{}\"", def.bodies[i].name)
            }
        };
        let name_of = |h: RigidBodyHandle| {
            self.characters
                .iter()
                .enumerate()
                .find_map(|(k, c)| c.bodies.iter().position(|&b| b == h).map(|i| (k, i)))
                .map_or_else(
                    || "\"ground\"".to_string(),
                    |(k, i)| {
                        if many {
                            format!("character {k} \"{}\"", def.bodies[i].name)
                        } else {
                            format!("\"{}\"", def.bodies[i].name)
                        }
                    },
                )
        };
        let q = self.rapier.quarantine();
        if !q.is_empty() {
            let bodies: Vec<String> = q.bodies().iter().map(|&h| name_of(h)).collect();
            let what = if bodies.is_empty() {
                format!("{} collider(s)", q.colliders().len())
            } else {
                format!("body {}", bodies.join(", "))
            };
            return Err(Error::BlowUp(format!(
                "{what} went non-finite (NaN or infinite) and was stopped by the physics engine"
            )));
        }
        for (k, c) in self.characters.iter().enumerate() {
            for (i, &h) in c.bodies.iter().enumerate() {
                let b = &self.rapier.bodies[h];
                let p = b.translation();
                let v = b.linvel();
                let w = b.angvel();
                let finite =
                    p.is_finite() && v.is_finite() && w.is_finite() && b.rotation().is_finite();
                if !finite || v.length() > BLOW_UP_SPEED {
                    return Err(Error::BlowUp(format!(
                        "{} reached position {}, velocity {} m/s",
                        name(k, i),
                        vec3_text(p),
                        vec3_text(v)
                    )));
                }
            }
        }
        Ok(())
    }
}

/// A copy of the world to go on from later (a tracking search starts many rollouts from one
/// moment). Everything that carries over between steps is copied: bodies, colliders, joints,
/// islands, broad phase, and the narrow phase with its contact manifolds (their warm-start
/// impulses). The pipelines hold only workspace buffers (rapier's docs), so fresh ones give
/// the same next step.
impl Clone for World {
    fn clone(&self) -> Self {
        let r = &self.rapier;
        let rapier = PhysicsWorld {
            gravity: r.gravity,
            integration_parameters: r.integration_parameters,
            physics_pipeline: PhysicsPipeline::new(),
            collision_pipeline: CollisionPipeline::new(),
            islands: r.islands.clone(),
            broad_phase: r.broad_phase.clone(),
            narrow_phase: r.narrow_phase.clone(),
            bodies: r.bodies.clone(),
            colliders: r.colliders.clone(),
            impulse_joints: r.impulse_joints.clone(),
            multibody_joints: r.multibody_joints.clone(),
            soft_bodies: r.soft_bodies.clone(),
            ccd_solver: CCDSolver::new(),
        };
        World {
            rapier,
            ground: self.ground,
            ground_body: self.ground_body,
            terrain: self.terrain.clone(),
            characters: self.characters.clone(),
            settings: self.settings,
        }
    }
}

/// A vector for a message: a few digits each, never a 300-digit number.
pub(super) fn vec3_text(v: Vector) -> String {
    let n = |x: f32| {
        if x.is_finite() && x.abs() < 1e6 {
            format!("{x:.3}")
        } else {
            format!("{x:.3e}")
        }
    };
    format!("({}, {}, {})", n(v.x), n(v.y), n(v.z))
}
