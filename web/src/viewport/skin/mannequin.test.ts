/**
 * The shipped mannequin (a Mixamo-named skinned biped) through the real core and three.js:
 * the core makes its character, placement and body fix-ups, GLTFLoader loads the file, and
 * at rest the skinned mesh, drawn by three.js's own skinning, stands on the ground and
 * reaches the character's height, and every driven joint, the T-pose's arms turned down by
 * their bodies' fix-ups (`body_bind`) included, lies on (or at the end of) the box of the
 * body that carries it, the elbows on the character's elbows and the wrists on the forearm
 * boxes' axes.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import * as wasm from '../../wasm/sim_core.js';
import { testCore } from '../../document/testCore';
import { characterFrom, fromFns } from '../../characterFrom/fromCore';
import { parseGlb, SkinRig } from './SkinRig';

testCore(); // initialises the wasm module
const GLB = readFileSync(fileURLToPath(new URL('../../../../public/characters/skins/mannequin.glb', import.meta.url)));

interface Body {
  name: string;
  center: [number, number, number];
  size: [number, number, number];
}

async function atRest() {
  const made = characterFrom(fromFns(wasm), 'gltf', new Uint8Array(GLB), { name: 'mannequin' });
  if ('error' in made) throw new Error(made.error);
  const { placement, bone_bodies } = made.summary;
  if (!placement || !bone_bodies) throw new Error('the core gave no placement or bone bodies');
  const bodies = made.character.bodies as Body[];
  const scene = await parseGlb(GLB.buffer.slice(GLB.byteOffset, GLB.byteOffset + GLB.byteLength) as ArrayBuffer);
  const rig = new SkinRig(scene, placement, bone_bodies, made.summary.body_bind, bodies);
  rig.drive(bodies.flatMap((b) => [...b.center, 0, 0, 0, 1]));
  scene.updateMatrixWorld(true);
  return { made, bodies, rig, scene };
}

describe('the mannequin at rest', () => {
  it('stands on the ground and reaches its height, drawn by three.js skinning', async () => {
    const { made, rig } = await atRest();
    let low = Infinity;
    let high = -Infinity;
    for (const mesh of rig.meshes) {
      mesh.skeleton.update();
      const pos = mesh.geometry.getAttribute('position') as THREE.BufferAttribute;
      for (let i = 0; i < pos.count; i++) {
        const v = mesh.applyBoneTransform(i, new THREE.Vector3().fromBufferAttribute(pos, i)).applyMatrix4(mesh.matrixWorld);
        low = Math.min(low, v.y);
        high = Math.max(high, v.y);
      }
    }
    console.log(`mesh at rest: y from ${low.toFixed(4)} to ${high.toFixed(4)} m; the character is ${made.summary.height.toFixed(4)} m`);
    expect(Math.abs(low)).toBeLessThan(0.03);
    expect(Math.abs(high - made.summary.height)).toBeLessThan(0.05);
  });

  it('puts every driven joint, the arms too, on the box of its body (within 4 cm)', async () => {
    const { bodies, rig } = await atRest();
    let worst = 0;
    for (const b of rig.bones) {
      const body = bodies[b.ride.body];
      const p = new THREE.Vector3().setFromMatrixPosition(b.bone.matrixWorld);
      const half = new THREE.Vector3(...body.size).multiplyScalar(0.5);
      const box = new THREE.Box3(new THREE.Vector3(...body.center).sub(half), new THREE.Vector3(...body.center).add(half));
      worst = Math.max(worst, box.distanceToPoint(p));
      expect(box.distanceToPoint(p), `${b.name} on ${body.name}`).toBeLessThan(0.04);
    }
    console.log(`driven joints off their boxes: at most ${(worst * 100).toFixed(1)} cm (${rig.bones.length} joints)`);
    expect(rig.bones.length).toBeGreaterThan(40);
  });

  it("puts the elbows on the character's elbows and the wrists on the forearm boxes' axes", async () => {
    const { made, bodies, rig } = await atRest();
    const joints = made.character.joints as { name: string; anchor: [number, number, number] }[];
    const at = (bone: string) => {
      const b = rig.bones.find((x) => x.name === `mixamorig:${bone}`);
      if (!b) throw new Error(`no bone ${bone}`);
      return new THREE.Vector3().setFromMatrixPosition(b.bone.matrixWorld);
    };
    const off: string[] = [];
    for (const [side, Side] of [
      ['left', 'Left'],
      ['right', 'Right'],
    ]) {
      const elbow = new THREE.Vector3(...joints.find((j) => j.name === `${side}_elbow`)!.anchor);
      const forearm = bodies.find((b) => b.name === `${side}_lower_arm`)!;
      const e = at(`${Side}ForeArm`).distanceTo(elbow);
      const w = at(`${Side}Hand`);
      const fromAxis = Math.hypot(w.x - forearm.center[0], w.z - forearm.center[2]);
      const inBox = w.y < elbow.y && w.y > forearm.center[1] - 0.5 * forearm.size[1];
      off.push(`${side} elbow ${(e * 100).toFixed(1)} cm, wrist ${(fromAxis * 100).toFixed(1)} cm off the forearm's axis`);
      expect(e, `${side} elbow`).toBeLessThan(0.03);
      expect(fromAxis, `${side} wrist`).toBeLessThan(0.03);
      expect(inBox, `${side} wrist between the elbow and the forearm box's end`).toBe(true);
    }
    console.log(`arms at rest: ${off.join('; ')}`);
  });
});
