/**
 * The BVH skeleton of a character: one joint per body (at the joint that carries it, the
 * root at its centre), named as Mixamo / CMU name them so Blender, Maya and mocap tools
 * recognise the limbs, plus a hand joint at the end of each forearm box (the boxes include
 * the hands). Built from the character file, not from a list of bodies.
 */
import { Vector3 } from 'three';
import type { Character } from './clip';

export interface SkelJoint {
  name: string;
  /** The body whose rotation this joint carries; null for a rigid tip (the hand). */
  body: number | null;
  /** World position at rest (m). */
  origin: Vector3;
  parent: number;
  children: number[];
  /** A leaf's End Site, world position at rest. */
  end: Vector3 | null;
}

const SIDES: Record<string, string> = { left: 'Left', right: 'Right' };
const PARTS: Record<string, string> = {
  upper_arm: 'Arm',
  lower_arm: 'ForeArm',
  upper_leg: 'UpLeg',
  lower_leg: 'Leg',
  foot: 'Foot',
  hand: 'Hand',
};
const CENTRE: Record<string, string> = { pelvis: 'Hips', lowerback: 'Spine', torso: 'Chest', head: 'Head' };
/** Bodies that end in a hand (the forearm boxes include it). */
const HAND_ON = 'lower_arm';

/** The BVH name of a body: `left_upper_leg` -> `LeftUpLeg`, `pelvis` -> `Hips`. */
export function bvhName(body: string): string {
  if (CENTRE[body]) return CENTRE[body];
  const m = /^(left|right)_(.+)$/.exec(body);
  if (m && PARTS[m[2]]) return `${SIDES[m[1]]}${PARTS[m[2]]}`;
  return body.replace(/[^A-Za-z0-9_]/g, '_');
}

export function buildSkeleton(c: Character): SkelJoint[] {
  const index = new Map(c.bodies.map((b, i) => [b.name, i]));
  const root = index.get(c.root);
  if (root === undefined) throw new Error(`the character's root body "${c.root}" is not one of its bodies`);
  const joints: SkelJoint[] = [{ name: bvhName(c.root), body: root, origin: new Vector3(...c.bodies[root].center), parent: -1, children: [], end: null }];
  const ofBody = new Map<number, number>([[root, 0]]);
  // joints in tree order: a joint is placed once its parent body has been
  let pending = [...c.joints];
  while (pending.length) {
    const next = pending.filter((j) => !ofBody.has(index.get(j.parent) ?? -1));
    if (next.length === pending.length) throw new Error(`joints ${next.map((j) => j.name).join(', ')} do not hang from the root`);
    for (const j of pending.filter((x) => ofBody.has(index.get(x.parent) ?? -1))) {
      const child = index.get(j.child);
      if (child === undefined) throw new Error(`joint "${j.name}" names an unknown body "${j.child}"`);
      const parent = ofBody.get(index.get(j.parent)!)!;
      joints.push({ name: bvhName(j.child), body: child, origin: new Vector3(...j.anchor), parent, children: [], end: null });
      ofBody.set(child, joints.length - 1);
      joints[parent].children.push(joints.length - 1);
    }
    pending = next;
  }
  // leaves: an End Site at the far end of the box (a forearm: a hand joint, then its tip)
  for (let k = joints.length - 1; k >= 0; k--) {
    const j = joints[k];
    if (j.children.length || j.body === null) continue;
    const b = c.bodies[j.body];
    const far = farEnd(b, j.origin);
    if (b.name.endsWith(HAND_ON)) {
      const wrist = j.origin.clone().lerp(far, 0.75);
      joints.push({ name: bvhName(b.name.replace(HAND_ON, 'hand')), body: null, origin: wrist, parent: k, children: [], end: far });
      j.children.push(joints.length - 1);
    } else j.end = far;
  }
  return joints;
}

/** The end of a leaf body's box away from its joint: along the box's longest side (a foot's
 *  toe, the top of the head, a forearm's fingertips), the end farther from the joint. */
function farEnd(b: Character['bodies'][number], from: Vector3): Vector3 {
  const axis = b.size.indexOf(Math.max(...b.size));
  const ends = [-1, 1].map((k) => new Vector3(...b.center).setComponent(axis, b.center[axis] + (k * b.size[axis]) / 2));
  return ends[0].distanceTo(from) > ends[1].distanceTo(from) ? ends[0] : ends[1];
}

/** The body pose carried by joint `j`'s ancestors (the nearest one with a body). */
export function carrier(joints: SkelJoint[], j: number): number | null {
  for (let k = joints[j].parent; k >= 0; k = joints[k].parent) if (joints[k].body !== null) return joints[k].body;
  return null;
}
