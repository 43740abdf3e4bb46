/**
 * Reading a BVH file back (the round-trip check of the exporter, and any BVH in the same
 * conventions): the hierarchy, the motion, forward kinematics to world poses, and the
 * character's body poses from joints named as skeleton.ts names them.
 */
import { Quaternion, Vector3 } from 'three';
import type { Character } from './clip';
import { buildSkeleton } from './skeleton';

type V3 = [number, number, number];

export interface BvhJoint {
  name: string;
  parent: number;
  offset: V3;
  channels: string[];
}

export interface Bvh {
  joints: BvhJoint[];
  frameTime: number;
  frames: number[][];
}

export function parseBvh(text: string): Bvh {
  const lines = text.split(/\r?\n/);
  let i = 0;
  const fail = (msg: string): never => {
    throw new Error(`BVH line ${i + 1}: ${msg}`);
  };
  const words = () => (lines[i] ?? '').trim().split(/\s+/).filter(Boolean);
  const joints: BvhJoint[] = [];
  const stack: number[] = [];
  let inEnd = false;
  if (words()[0] !== 'HIERARCHY') fail('expected HIERARCHY');
  for (i++; i < lines.length; i++) {
    const w = words();
    if (!w.length) continue;
    if (w[0] === 'MOTION') break;
    if (w[0] === 'ROOT' || w[0] === 'JOINT') {
      joints.push({ name: w.slice(1).join(' '), parent: stack.length ? stack[stack.length - 1] : -1, offset: [0, 0, 0], channels: [] });
      stack.push(joints.length - 1);
    } else if (w[0] === 'End') inEnd = true;
    else if (w[0] === 'OFFSET') {
      const v = w.slice(1, 4).map(Number);
      if (v.length !== 3 || !v.every(Number.isFinite)) fail('OFFSET needs three numbers');
      if (!inEnd) joints[stack[stack.length - 1]].offset = v as V3;
    } else if (w[0] === 'CHANNELS') {
      const n = Number(w[1]);
      if (!(n >= 0) || w.length !== n + 2) fail(`CHANNELS ${w[1]} lists ${w.length - 2} channels`);
      joints[stack[stack.length - 1]].channels = w.slice(2);
    } else if (w[0] === '}') {
      if (inEnd) inEnd = false;
      else stack.pop();
    } else if (w[0] !== '{') fail(`unexpected "${w[0]}"`);
  }
  if (!joints.length) fail('no ROOT');
  i++;
  const frames = Number(/^Frames:\s*(\d+)/.exec((lines[i] ?? '').trim())?.[1]);
  if (!Number.isInteger(frames)) fail('expected "Frames: n"');
  i++;
  const frameTime = Number(/^Frame Time:\s*([\d.eE+-]+)/.exec((lines[i] ?? '').trim())?.[1]);
  if (!(frameTime > 0)) fail('expected "Frame Time: seconds"');
  const width = joints.reduce((n, j) => n + j.channels.length, 0);
  const rows: number[][] = [];
  for (i++; i < lines.length && rows.length < frames; i++) {
    const w = words();
    if (!w.length) continue;
    const row = w.map(Number);
    if (row.length !== width || !row.every(Number.isFinite)) fail(`a frame needs ${width} numbers, found ${row.length}`);
    rows.push(row);
  }
  if (rows.length !== frames) fail(`${frames} frames announced, ${rows.length} found`);
  return { joints, frameTime, frames: rows };
}

const AXES = { X: new Vector3(1, 0, 0), Y: new Vector3(0, 1, 0), Z: new Vector3(0, 0, 1) };

/** World rotation and position (file units) of every joint in one frame. */
export function worldPoses(b: Bvh, frame: number): { rot: Quaternion; pos: Vector3 }[] {
  const row = b.frames[frame];
  let c = 0;
  const out: { rot: Quaternion; pos: Vector3 }[] = [];
  const turn = new Quaternion();
  for (const j of b.joints) {
    const local = new Quaternion();
    const move = new Vector3();
    for (const ch of j.channels) {
      const v = row[c++];
      const axis = AXES[ch[0] as keyof typeof AXES];
      if (!axis) throw new Error(`unknown BVH channel "${ch}" on ${j.name}`);
      if (ch.endsWith('position')) move.setComponent('XYZ'.indexOf(ch[0]), v);
      else local.multiply(turn.setFromAxisAngle(axis, (v * Math.PI) / 180)); // channels apply in the order listed
    }
    const up = j.parent >= 0 ? out[j.parent] : { rot: new Quaternion(), pos: new Vector3() };
    const pos = new Vector3(...j.offset).add(move).applyQuaternion(up.rot).add(up.pos);
    out.push({ rot: up.rot.clone().multiply(local), pos });
  }
  return out;
}

/** The character's body poses (7 floats per body, metres) in every frame of a BVH whose
 *  joints are named as the exporter names them; `unitsPerMetre` of the file. */
export function bodyPoses(b: Bvh, character: Character, unitsPerMetre: number): Float32Array[] {
  const skel = buildSkeleton(character);
  const byName = new Map(b.joints.map((j, i) => [j.name, i]));
  const map = character.bodies.map((body, bi) => {
    const s = skel.find((j) => j.body === bi);
    const k = s ? byName.get(s.name) : undefined;
    if (!s || k === undefined) throw new Error(`the BVH has no joint for body "${body.name}"`);
    return { k, lever: new Vector3(...body.center).sub(s.origin) };
  });
  return b.frames.map((_, f) => {
    const w = worldPoses(b, f);
    const out = new Float32Array(character.bodies.length * 7);
    map.forEach(({ k, lever }, bi) => {
      const p = lever.clone().applyQuaternion(w[k].rot).addScaledVector(w[k].pos, 1 / unitsPerMetre);
      out.set([...p.toArray(), ...w[k].rot.toArray()], bi * 7);
    });
    return out;
  });
}
