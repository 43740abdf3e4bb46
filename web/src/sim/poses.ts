/**
 * Decoding of the pose buffer the core posts each frame: 7 floats per body
 * (px, py, pz, qx, qy, qz, qw), world frame, y up, in `bodies_json()` order.
 */
import type { BodyInfo } from './protocol';

export const POSE_STRIDE = 7;

export interface Pose {
  position: [number, number, number];
  /** Unit quaternion x, y, z, w. */
  quaternion: [number, number, number, number];
}

/** Throws with a clear message when a buffer does not match the body list. */
export function checkPoseBuffer(poses: ArrayLike<number>, bodyCount: number): void {
  if (poses.length !== bodyCount * POSE_STRIDE) {
    throw new Error(
      `pose buffer has ${poses.length} floats, expected ${bodyCount} bodies x ${POSE_STRIDE} = ${
        bodyCount * POSE_STRIDE
      }`,
    );
  }
}

export function poseAt(poses: ArrayLike<number>, index: number): Pose {
  const o = index * POSE_STRIDE;
  if (index < 0 || o + POSE_STRIDE > poses.length) {
    throw new RangeError(`no pose for body ${index} in a buffer of ${poses.length} floats`);
  }
  return {
    position: [poses[o], poses[o + 1], poses[o + 2]],
    quaternion: [poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]],
  };
}

/** True when all 7 values of a body are finite (a blown-up sim posts NaN). */
export function poseIsFinite(poses: ArrayLike<number>, index: number): boolean {
  const o = index * POSE_STRIDE;
  for (let k = 0; k < POSE_STRIDE; k++) if (!Number.isFinite(poses[o + k])) return false;
  return true;
}

/** Index of the body the camera follows: the pelvis (root) if present, else the first. */
export function rootIndex(bodies: BodyInfo[]): number {
  const i = bodies.findIndex((b) => b.name === 'pelvis');
  return i >= 0 ? i : 0;
}

/** Poses by body name, for the debug hook and readouts. */
export function posesByName(bodies: BodyInfo[], poses: ArrayLike<number>): Record<string, Pose> {
  checkPoseBuffer(poses, bodies.length);
  const out: Record<string, Pose> = {};
  bodies.forEach((b, i) => (out[b.name] = poseAt(poses, i)));
  return out;
}

/** Parses and checks `bodies_json()`; throws a message naming the first bad entry. */
export function parseBodies(json: string): BodyInfo[] {
  let raw: unknown;
  try {
    raw = JSON.parse(json);
  } catch (e) {
    throw new Error(`bodies_json is not JSON: ${(e as Error).message}`);
  }
  if (!Array.isArray(raw)) throw new Error('bodies_json is not an array');
  return raw.map((b: unknown, i: number): BodyInfo => {
    const o = b as Partial<BodyInfo> | null;
    if (!o || typeof o.name !== 'string') throw new Error(`body ${i} has no name`);
    const size = o.size;
    if (!Array.isArray(size) || size.length !== 3 || !size.every((v) => Number.isFinite(v) && v > 0)) {
      throw new Error(`body "${o.name}" has a bad size ${JSON.stringify(size)}`);
    }
    const side = o.side === 'left' || o.side === 'right' ? o.side : 'center';
    return { name: o.name, size: [size[0], size[1], size[2]], side };
  });
}
