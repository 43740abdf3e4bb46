/** The dialog's calls on the real wasm core: the CMU skeleton makes a character, a broken
 *  skeleton answers the core's error naming the place, and roles are read off the mapping. */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import * as wasm from '../wasm/sim_core.js';
import { testCore } from '../document/testCore';
import { characterFrom, fromFns, roleJoint, skeletonJoints, skeletonKind } from './fromCore';

testCore(); // initialises the wasm module
const CMU = readFileSync(fileURLToPath(new URL('../../../public/mocap/cmu-131_01-start-walk-stop.bvh', import.meta.url)));

describe('character from a skeleton', () => {
  it('tells skeletons from graph files by extension', () => {
    expect(skeletonKind('a/walk.BVH')).toBe('bvh');
    expect(skeletonKind('man.glb')).toBe('gltf');
    expect(skeletonKind('man.gltf')).toBe('gltf');
    expect(skeletonKind('walk.json')).toBeNull();
  });

  it('makes the CMU character with the core, its feet and head mapped to the file joints', () => {
    const made = characterFrom(fromFns(wasm), 'bvh', CMU, { name: 'cmu' });
    if ('error' in made) throw new Error(made.error);
    expect(made.character.format).toBe('mnet-character/1');
    expect(made.character.name).toBe('cmu');
    expect(made.summary.height).toBeGreaterThan(1.4);
    expect(made.summary.height).toBeLessThan(1.55);
    const joints = skeletonJoints(fromFns(wasm), 'bvh', CMU);
    for (const role of ['left_foot', 'right_foot', 'head'] as const) expect(joints).toContain(roleJoint(made.summary, role));
    expect(roleJoint(made.summary, 'left_foot')).toMatch(/^Left/);
  });

  it('passes height and mass to the core', () => {
    const made = characterFrom(fromFns(wasm), 'bvh', CMU, { height: 1.8, mass: 80 });
    if ('error' in made) throw new Error(made.error);
    expect(made.summary.height).toBeCloseTo(1.8, 3);
    expect(made.summary.mass).toBeCloseTo(80, 2);
  });

  it("answers the core's error verbatim, naming the place", () => {
    // the right side renamed so that no name finds its foot
    const oneLeg = CMU.toString().replace(/JOINT Right/g, 'JOINT XRight');
    const refused = characterFrom(fromFns(wasm), 'bvh', new TextEncoder().encode(oneLeg), {});
    expect('error' in refused && refused.error).toMatch(/^not a biped: found 1 of the two legs .*for the right leg/);
    const tall = characterFrom(fromFns(wasm), 'bvh', CMU, { height: 5 });
    expect('error' in tall && tall.error).toMatch(/height/);
  });

  it("lists a glb skin's joints by the names the core reads, and none for a file it cannot read", () => {
    const glb = readFileSync(fileURLToPath(new URL('../../../public/characters/skins/mannequin.glb', import.meta.url)));
    const joints = skeletonJoints(fromFns(wasm), 'gltf', glb);
    expect(joints.length).toBe(65);
    const made = characterFrom(fromFns(wasm), 'gltf', glb, {});
    if ('error' in made) throw new Error(made.error);
    for (const role of ['left_foot', 'right_foot', 'left_hand', 'right_hand', 'head'] as const) expect(joints).toContain(roleJoint(made.summary, role));
    expect(skeletonJoints(fromFns(wasm), 'gltf', new TextEncoder().encode('not a glTF'))).toEqual([]);
  });
});
