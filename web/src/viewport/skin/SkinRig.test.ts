/**
 * The rig on a real three.js SkinnedMesh (three's own skinning math, applyBoneTransform):
 * at rest every vertex is drawn at C * P * (its place in the file's world), on the boxes
 * (C its body's fix-up); a turned body
 * turns the vertices its bone carries about the body; a bone the core did not place
 * follows its parent.
 */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { placementMatrix } from './drive';
import { SkinRig } from './SkinRig';

// a Blender-like file: an armature turned z-up to y-up and in centimetres, a mesh beside it
function file() {
  const root = new THREE.Group();
  const armature = new THREE.Group();
  armature.rotation.x = -Math.PI / 2;
  armature.scale.setScalar(0.01);
  armature.position.set(0, 0, 0.2);
  root.add(armature);
  const hips = Object.assign(new THREE.Bone(), { name: 'Hips' });
  hips.position.set(0, 0, 100);
  const leg = Object.assign(new THREE.Bone(), { name: 'Leg' });
  leg.position.set(10, 0, -10);
  const toe = Object.assign(new THREE.Bone(), { name: 'Toe' }); // not a joint the core placed
  toe.position.set(0, 10, -80);
  armature.add(hips);
  hips.add(leg);
  leg.add(toe);
  root.updateMatrixWorld(true);
  // one vertex near each bone in the file's world (the core's: the mesh node's world applies)
  const geo = new THREE.BufferGeometry();
  const at = [hips, leg, toe].map((b) => new THREE.Vector3().setFromMatrixPosition(b.matrixWorld).add(new THREE.Vector3(0.01, 0.02, 0.03)));
  const meshWorld = armature.matrixWorld.clone().multiply(new THREE.Matrix4().makeTranslation(3, 0, 0));
  const local = at.map((v) => v.clone().applyMatrix4(meshWorld.clone().invert()));
  geo.setAttribute('position', new THREE.Float32BufferAttribute(local.flatMap((v) => v.toArray()), 3));
  geo.setAttribute('skinIndex', new THREE.Uint16BufferAttribute([0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0], 4));
  geo.setAttribute('skinWeight', new THREE.Float32BufferAttribute([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0], 4));
  const mesh = new THREE.SkinnedMesh(geo, new THREE.MeshBasicMaterial());
  mesh.position.set(3, 0, 0);
  armature.add(mesh);
  root.updateMatrixWorld(true);
  // inverse bind matrices that put the joints where they stand (mesh world * IBM^-1 = joint
  // world), bound as GLTFLoader binds (the identity)
  const bones = [hips, leg, toe];
  mesh.bind(new THREE.Skeleton(bones, bones.map((b) => b.matrixWorld.clone().invert().multiply(meshWorld))), new THREE.Matrix4());
  return { root, mesh, at };
}

const placement = { scale: 1.1, rotation: new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 1, 0), 0.5).toArray() as [number, number, number, number], translation: [0.1, 0, -0.2] as [number, number, number] };
const bodies = [
  { name: 'pelvis', center: [0, 1, 0] as [number, number, number] },
  { name: 'leg', center: [0.1, 0.5, 0] as [number, number, number] },
];
const boneBodies = [
  { bone: 'Hips', body: 'pelvis' },
  { bone: 'Leg', body: 'leg' },
];
const fixUp = (body: string, rotation = [0, 0, 0, 1], to = [0, 0, 0]) => ({ body, from: [0, 0, 0] as [number, number, number], to: to as [number, number, number], rotation: rotation as [number, number, number, number] });
/** Every body's fix-up the identity: the file's segments already on the boxes. */
const unturned = bodies.map((b) => fixUp(b.name));

/** Where three.js draws vertex i (world). */
function drawn(mesh: THREE.SkinnedMesh, i: number): THREE.Vector3 {
  mesh.updateMatrixWorld(true);
  mesh.skeleton.update();
  const v = new THREE.Vector3().fromBufferAttribute(mesh.geometry.getAttribute('position') as THREE.BufferAttribute, i);
  return mesh.applyBoneTransform(i, v).applyMatrix4(mesh.matrixWorld);
}

