/** The skin drive's math: at rest the bones are where the placement puts their bind pose,
 *  and a turned body turns its bones about itself. */
import { describe, expect, it } from 'vitest';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { bindWorld, bodyBindMatrix, boneRide, boneWorld, localUnder, placementMatrix, restMatrix } from './drive';

const close = (a: Matrix4, b: Matrix4) => a.elements.forEach((x, i) => expect(x).toBeCloseTo(b.elements[i], 6));
const poseOf = (bodies: { p: Vector3; q: Quaternion }[]) => bodies.flatMap((b) => [b.p.x, b.p.y, b.p.z, b.q.x, b.q.y, b.q.z, b.q.w]);

// a file in centimetres, turned a quarter about y, 1 m to +x of the character's origin
const P = placementMatrix({ scale: 0.01, rotation: new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 2).toArray() as [number, number, number, number], translation: [1, 0, 0] });
const knee = new Matrix4().compose(new Vector3(10, 50, 0), new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 0.3), new Vector3(1, 1, 1));
const shinCentre = new Vector3(1, 0.3, -0.1);

describe('skin drive', () => {
  it("a body's fix-up takes `from` to `to`, turned: T(to) * R * T(-from)", () => {
    const quarter = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), -Math.PI / 2);
    const C = bodyBindMatrix({ body: 'left_upper_arm', from: [0.2, 1.4, 0], to: [0.25, 1.38, 0], rotation: quarter.toArray() as [number, number, number, number] });
    // a T-pose's elbow 0.3 m out along +x lands 0.3 m below the shoulder
    expect(new Vector3(0.2, 1.4, 0).applyMatrix4(C).distanceTo(new Vector3(0.25, 1.38, 0))).toBeLessThan(1e-6);
    expect(new Vector3(0.5, 1.4, 0).applyMatrix4(C).distanceTo(new Vector3(0.25, 1.08, 0))).toBeLessThan(1e-6);
    // at rest a bone is C * P * boneBindWorld
    const ride = boneRide(0, restMatrix([0.25, 1.2, 0]), C, P, knee);
    close(boneWorld(ride, poseOf([{ p: new Vector3(0.25, 1.2, 0), q: new Quaternion() }])), C.clone().multiply(P).multiply(knee));
  });

  it('places p as rotation * (scale * p) + translation', () => {
    const p = new Vector3(100, 0, 0).applyMatrix4(P);
    expect(p.x).toBeCloseTo(1, 6);
    expect(p.z).toBeCloseTo(-1, 6);
  });

  it('at rest a bone is its bind pose placed: P * boneBindWorld', () => {
    const ride = boneRide(1, restMatrix(shinCentre.toArray() as [number, number, number]), new Matrix4(), P, knee);
    const rest = poseOf([{ p: new Vector3(0, 1, 0), q: new Quaternion() }, { p: shinCentre, q: new Quaternion() }]);
    close(boneWorld(ride, rest), P.clone().multiply(knee));
  });

  it('a body turned 90 degrees turns its bones about the body', () => {
    const ride = boneRide(0, restMatrix(shinCentre.toArray() as [number, number, number]), new Matrix4(), P, knee);
    const turn = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), Math.PI / 2);
    const w = boneWorld(ride, poseOf([{ p: shinCentre, q: turn }]));
    const bonePos = new Vector3().setFromMatrixPosition(w);
    const restPos = new Vector3().setFromMatrixPosition(P.clone().multiply(knee));
    // the bone's position relative to the body's centre is turned a quarter about z
    const expected = restPos.clone().sub(shinCentre).applyQuaternion(turn).add(shinCentre);
    expect(bonePos.distanceTo(expected)).toBeLessThan(1e-6);
    // and its frame with it
    const q = new Quaternion();
    w.decompose(new Vector3(), q, new Vector3());
    const restQ = new Quaternion();
    P.clone().multiply(knee).decompose(new Vector3(), restQ, new Vector3());
    expect(q.angleTo(turn.clone().multiply(restQ))).toBeLessThan(1e-6);
  });

  it('a moved body carries its bones along', () => {
    const ride = boneRide(0, restMatrix([0, 1, 0]), new Matrix4(), P, knee);
    const moved = boneWorld(ride, poseOf([{ p: new Vector3(2, 1, 3), q: new Quaternion() }]));
    const rest = P.clone().multiply(knee);
    const d = new Vector3().setFromMatrixPosition(moved).sub(new Vector3().setFromMatrixPosition(rest));
    expect(d.distanceTo(new Vector3(2, 0, 3))).toBeLessThan(1e-6);
  });

  it("bind world is the mesh's world times the inverse bone inverse, and undoes any bind matrix", () => {
    const meshWorld = new Matrix4().makeTranslation(0, 0, 5);
    const inv = knee.clone().invert();
    close(bindWorld(meshWorld, new Matrix4(), inv), meshWorld.clone().multiply(knee));
    const bindMatrix = new Matrix4().makeTranslation(1, 2, 3);
    close(bindWorld(meshWorld, bindMatrix, inv).multiply(inv).multiply(bindMatrix), meshWorld);
  });

  it('a local under a parent gives back the world', () => {
    const parent = P.clone().multiply(new Matrix4().makeTranslation(3, 4, 5));
    const world = P.clone().multiply(knee);
    close(parent.clone().multiply(localUnder(parent, world)), world);
  });
});
