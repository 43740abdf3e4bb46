//! The world's static terrain as shapes, built once per model from a [`WorldDef`]: rapier
//! gets them as fixed colliders (`World`), and the core asks them where the ground is under
//! a point (the terrain sensors, the height of the character frame, a starting pose lifted
//! onto the terrain). A vertical ray is cast against each piece whose footprint holds the
//! point: a direct cast, so it answers before the first physics step too, and the same on
//! every platform (no broad-phase state).

use std::sync::Arc;

use rapier3d::prelude::*;

use crate::character::{BodyPose, CharacterDef};
use crate::math::Quat;
use crate::world::WorldDef;

/// One static piece (a box or a heightfield) where it lies.
pub struct Piece {
    pub shape: SharedShape,
    pub pose: Pose,
    pub friction: f32,
    /// Its footprint on the x-z plane: `[min x, min z, max x, max z]`.
    footprint: [f32; 4],
}

/// The ground under a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundPoint {
    /// Height of the terrain's top surface (m; 0 on the ground plane).
    pub height: f32,
    /// Its upward unit normal.
    pub normal: Vector,
    /// Friction coefficient of the surface.
    pub friction: f32,
}

/// The pieces of one world and its ground plane's friction.
pub struct Terrain {
    pieces: Vec<Piece>,
    ground_friction: f32,
    /// Above every piece: where the rays start (m).
    top: f32,
}

impl Terrain {
    /// The shapes of `world`.
    pub fn new(world: &WorldDef) -> Self {
        let mut pieces = Vec::with_capacity(world.boxes.len() + world.heightfields.len());
        for b in &world.boxes {
            let [rx, ry, rz] = b.rotation;
            // three.js Euler 'XYZ': the matrix Rx * Ry * Rz.
            let rotation =
                Quat::from_rotation_x(rx) * Quat::from_rotation_y(ry) * Quat::from_rotation_z(rz);
            let half = Vector::from(b.size) * 0.5;
            let pose = Pose::from_parts(Vector::from(b.position), rotation);
            pieces.push(Piece::new(
                SharedShape::cuboid(half.x, half.y, half.z),
                pose,
                b.friction,
            ));
        }
        for h in &world.heightfields {
            let (rows, cols) = (h.heights.len(), h.heights[0].len());
            // parry's grid is column-major with rows along z and columns along x.
            let mut data = vec![0.0; rows * cols];
            for (i, row) in h.heights.iter().enumerate() {
                for (j, &y) in row.iter().enumerate() {
                    data[i + j * rows] = y;
                }
            }
            let scale = Vector::new(h.size[0], 1.0, h.size[1]);
            let shape = SharedShape::heightfield(Array2::new(rows, cols, data), scale);
            let pose = Pose::from_translation(Vector::from(h.position));
            pieces.push(Piece::new(shape, pose, h.friction));
        }
        let top = pieces
            .iter()
            .map(|p| p.shape.compute_aabb(&p.pose).maxs.y)
            .fold(0.0f32, f32::max);
        Terrain {
            pieces,
            ground_friction: world.ground_friction,
            top,
        }
    }

    /// The flat world's terrain: nothing on the ground plane.
    pub fn flat() -> Arc<Terrain> {
        Arc::new(Terrain::new(&WorldDef::flat()))
    }

    /// Nothing but the ground plane.
    pub fn is_flat(&self) -> bool {
        self.pieces.is_empty()
    }

    pub fn pieces(&self) -> &[Piece] {
        &self.pieces
    }

    /// The highest surface under (x, z): the ground plane unless a piece rises above it there.
    /// On the plane the answer is exactly height 0 and normal +y.
    pub fn ground_at(&self, x: f32, z: f32) -> GroundPoint {
        let mut best = GroundPoint {
            height: 0.0,
            normal: Vector::Y,
            friction: self.ground_friction,
        };
        if self.pieces.is_empty() {
            return best;
        }
        let start = self.top + 1.0;
        let ray = Ray::new(Vector::new(x, start, z), -Vector::Y);
        for p in &self.pieces {
            let [x0, z0, x1, z1] = p.footprint;
            if x < x0 || x > x1 || z < z0 || z > z1 {
                continue;
            }
            let Some(hit) = p.shape.cast_ray_and_get_normal(&p.pose, &ray, start, true) else {
                continue;
            };
            let height = start - hit.time_of_impact;
            if height > best.height {
                let n = if hit.normal.y < 0.0 {
                    -hit.normal
                } else {
                    hit.normal
                };
                best = GroundPoint {
                    height,
                    normal: n,
                    friction: p.friction,
                };
            }
        }
        best
    }

    /// How far to raise `poses` so that no corner of any body is below the terrain under it
    /// (0 when none is): a pose standing on y = 0 then stands on the terrain.
    pub fn lift(&self, def: &CharacterDef, poses: &[BodyPose]) -> f32 {
        if self.pieces.is_empty() {
            return 0.0;
        }
        let mut lift = 0.0f32;
        for (b, p) in def.bodies.iter().zip(poses) {
            let h = Vector::from(b.size) * 0.5;
            for k in 0..8 {
                let sign = |bit: usize| if k & bit == 0 { -1.0 } else { 1.0 };
                let local = Vector::new(sign(1) * h.x, sign(2) * h.y, sign(4) * h.z);
                let c = p.position + p.rotation * local;
                lift = lift.max(self.ground_at(c.x, c.z).height - c.y);
            }
        }
        lift
    }
}

impl Piece {
    fn new(shape: SharedShape, pose: Pose, friction: f32) -> Self {
        let aabb = shape.compute_aabb(&pose);
        Piece {
            footprint: [aabb.mins.x, aabb.mins.z, aabb.maxs.x, aabb.maxs.z],
            shape,
            pose,
            friction,
        }
    }
}