const poses = (qs: THREE.Quaternion[]) => bodies.flatMap((b, i) => [...b.center, ...qs[i].toArray()]);

describe('skin rig', () => {
  it('at rest draws every vertex at P * v (on the boxes)', () => {
    const { root, mesh, at } = file();
    const rig = new SkinRig(root, placement, boneBodies, unturned, bodies);
    rig.drive(poses([new THREE.Quaternion(), new THREE.Quaternion()]));
    const P = placementMatrix(placement);
    at.forEach((v, i) => expect(drawn(mesh, i).distanceTo(v.clone().applyMatrix4(P))).toBeLessThan(1e-6));
  });

  it('a leg body turned 90 degrees turns its vertices, and the unplaced toe, about the body', () => {
    const { root, mesh, at } = file();
    const rig = new SkinRig(root, placement, boneBodies, unturned, bodies);
    const turn = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);
    rig.drive(poses([new THREE.Quaternion(), turn]));
    const P = placementMatrix(placement);
    const about = new THREE.Vector3(...bodies[1].center);
    for (const i of [1, 2]) {
      const expected = at[i].clone().applyMatrix4(P).sub(about).applyQuaternion(turn).add(about);
      expect(drawn(mesh, i).distanceTo(expected)).toBeLessThan(1e-6);
    }
    expect(drawn(mesh, 0).distanceTo(at[0].clone().applyMatrix4(P))).toBeLessThan(1e-6);
  });

  it("at rest draws a vertex at C * P * v, C its body's fix-up (a T-pose's arm turned down)", () => {
    const { root, mesh, at } = file();
    const turn = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), -Math.PI / 2);
    const rig = new SkinRig(root, placement, boneBodies, [fixUp('pelvis'), fixUp('leg', turn.toArray(), [0.1, 0.2, 0])], bodies);
    rig.drive(poses([new THREE.Quaternion(), new THREE.Quaternion()]));
    const P = placementMatrix(placement);
    const C = new THREE.Matrix4().makeTranslation(0.1, 0.2, 0).multiply(new THREE.Matrix4().makeRotationFromQuaternion(turn));
    expect(drawn(mesh, 0).distanceTo(at[0].clone().applyMatrix4(P))).toBeLessThan(1e-6);
    // the leg's vertex and the unplaced toe's, which follows the leg
    for (const i of [1, 2]) expect(drawn(mesh, i).distanceTo(at[i].clone().applyMatrix4(P).applyMatrix4(C))).toBeLessThan(1e-6);
  });

  it('names the body the core gave no fix-up', () => {
    const { root } = file();
    expect(() => new SkinRig(root, placement, boneBodies, [fixUp('pelvis')], bodies)).toThrow('body "leg" (carrying bone "Leg"): the core gave it no rest fix-up (body_bind)');
  });

  it('frees its GPU resources and leaves the scene when disposed', () => {
    const { root, mesh } = file();
    const scene = new THREE.Scene();
    scene.add(root);
    const rig = new SkinRig(root, placement, boneBodies, unturned, bodies);
    const freed: string[] = [];
    mesh.geometry.addEventListener('dispose', () => freed.push('geometry'));
    (mesh.material as THREE.Material).addEventListener('dispose', () => freed.push('material'));
    mesh.skeleton.computeBoneTexture();
    mesh.skeleton.boneTexture!.addEventListener('dispose', () => freed.push('bone texture'));
    rig.dispose();
    expect(freed.sort()).toEqual(['bone texture', 'geometry', 'material']);
    expect(root.parent).toBeNull();
  });

  it('names the bone whose body the character lacks', () => {
    const { root } = file();
    expect(() => new SkinRig(root, placement, [{ bone: 'Leg', body: 'tail' }], unturned, bodies)).toThrow('bone "Leg": its body "tail" is not one of the character\'s bodies');
  });
});
