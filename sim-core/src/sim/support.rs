//! The support polygon on the floor: the convex hull of the soles of the feet on the ground,
//! and how far a point is inside it.

/// Convex hull (counter-clockwise, no repeated end point) of floor points `(x, z)`.
pub fn convex_hull(points: &[[f32; 2]]) -> Vec<[f32; 2]> {
    let mut p: Vec<[f32; 2]> = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f32; 2], a: [f32; 2], b: [f32; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    // Andrew's monotone chain: lower hull, then upper hull.
    let mut hull: Vec<[f32; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f32; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// Signed distance (m) from `q` to the edge of a counter-clockwise convex polygon: positive
/// inside, negative outside. A polygon of fewer than 3 points has no inside.
pub fn inside_margin(polygon: &[[f32; 2]], q: [f32; 2]) -> f32 {
    if polygon.len() < 3 {
        let nearest = polygon
            .iter()
            .map(|p| {
                let (dx, dz) = (p[0] - q[0], p[1] - q[1]);
                (dx * dx + dz * dz).sqrt()
            })
            .fold(f32::INFINITY, f32::min);
        return -nearest;
    }
    let mut margin = f32::INFINITY;
    let mut outside = 0.0f32;
    for i in 0..polygon.len() {
        let a = polygon[i];
        let b = polygon[(i + 1) % polygon.len()];
        let (ex, ez) = (b[0] - a[0], b[1] - a[1]);
        let len = (ex * ex + ez * ez).sqrt().max(1e-9);
        // Distance to the edge's line, positive on its left (the inside).
        let d = (ex * (q[1] - a[1]) - ez * (q[0] - a[0])) / len;
        margin = margin.min(d);
        if d < 0.0 {
            // Outside: the distance to the nearest point of this edge segment.
            let t = (((q[0] - a[0]) * ex + (q[1] - a[1]) * ez) / (len * len)).clamp(0.0, 1.0);
            let (px, pz) = (a[0] + t * ex - q[0], a[1] + t * ez - q[1]);
            let seg = (px * px + pz * pz).sqrt();
            outside = if outside == 0.0 {
                seg
            } else {
                outside.min(seg)
            };
        }
    }
    if margin >= 0.0 {
        margin
    } else {
        -outside
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_hull_and_margins() {
        let pts = [
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.5],
            [1.0, 0.0],
        ];
        let h = convex_hull(&pts);
        assert_eq!(h.len(), 4);
        assert!((inside_margin(&h, [0.5, 0.5]) - 0.5).abs() < 1e-6);
        assert!((inside_margin(&h, [0.9, 0.5]) - 0.1).abs() < 1e-6);
        assert!((inside_margin(&h, [1.5, 0.5]) + 0.5).abs() < 1e-6);
        // Off a corner: the distance to the corner.
        assert!((inside_margin(&h, [2.0, 2.0]) + 2f32.sqrt()).abs() < 1e-6);
    }

    #[test]
    fn degenerate_polygons_have_no_inside() {
        assert!(inside_margin(&[], [0.0, 0.0]) < 0.0);
        assert!(inside_margin(&convex_hull(&[[0.0, 0.0], [1.0, 0.0]]), [0.5, 0.0]) <= 0.0);
    }
}
