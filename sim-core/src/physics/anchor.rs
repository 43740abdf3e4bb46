//! Static friction for the feet. rapier's friction works on velocities only, so under the
//! steady joint forces of standing a loaded foot creeps a few millimetres per second (it
//! walked 9 cm in 40 s in `graphs/stand.json` with a wide stance). While a foot stays on the
//! ground, two anchor springs (heel and toe) hold it where it landed, each limited to its
//! share of the Coulomb friction bound mu * N; beyond that bound the anchor slides with the
//! foot, as kinetic friction would.

use rapier3d::prelude::*;

use crate::physics::CharacterMut;

/// Spring (N/m) and damper (N s/m) of one anchor; 1 mm of creep meets 10 N.
const STIFFNESS: f32 = 1.0e4;
const DAMPING: f32 = 200.0;

/// One foot's anchors: body-local points and where on the ground they are held.
#[derive(Debug, Clone, Default)]
pub struct FootAnchor {
    held: Option<[(Vector, Vector); 2]>,
}

impl FootAnchor {
    /// Apply the anchor forces for this step. `normal` is the foot's ground force from the
    /// last step (0 when not touching), `half` its box half extents, `mu` the friction bound.
    pub fn apply(
        &mut self,
        world: &mut CharacterMut<'_>,
        body: usize,
        half: [f32; 3],
        normal: f32,
        mu: f32,
    ) {
        if normal <= 1.0 {
            self.held = None;
            return;
        }
        let h = world.character.bodies[body];
        let rb = &world.rapier.bodies[h];
        let locals = [
            Vector::new(0.0, -half[1], -half[2] * 0.8),
            Vector::new(0.0, -half[1], half[2] * 0.8),
        ];
        let held = self
            .held
            .get_or_insert_with(|| locals.map(|l| (l, rb.position().transform_point(l))));
        let limit = mu * normal * 0.5;
        let mut forces = [(Vector::ZERO, Vector::ZERO); 2];
        for (k, (local, anchor)) in held.iter_mut().enumerate() {
            let p = rb.position().transform_point(*local);
            let v = rb.velocity_at_point(p);
            let mut f = (*anchor - p) * STIFFNESS - v * DAMPING;
            f.y = 0.0;
            if f.length() > limit {
                // Sliding: the anchor follows so the spring stays at the friction bound.
                f = f.normalize() * limit;
                let mut offset = *anchor - p;
                offset.y = 0.0;
                if offset.length() > limit / STIFFNESS {
                    *anchor = p + offset.normalize() * (limit / STIFFNESS);
                }
            }
            forces[k] = (f, p);
        }
        let rb = &mut world.rapier.bodies[h];
        for (f, p) in forces {
            rb.add_force_at_point(f, p, true);
        }
    }
}
