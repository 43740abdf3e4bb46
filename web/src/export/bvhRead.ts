/**
 * Reading a BVH file back (the round-trip check of the exporter, and any BVH in the same
 * conventions): the hierarchy, the motion, forward kinematics to world poses, and the
 * character's body poses from joints named as skeleton.ts names them.
 */
import type { Character } from './clip';
import { add, axisQuat, IDENTITY, mul, rotate, scale, sub, type Quat, type V3 } from './quat';
import { buildSkeleton } from './skeleton';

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

/** World rotation and position (file units) of every joint in one frame. */
export function worldPoses(b: Bvh, frame: number): { rot: Quat; pos: V3 }[] {
  const row = b.frames[frame];
  let c = 0;
  const out: { rot: Quat; pos: V3 }[] = [];
  for (const j of b.joints) {
    let local: Quat = IDENTITY;
    let move: V3 = [0, 0, 0];
    for (const ch of j.channels) {
      const v = row[c++];
      const axis = ({ X: 0, Y: 1, Z: 2 } as const)[ch[0] as 'X' | 'Y' | 'Z'];
      if (axis === undefined) throw new Error(`unknown BVH channel "${ch}" on ${j.name}`);
      if (ch.endsWith('position')) move[axis] = v;
      else local = mul(local, axisQuat(axis, (v * Math.PI) / 180));
    }
    const up = j.parent >= 0 ? out[j.parent] : { rot: IDENTITY, pos: [0, 0, 0] as V3 };
    const pos = add(up.pos, rotate(up.rot, add(j.offset, move)));
    out.push({ rot: mul(up.rot, local), pos });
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
    return { k, lever: sub(body.center, s.origin) };
  });
  return b.frames.map((_, f) => {
    const w = worldPoses(b, f);
    const out = new Float32Array(character.bodies.length * 7);
    map.forEach(({ k, lever }, bi) => {
      const p = add(scale(w[k].pos, 1 / unitsPerMetre), rotate(w[k].rot, lever));
      out.set([...p, ...w[k].rot], bi * 7);
    });
    return out;
  });
}
