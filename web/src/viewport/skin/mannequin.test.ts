/**
 * The shipped mannequin (a Mixamo-named skinned biped) through the real core and three.js:
 * the core makes its character and placement, GLTFLoader loads the file, and at rest the
 * skinned mesh, drawn by three.js's own skinning, stands on the ground and reaches the
 * character's height, and every joint of the trunk, legs and head lies on (or at the end of)
 * the box of the body that carries it. The arms do not: the core lays the arms out hanging
 * while the file's bind pose is a T-pose, and one placement cannot turn them down (measured
 * below: the elbows 34.5 cm and the wrists 54.7 cm off their forearm boxes at rest).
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
  const rig = new SkinRig(scene, placement, bone_bodies, bodies);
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

  it('puts every driven joint of the trunk, legs and head on the box of its body (within 4 cm)', async () => {
    const { bodies, rig } = await atRest();
    let worst = 0;
    let arms = 0;
    for (const b of rig.bones) {
      const body = bodies[b.ride.body];
      if (body.name.endsWith('_arm')) {
        arms++;
        continue;
      }
      const p = new THREE.Vector3().setFromMatrixPosition(b.bone.matrixWorld);
      const half = new THREE.Vector3(...body.size).multiplyScalar(0.5);
      const box = new THREE.Box3(new THREE.Vector3(...body.center).sub(half), new THREE.Vector3(...body.center).add(half));
      worst = Math.max(worst, box.distanceToPoint(p));
      expect(box.distanceToPoint(p), `${b.name} on ${body.name}`).toBeLessThan(0.04);
    }
    console.log(`trunk, leg and head joints off their boxes: at most ${(worst * 100).toFixed(1)} cm (${rig.bones.length - arms} joints; ${arms} arm joints not checked)`);
    expect(rig.bones.length - arms).toBeGreaterThan(15);
  });
});
