/** Quaternion helpers for the exporters ([x, y, z, w], unit length; the core's order). */
export type Quat = [number, number, number, number];
export type V3 = [number, number, number];

export const IDENTITY: Quat = [0, 0, 0, 1];

export function mul(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

export const conj = (q: Quat): Quat => [-q[0], -q[1], -q[2], q[3]];

export function normalize(q: Quat): Quat {
  const n = Math.hypot(q[0], q[1], q[2], q[3]) || 1;
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

export function rotate(q: Quat, v: V3): V3 {
  const p = mul(mul(q, [v[0], v[1], v[2], 0]), conj(q));
  return [p[0], p[1], p[2]];
}

export const add = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: V3, k: number): V3 => [a[0] * k, a[1] * k, a[2] * k];

/** Rotation about one axis (0 = x, 1 = y, 2 = z) by `rad`. */
export function axisQuat(axis: 0 | 1 | 2, rad: number): Quat {
  const q: Quat = [0, 0, 0, Math.cos(rad / 2)];
  q[axis] = Math.sin(rad / 2);
  return q;
}

/** Euler angles (rad) with q = Rz(z) · Ry(y) · Rx(x), the project's and BVH's
 *  "Zrotation Yrotation Xrotation" order. */
export function toEulerZYX(q: Quat): { x: number; y: number; z: number } {
  const [x, y, z, w] = normalize(q);
  const r00 = 1 - 2 * (y * y + z * z);
  const r10 = 2 * (x * y + z * w);
  const r20 = 2 * (x * z - y * w);
  const r21 = 2 * (y * z + x * w);
  const r22 = 1 - 2 * (x * x + y * y);
  return { x: Math.atan2(r21, r22), y: Math.asin(Math.max(-1, Math.min(1, -r20))), z: Math.atan2(r10, r00) };
}

export function fromEulerZYX(x: number, y: number, z: number): Quat {
  return mul(mul(axisQuat(2, z), axisQuat(1, y)), axisQuat(0, x));
}

/** Angle (rad) between two rotations: 4·asin(|p − q| / 2) of the normalised pair on the
 *  same hemisphere, which stays accurate for tiny angles (acos near 1 does not, and f32
 *  quaternions are a hair off unit length). */
export function angleBetween(a: Quat, b: Quat): number {
  const p = normalize(a);
  let q = normalize(b);
  if (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0) q = [-q[0], -q[1], -q[2], -q[3]];
  const c = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2], p[3] - q[3]);
  return 4 * Math.asin(Math.min(1, c / 2));
}
