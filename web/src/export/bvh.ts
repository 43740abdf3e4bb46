/**
 * BVH export of a recorded clip: the skeleton of skeleton.ts, centimetres, y up, facing +z;
 * the root has position and rotation channels, every other joint its rotation relative to
 * its parent's body, all as `Zrotation Yrotation Xrotation` (q = Rz·Ry·Rx, the project's
 * convention), in degrees. Bodies rest unrotated, so the rest pose is all zeros.
 */
import { Euler, Quaternion, Vector3 } from 'three';
import type { Clip } from './clip';
import { buildSkeleton, carrier, type SkelJoint } from './skeleton';

export const BVH_UNITS_PER_METRE = 100;
const DEG = 180 / Math.PI;

const num = (x: number, digits: number) => {
  const s = x.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
};
const vec = (v: Vector3) => v.toArray().map((x) => num(x * BVH_UNITS_PER_METRE, 4)).join(' ');

function hierarchy(joints: SkelJoint[], k: number, depth: number, out: string[]): void {
  const j = joints[k];
  const pad = '  '.repeat(depth);
  const offset = j.parent < 0 ? new Vector3() : j.origin.clone().sub(joints[j.parent].origin);
  out.push(`${pad}${j.parent < 0 ? 'ROOT' : 'JOINT'} ${j.name}`, `${pad}{`, `${pad}  OFFSET ${vec(offset)}`);
  out.push(`${pad}  CHANNELS ${j.parent < 0 ? '6 Xposition Yposition Zposition ' : '3 '}Zrotation Yrotation Xrotation`);
  for (const c of j.children) hierarchy(joints, c, depth + 1, out);
  if (j.end) out.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${vec(j.end.clone().sub(j.origin))}`, `${pad}  }`);
  out.push(`${pad}}`);
}

const quatOf = (poses: Float32Array, body: number) => new Quaternion().fromArray(poses, body * 7 + 3);

export function toBvh(clip: Clip): string {
  const joints = buildSkeleton(clip.character);
  const out = ['HIERARCHY'];
  hierarchy(joints, 0, 0, out);
  out.push('MOTION', `Frames: ${clip.frames.length}`, `Frame Time: ${num(clip.frameTime, 7)}`);
  const order: number[] = [];
  const walk = (k: number) => {
    order.push(k);
    joints[k].children.forEach(walk);
  };
  walk(0);
  const e = new Euler();
  for (const f of clip.frames) {
    const row: string[] = [];
    for (const k of order) {
      const j = joints[k];
      if (j.parent < 0) {
        const b = j.body!;
        row.push(vec(new Vector3().fromArray(f.poses, b * 7)));
      }
      const up = carrier(joints, k);
      // relative to the parent's body: conj(parent) · world (a tip has none of its own)
      const local = j.body === null ? new Quaternion() : quatOf(f.poses, j.body);
      if (j.body !== null && up !== null) local.premultiply(quatOf(f.poses, up).invert());
      // three's 'ZYX' order is q = Rz·Ry·Rx, BVH's "Zrotation Yrotation Xrotation"
      e.setFromQuaternion(local.normalize(), 'ZYX');
      row.push(`${num(e.z * DEG, 4)} ${num(e.y * DEG, 4)} ${num(e.x * DEG, 4)}`);
    }
    out.push(row.join(' '));
  }
  return `${out.join('\n')}\n`;
}
