//! Computes `Sensors` from the world after a step.

use rapier3d::prelude::*;

use crate::character::CharacterDef;
use crate::control::heading::HeadingFrame;
use crate::physics::sensors::{FootContact, Sensors, LOOK_AHEAD};
use crate::physics::CharacterRef;

/// Index lookups computed once per character.
#[derive(Debug, Clone)]
pub struct SensorLayout {
    pub root: usize,
    /// Body index of each foot, in `def.feet` order.
    pub feet: Vec<usize>,
    pub masses: Vec<f32>,
    pub total_mass: f32,
}

impl SensorLayout {
    pub fn new(def: &CharacterDef) -> Self {
        let masses: Vec<f32> = def.bodies.iter().map(|b| b.mass).collect();
        Self {
            root: def.body_index(&def.root).expect("validated"),
            feet: def
                .feet
                .iter()
                .map(|f| def.body_index(f).expect("validated"))
                .collect(),
            total_mass: masses.iter().sum(),
            masses,
        }
    }
}

/// COM position and velocity of the whole character (world frame).
pub fn center_of_mass(world: CharacterRef<'_>, layout: &SensorLayout) -> (Vector, Vector) {
    let mut p = Vector::ZERO;
    let mut v = Vector::ZERO;
    for (i, &m) in layout.masses.iter().enumerate() {
        let b = world.body(i);
        p += b.center_of_mass() * m;
        v += b.linvel() * m;
    }
    (p / layout.total_mass, v / layout.total_mass)
}

/// Read every sensor. `stance_left` picks the stance foot; `torque` is the total joint torque
/// applied in the step just taken.
pub fn measure(
    world: CharacterRef<'_>,
    layout: &SensorLayout,
    stance_left: bool,
    time: f32,
    torque: f32,
) -> Sensors {
    let (com, com_vel) = center_of_mass(world, layout);
    let root = world.body(layout.root);
    let frame = HeadingFrame::from_root(*root.rotation(), root.translation());
    let mut feet = vec![FootContact::default(); layout.feet.len()];
    let mut cop_acc = vec![(Vector::ZERO, 0.0f32); layout.feet.len()];
    let mut bad_contact = false;
    let dt = world.dt();
    // Only this character's pairs with the ground (the plane and the terrain pieces, all on
    // one fixed body): contacts with other characters (or another's foot on this one) are
    // not ground contacts. A foot on a step's edge touches two pieces; its sums then follow
    // the contact graph's order, which is the same on every platform.
    for (body, &collider) in world.character.colliders.iter().enumerate() {
        let foot = layout.feet.iter().position(|&f| f == body);
        for pair in world.rapier.narrow_phase.contact_pairs_with(collider) {
            let is_first = pair.collider1 == collider;
            let other = if is_first {
                pair.collider2
            } else {
                pair.collider1
            };
            let Some(ground) = world.rapier.colliders.get(other) else {
                continue;
            };
            if ground.parent() != Some(world.ground_body) || !pair.has_any_active_contact() {
                continue;
            }
            let Some(k) = foot else {
                bad_contact = true;
                continue;
            };
            let sole = &world.rapier.colliders[collider];
            let mu = CoefficientCombineRule::combine(
                sole.friction(),
                ground.friction(),
                sole.friction_combine_rule(),
                ground.friction_combine_rule(),
            );
            let force = pair.total_impulse().length() / dt;
            feet[k].friction = if feet[k].in_contact {
                feet[k].friction.min(mu)
            } else {
                mu
            };
            feet[k].in_contact = true;
            feet[k].normal_force += force;
            // Centre of pressure: contact points weighted by their normal impulses.
            let pos = sole.position();
            for m in pair.manifolds().iter() {
                for c in &m.points {
                    let local = if is_first { c.local_p1 } else { c.local_p2 };
                    let w = c.data.impulse.abs();
                    cop_acc[k].0 += pos.transform_point(local) * w;
                    cop_acc[k].1 += w;
                }
            }
        }
    }
    let terrain = world.terrain;
    let normal_local = |n: Vector| -> [f32; 3] { frame.to_local(n).into() };
    let up = normal_local(Vector::Y);
    for (k, foot) in feet.iter_mut().enumerate() {
        let (sum, w) = cop_acc[k];
        let centre = world.body(layout.feet[k]).translation();
        let p = if w > 0.0 { sum / w } else { centre };
        foot.center_of_pressure = [p.x, p.y, p.z];
        foot.position = centre.into();
        (foot.ground_height, foot.ground_normal) = if terrain.is_flat() {
            (0.0, up)
        } else {
            // A foot on the ground stands where its sole touches (its contact points, a few
            // mm into the surface as rapier's contacts sink): on a step's edge its centre may
            // be over the lower tread while it stands on the upper one.
            let g = terrain.ground_at(centre.x, centre.z);
            let height = if w > 0.0 { p.y } else { g.height };
            (height, normal_local(g.normal))
        };
    }
    let stance = if stance_left {
        0
    } else {
        layout.feet.len().min(2).saturating_sub(1)
    };
    let stance_pos = layout
        .feet
        .get(stance)
        .map(|&f| world.body(f).translation())
        .unwrap_or(Vector::ZERO);
    let from_stance = frame.to_local(Vector::new(
        com.x - stance_pos.x,
        com.y,
        com.z - stance_pos.z,
    ));
    let vel_local = frame.to_local(com_vel);
    let swing = if layout.feet.len() == 2 {
        1 - stance
    } else {
        stance
    };
    let root_pos = root.translation();
    let (under_root, ahead) = if terrain.is_flat() || layout.feet.is_empty() {
        let g = terrain.ground_at(root_pos.x, root_pos.z);
        (g, g)
    } else {
        // Ahead of the swing foot or of the pelvis, whichever is further forward: early in a
        // swing the foot trails the pelvis and will land ahead of it, not ahead of itself.
        let foot = world.body(layout.feet[swing]).translation();
        let along = |p: Vector| frame.to_local(p - root_pos).z;
        let from = if along(foot) > 0.0 { foot } else { root_pos };
        let probe = from + frame.to_world(Vector::new(0.0, 0.0, LOOK_AHEAD));
        (
            terrain.ground_at(root_pos.x, root_pos.z),
            terrain.ground_at(probe.x, probe.z),
        )
    };
    Sensors {
        time,
        com: com.into(),
        com_velocity: com_vel.into(),
        com_velocity_local: vel_local.into(),
        com_from_stance_local: from_stance.into(),
        heading: crate::math::heading_angle(*root.rotation()),
        feet,
        bad_contact,
        fallen: false,
        total_torque: torque,
        root_height: root_pos.y - under_root.height,
        stance_left,
        ground_height: under_root.height,
        ground_normal: normal_local(under_root.normal),
        ahead_height: ahead.height,
        ahead_normal: normal_local(ahead.normal),
    }
}
