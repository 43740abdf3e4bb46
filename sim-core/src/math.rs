//! Small rotation helpers shared by the controllers (glam types re-exported by rapier).

pub use rapier3d::math::{Rotation as Quat, Vector as Vec3};

/// Joint-angle convention of the whole project: `q = Rz(z) * Ry(y) * Rx(x)`.
pub fn quat_from_angles(a: [f32; 3]) -> Quat {
    Quat::from_rotation_z(a[2]) * Quat::from_rotation_y(a[1]) * Quat::from_rotation_x(a[0])
}

/// Inverse of [`quat_from_angles`] (angles in (-pi, pi]; y clamped to [-pi/2, pi/2]).
pub fn angles_from_quat(q: Quat) -> [f32; 3] {
    // R = Rz Ry Rx: r20 = -sin(y), r21 = cos(y) sin(x), r22 = cos(y) cos(x),
    // r10 = cos(y) sin(z), r00 = cos(y) cos(z).
    let m = rapier3d::math::Matrix::from_quat(q);
    let r20 = m.x_axis.z;
    let r21 = m.y_axis.z;
    let r22 = m.z_axis.z;
    let r10 = m.x_axis.y;
    let r00 = m.x_axis.x;
    let y = libm::asinf((-r20).clamp(-1.0, 1.0));
    let x = libm::atan2f(r21, r22);
    let z = libm::atan2f(r10, r00);
    [x, y, z]
}

/// Canonical form with a non-negative scalar part, so that `imag` measures the short way round.
pub fn canonical(q: Quat) -> Quat {
    if q.w < 0.0 {
        -q
    } else {
        q
    }
}

/// The coordinate rapier's joint motor measures on rotation axis `axis`: `2 asin(imag[axis])`.
/// Driving all three to these values reproduces `q` exactly.
pub fn motor_coordinates(q: Quat) -> [f32; 3] {
    let q = canonical(q);
    let c = |v: f32| 2.0 * libm::asinf(v.clamp(-1.0, 1.0));
    [c(q.x), c(q.y), c(q.z)]
}

/// Twist of `q` about the world up axis (y): the character's heading rotation. Swing-twist
/// decomposition stays defined when the body leans far (unlike projecting its forward axis),
/// and only degenerates when the body is exactly upside down with a half turn.
pub fn heading_of(q: Quat) -> Quat {
    let q = canonical(q);
    let n = (q.w * q.w + q.y * q.y).sqrt();
    if n < 1e-6 {
        Quat::IDENTITY
    } else {
        Quat::from_xyzw(0.0, q.y / n, 0.0, q.w / n)
    }
}

/// Heading angle about +y (radians); 0 faces +z.
pub fn heading_angle(q: Quat) -> f32 {
    let h = heading_of(q);
    2.0 * libm::atan2f(h.y, h.w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_round_trip() {
        for a in [
            [0.3, -0.2, 0.5],
            [-1.0, 0.4, 0.1],
            [0.0, 0.0, 0.0],
            [1.2, -1.1, -2.0],
        ] {
            let b = angles_from_quat(quat_from_angles(a));
            for i in 0..3 {
                assert!((a[i] - b[i]).abs() < 1e-4, "{a:?} -> {b:?}");
            }
        }
    }

    #[test]
    fn heading_ignores_lean() {
        let yaw = Quat::from_rotation_y(0.7);
        // A far lean (1.2 rad about a horizontal axis, applied in the world) keeps the heading.
        let axis = Vec3::new(0.6, 0.0, 0.8);
        let leaned = Quat::from_axis_angle(axis, 1.2) * yaw;
        assert!((heading_angle(yaw) - 0.7).abs() < 1e-5);
        assert!(
            (heading_angle(leaned) - 0.7).abs() < 1e-4,
            "{}",
            heading_angle(leaned)
        );
    }

    #[test]
    fn motor_coordinates_of_single_axis_are_the_angle() {
        let c = motor_coordinates(Quat::from_rotation_x(0.8));
        assert!((c[0] - 0.8).abs() < 1e-5 && c[1].abs() < 1e-6 && c[2].abs() < 1e-6);
    }
}
