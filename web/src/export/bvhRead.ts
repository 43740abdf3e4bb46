/**
 * Reading a BVH file back (the round-trip check of the exporter, and any BVH in the same
 * conventions): the core parses it and runs its forward kinematics (`bvh_joints_json`,
 * `bvh_world_poses`, the mocap module, with its line-numbered errors); here only the
 * character's body poses from joints named as skeleton.ts names them. The wasm module must
 * be initialised by the caller (`initSync`, as testCore does).
 */
import { Quaternion, Vector3 } from 'three';
import * as wasm from '../wasm/sim_core.js';
import type { Character } from './clip';
import { buildSkeleton } from './skeleton';

export interface BvhJoint {
  name: string;
  /** Index of the parent joint, -1 for the root. */
  parent: number;
}

export interface Bvh {
  joints: BvhJoint[];
  frameTime: number;
  /** Number of frames. */
  frames: number;
  /** World pose of every joint at every frame, `frames * joints * 7`: position (file
   *  units), then rotation quaternion x, y, z, w. */
  poses: Float32Array;
}

/** Parse `text` with the core; throws the core's message ("BVH line n: ...") when broken. */
export function parseBvh(text: string): Bvh {
  const head = JSON.parse(wasm.bvh_joints_json(text)) as { frame_time: number; frames: number; joints: { name: string; parent: number | null }[] };
  return {
    joints: head.joints.map((j) => ({ name: j.name, parent: j.parent ?? -1 })),
    frameTime: head.frame_time,
    frames: head.frames,
    poses: wasm.bvh_world_poses(text),
  };
}

/** World rotation and position (file units) of every joint in one frame. */
export function worldPoses(b: Bvh, frame: number): { rot: Quaternion; pos: Vector3 }[] {
  const base = frame * b.joints.length * 7;
  return b.joints.map((_, j) => {
    const o = base + j * 7;
    return { pos: new Vector3().fromArray(b.poses, o), rot: new Quaternion().fromArray(b.poses, o + 3) };
  });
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
  return Array.from({ length: b.frames }, (_, f) => {
    const w = worldPoses(b, f);
    const out = new Float32Array(character.bodies.length * 7);
    map.forEach(({ k, lever }, bi) => {
      const p = lever.clone().applyQuaternion(w[k].rot).addScaledVector(w[k].pos, 1 / unitsPerMetre);
      out.set([...p.toArray(), ...w[k].rot.toArray()], bi * 7);
    });
    return out;
  });
}
