//! 4x4 affine matrices as glTF writes them (column-major, f64 for the products down a deep
//! hierarchy): a node's local transform, products, inverses.

pub type Mat = [[f64; 4]; 4];

pub const IDENTITY: Mat = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

pub fn from_f32(m: [[f32; 4]; 4]) -> Mat {
    m.map(|c| c.map(f64::from))
}

/// `a * b` (column-major: column `c` of the product is `a` applied to column `c` of `b`).
pub fn mul(a: &Mat, b: &Mat) -> Mat {
    let mut out = [[0.0; 4]; 4];
    for (c, col) in out.iter_mut().enumerate() {
        for (r, v) in col.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    out
}

/// The translation column.
pub fn translation(m: &Mat) -> [f64; 3] {
    [m[3][0], m[3][1], m[3][2]]
}

/// The inverse of an affine matrix, None when its 3x3 part is singular (or not finite).
pub fn inverse(m: &Mat) -> Option<Mat> {
    let a = |r: usize, c: usize| m[c][r];
    let cof =
        |r0: usize, r1: usize, c0: usize, c1: usize| a(r0, c0) * a(r1, c1) - a(r0, c1) * a(r1, c0);
    let det = a(0, 0) * cof(1, 2, 1, 2) - a(0, 1) * cof(1, 2, 0, 2) + a(0, 2) * cof(1, 2, 0, 1);
    let scale = (0..3)
        .map(|c| (0..3).map(|r| a(r, c).abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if !det.is_finite() || det.abs() <= 1e-12 * scale * scale * scale {
        return None;
    }
    // inv[r][c] (row r, column c) = cofactor(c, r) / det.
    let inv = [
        [cof(1, 2, 1, 2), -cof(0, 2, 1, 2), cof(0, 1, 1, 2)],
        [-cof(1, 2, 0, 2), cof(0, 2, 0, 2), -cof(0, 1, 0, 2)],
        [cof(1, 2, 0, 1), -cof(0, 2, 0, 1), cof(0, 1, 0, 1)],
    ]
    .map(|row| row.map(|v| v / det));
    let t = translation(m);
    let mut out = IDENTITY;
    for r in 0..3 {
        for c in 0..3 {
            out[c][r] = inv[r][c];
        }
        out[3][r] = -(0..3).map(|k| inv[r][k] * t[k]).sum::<f64>();
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_undoes_a_scaled_rotated_translated_matrix() {
        // 90 degrees about z, scale 0.01, then a translation.
        let m: Mat = [
            [0.0, 0.01, 0.0, 0.0],
            [-0.01, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.01, 0.0],
            [1.0, 2.0, 3.0, 1.0],
        ];
        let p = mul(&inverse(&m).unwrap(), &m);
        for c in 0..4 {
            for r in 0..4 {
                assert!((p[c][r] - IDENTITY[c][r]).abs() < 1e-12, "{p:?}");
            }
        }
        let mut flat = m;
        flat[2][2] = 0.0;
        assert!(inverse(&flat).is_none());
    }
}
