/**
 * BVH export with the user's skeleton, read back by the core's BVH parser and forward
 * kinematics: the skin's joint names and hierarchy, and in every frame each joint where
 * the driven bone is (position) and turned as it turned since the bind pose.
 */
import { describe, expect, it } from 'vitest';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { testCore } from '../document/testCore';
import { boneRide, boneWorld, placementMatrix, restMatrix } from '../viewport/skin/drive';
import { BVH_UNITS_PER_METRE } from './bvh';
import { parseBvh, worldPoses } from './bvhRead';
import { toSkinBvh, type SkinJoint } from './skinBvh';

testCore(); // initialises the wasm module

const axis = (x: number, y: number, z: number, a: number) => new Quaternion().setFromAxisAngle(new Vector3(x, y, z).normalize(), a);
// a file in centimetres, turned a quarter about y (as an exporter with another forward axis writes it)
const P = placementMatrix({ scale: 0.01, rotation: axis(0, 1, 0, Math.PI / 2).toArray() as [number, number, number, number], translation: [0, 0, 0.1] });
const bone = (x: number, y: number, z: number, q = new Quaternion()) => new Matrix4().compose(new Vector3(x, y, z), q, new Vector3(1, 1, 1));
const bodies = [new Vector3(0, 1, 0), new Vector3(0, 0.7, 0.1)];
const joint = (name: string, parent: number, body: number, bind: Matrix4): SkinJoint => ({
  name,
  parent,
  bind: P.clone().multiply(bind),
  ride: boneRide(body, restMatrix(bodies[body].toArray() as [number, number, number]), new Matrix4(), P, bind),
});
// hips and spine on the pelvis body, the thigh on the other (its bind frame turned)
const joints = [joint('mixamorig:Hips', -1, 0, bone(0, 100, 0)), joint('mixamorig:Spine', 0, 0, bone(0, 110, 0)), joint('Left Thigh', 0, 1, bone(10, 90, 0, axis(1, 0, 0, 0.4)))];
/** Body poses from each body's motion since rest (a matrix per body). */
const pose = (moves: Matrix4[]) =>
  new Float32Array(
    moves.flatMap((m, i) => {
      const q = new Quaternion();
      const p = new Vector3();
      m.clone().multiply(restMatrix(bodies[i].toArray() as [number, number, number])).decompose(p, q, new Vector3());
      return [...p.toArray(), ...q.toArray()];
    }),
  );
// the thigh turns about its joint (where its bone is), the whole body walks and turns:
// motion as a jointed body makes it
const thighAt = new Vector3().setFromMatrixPosition(joints[2].bind);
const aboutThigh = new Matrix4().makeTranslation(thighAt.x, thighAt.y, thighAt.z).multiply(new Matrix4().makeRotationFromQuaternion(axis(1, 0, 1, 1.1))).multiply(new Matrix4().makeTranslation(-thighAt.x, -thighAt.y, -thighAt.z));
const walk = new Matrix4().compose(new Vector3(0.2, 0.01, 0.5), axis(0, 1, 0, 0.3), new Vector3(1, 1, 1));
const frames = [
  { time: 0, poses: pose([new Matrix4(), new Matrix4()]) },
  { time: 1 / 30, poses: pose([walk, walk]) },
  { time: 2 / 30, poses: pose([walk, walk.clone().multiply(aboutThigh)]) },
];

describe('BVH export with the skin skeleton', () => {
  const text = toSkinBvh(joints, frames, 1 / 30);
  const read = parseBvh(text);

  it("writes the skin's joint names (one word each) and hierarchy", () => {
    expect(read.joints.map((j) => j.name)).toEqual(['mixamorig:Hips', 'mixamorig:Spine', 'Left_Thigh']);
    expect(read.joints.map((j) => j.parent)).toEqual([-1, 0, 0]);
    expect(read.frames).toBe(3);
  });

  it('puts every joint where its driven bone is, turned as the bone turned since the bind pose', () => {
    for (let f = 0; f < frames.length; f++) {
      const w = worldPoses(read, f);
      joints.forEach((j, k) => {
        const m = boneWorld(j.ride, frames[f].poses);
        const at = new Vector3().setFromMatrixPosition(m).multiplyScalar(BVH_UNITS_PER_METRE);
        expect(w[k].pos.distanceTo(at)).toBeLessThan(1e-2);
        const turned = new Quaternion();
        m.clone().multiply(j.bind.clone().invert()).decompose(new Vector3(), turned, new Vector3());
        expect(w[k].rot.angleTo(turned)).toBeLessThan(1e-4);
      });
    }
  });

  it('is the bind pose at rest: every rotation channel zero', () => {
    const motion = text.split('\n');
    const first = motion[motion.indexOf('Frame Time: 0.0333333') + 1].split(' ').map(Number);
    expect(first.slice(3).every((x) => x === 0)).toBe(true);
  });

  it('refuses a skin with two roots, naming them', () => {
    expect(() => toSkinBvh([joints[0], { ...joints[2], parent: -1 }], frames, 1 / 30)).toThrow(/2 root joints \(mixamorig:Hips, Left Thigh\)/);
  });
});
