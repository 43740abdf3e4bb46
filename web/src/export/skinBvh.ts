/**
 * BVH export with the user's skeleton (a character shown with its skin): the skin's joints,
 * their names and hierarchy, offsets from the bind pose placed in the character's space
 * (centimetres, y up, facing +z), and each frame's rotations from the bones as the bodies
 * drive them (viewport/skin/drive.ts). The rest pose (all channels zero) is the bind pose:
 * a joint's channels carry its turn since the bind pose relative to its parent's.
 */
import { Matrix4, Quaternion, Vector3, Euler } from 'three';
import { boneWorld, type BoneRide } from '../viewport/skin/drive';
import type { SkinRig } from '../viewport/skin/SkinRig';
import { BVH_UNITS_PER_METRE } from './bvh';
import type { ClipFrame } from './clip';

export interface SkinJoint {
  name: string;
  /** Index of the nearest ancestor joint, -1 for the root. */
  parent: number;
  /** Bind-pose world matrix in the character's space (m). */
  bind: Matrix4;
  ride: BoneRide;
}

export function skinJoints(rig: SkinRig): SkinJoint[] {
  return rig.bones.map((b) => ({ name: b.name, parent: b.parent, bind: b.placedBind, ride: b.ride }));
}

const DEG = 180 / Math.PI;
const num = (x: number, digits: number) => {
  const s = x.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
};
const vec = (v: Vector3) => v.toArray().map((x) => num(x * BVH_UNITS_PER_METRE, 4)).join(' ');
/** BVH names are single words. */
const bvhWord = (name: string) => name.replace(/\s+/g, '_') || 'joint';
const positionOf = (m: Matrix4) => new Vector3().setFromMatrixPosition(m);

export function toSkinBvh(joints: SkinJoint[], frames: ClipFrame[], frameTime: number): string {
  const roots = joints.flatMap((j, i) => (j.parent < 0 ? [i] : []));
  if (roots.length !== 1) throw new Error(`the skin has ${roots.length} root joints (${roots.map((i) => joints[i].name).join(', ')}); a BVH has one`);
  const children = joints.map((_, i) => joints.flatMap((j, k) => (j.parent === i ? [k] : [])));
  const rest = joints.map((j) => positionOf(j.bind));
  const order: number[] = [];
  const out = ['HIERARCHY'];
  const write = (k: number, depth: number) => {
    order.push(k);
    const j = joints[k];
    const pad = '  '.repeat(depth);
    const offset = j.parent < 0 ? new Vector3() : rest[k].clone().sub(rest[j.parent]);
    out.push(`${pad}${j.parent < 0 ? 'ROOT' : 'JOINT'} ${bvhWord(j.name)}`, `${pad}{`, `${pad}  OFFSET ${vec(offset)}`);
    out.push(`${pad}  CHANNELS ${j.parent < 0 ? '6 Xposition Yposition Zposition ' : '3 '}Zrotation Yrotation Xrotation`);
    for (const c of children[k]) write(c, depth + 1);
    if (!children[k].length) {
      // a tip a third of the bone on, in its direction (a root alone: 5 cm up)
      const tip = j.parent < 0 ? new Vector3(0, 0.05, 0) : offset.clone().multiplyScalar(1 / 3);
      out.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${vec(tip)}`, `${pad}  }`);
    }
    out.push(`${pad}}`);
  };
  write(roots[0], 0);
  out.push('MOTION', `Frames: ${frames.length}`, `Frame Time: ${num(frameTime, 7)}`);
  const bindInverse = joints.map((j) => j.bind.clone().invert());
  const world = new Matrix4();
  const turn = joints.map(() => new Quaternion());
  const e = new Euler();
  for (const f of frames) {
    const row: string[] = [];
    // each joint's turn since the bind pose: world(now) * bind^-1
    joints.forEach((j, k) => {
      boneWorld(j.ride, f.poses, world);
      if (k === roots[0]) row.push(vec(positionOf(world)));
      world.multiply(bindInverse[k]).decompose(new Vector3(), turn[k], new Vector3());
    });
    for (const k of order) {
      const j = joints[k];
      const local = j.parent < 0 ? turn[k].clone() : turn[j.parent].clone().invert().multiply(turn[k]);
      e.setFromQuaternion(local.normalize(), 'ZYX');
      row.push(`${num(e.z * DEG, 4)} ${num(e.y * DEG, 4)} ${num(e.x * DEG, 4)}`);
    }
    out.push(row.join(' '));
  }
  return `${out.join('\n')}\n`;
}
