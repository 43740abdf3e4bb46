/**
 * Mouse-drag pushing: a spring from the grabbed point on a body to the point under the
 * cursor, clamped so a wild mouse cannot launch the character. Plain math on arrays so
 * it is tested without three.js; the viewport converts from/to its vectors.
 */
import type { Vec3 } from '../sim/protocol';

export interface DragSpring {
  /** Newtons per metre of stretch. */
  stiffness: number;
  /** Newton seconds per metre: damps the grabbed point's velocity. */
  damping: number;
  /** Largest force magnitude sent to the core, in newtons. */
  maxForce: number;
}

export const DEFAULT_SPRING: DragSpring = { stiffness: 900, damping: 40, maxForce: 350 };

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const length = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);

/**
 * Force on the grabbed body: stiffness x (cursor - anchor) - damping x anchorVelocity,
 * its magnitude clamped to maxForce. Non-finite input gives zero force.
 */
export function dragForce(anchor: Vec3, cursor: Vec3, anchorVelocity: Vec3, spring: DragSpring = DEFAULT_SPRING): Vec3 {
  const d = sub(cursor, anchor);
  const f: Vec3 = [
    spring.stiffness * d[0] - spring.damping * anchorVelocity[0],
    spring.stiffness * d[1] - spring.damping * anchorVelocity[1],
    spring.stiffness * d[2] - spring.damping * anchorVelocity[2],
  ];
  const m = length(f);
  if (!Number.isFinite(m)) return [0, 0, 0];
  if (m <= spring.maxForce) return f;
  const s = spring.maxForce / m;
  return [f[0] * s, f[1] * s, f[2] * s];
}

/**
 * Where a ray meets the plane through `point` with normal `normal` (the drag plane faces
 * the camera). Returns null when the ray is parallel to the plane or points away from it.
 */
export function rayPlane(origin: Vec3, dir: Vec3, point: Vec3, normal: Vec3): Vec3 | null {
  const denom = dir[0] * normal[0] + dir[1] * normal[1] + dir[2] * normal[2];
  if (Math.abs(denom) < 1e-9) return null;
  const w = sub(point, origin);
  const t = (w[0] * normal[0] + w[1] * normal[1] + w[2] * normal[2]) / denom;
  if (t < 0) return null;
  return [origin[0] + dir[0] * t, origin[1] + dir[1] * t, origin[2] + dir[2] * t];
}

/** Frame-rate independent exponential approach: fraction of the gap to close in `dt`. */
export function followAlpha(dt: number, halfLife: number): number {
  if (!(dt > 0)) return 0;
  if (!(halfLife > 0)) return 1;
  return 1 - Math.pow(0.5, dt / halfLife);
}
