/**
 * BVH round trip on real simulated motion: the real wasm core runs the stand graph with a
 * push, the clip is exported, read back by the core's BVH parser and forward kinematics
 * (not the exporter's code), and every body's pose must come back.
 */
import { describe, expect, it } from 'vitest';
import * as wasm from '../wasm/sim_core.js';
import { graphFile, testCore } from '../document/testCore';
import { BVH_UNITS_PER_METRE, toBvh } from './bvh';
import { bodyPoses, parseBvh } from './bvhRead';
import { parseCharacter, type Clip } from './clip';
import { Euler, Quaternion, Vector3 } from 'three';
import { bvhName, buildSkeleton } from './skeleton';

testCore(); // initialises the wasm module

function simulate(seconds: number): Clip {
  const sim = new wasm.Sim(graphFile('stand'));
  const character = parseCharacter(sim.character_json());
  const frames = [];
  sim.push('torso', 60, 0, -120, 0.25);
  for (let k = 0; k < seconds * 60; k++) {
    sim.step_frames(1);
    frames.push({ time: sim.time(), poses: sim.poses() });
  }
  sim.free();
  return { character, frameTime: 1 / 60, frames };
}

describe('BVH export', () => {
  it('names the limbs as Mixamo / CMU do and hangs a hand off each forearm', () => {
    expect(bvhName('left_upper_leg')).toBe('LeftUpLeg');
    expect(bvhName('pelvis')).toBe('Hips');
    const sim = new wasm.Sim(graphFile('stand'));
    const skel = buildSkeleton(parseCharacter(sim.character_json()));
    sim.free();
    expect(skel[0].name).toBe('Hips');
    expect(skel.map((j) => j.name)).toEqual(expect.arrayContaining(['Spine', 'Chest', 'Head', 'LeftArm', 'LeftForeArm', 'LeftHand', 'RightFoot']));
    expect(skel.length).toBe(16);
  });

  it("writes three's 'ZYX' Euler angles, which are BVH's Zrotation Yrotation Xrotation (q = Rz·Ry·Rx)", () => {
    const about = (axis: Vector3, rad: number) => new Quaternion().setFromAxisAngle(axis, rad);
    for (const [x, y, z] of [[0.3, -0.4, 1.2], [-2, 0.1, 0.5], [0, 0, 0]]) {
      const q = about(new Vector3(0, 0, 1), z).multiply(about(new Vector3(0, 1, 0), y)).multiply(about(new Vector3(1, 0, 0), x));
      const e = new Euler().setFromQuaternion(q, 'ZYX');
      expect([e.x, e.y, e.z].map((a, i) => a - [x, y, z][i]).every((d) => Math.abs(d) < 1e-9)).toBe(true);
      expect(new Quaternion().setFromEuler(e).angleTo(q)).toBeLessThan(1e-7);
    }
  });

  it('re-imports with the same poses', () => {
    const clip = simulate(2);
    const text = toBvh(clip);
    expect(text.startsWith('HIERARCHY\nROOT Hips\n')).toBe(true);
    expect(text).toContain(`Frames: ${clip.frames.length}\nFrame Time: 0.0166667`);
    const back = bodyPoses(parseBvh(text), clip.character, BVH_UNITS_PER_METRE);
    expect(back.length).toBe(clip.frames.length);
    expect(parseBvh(text).frames).toBe(clip.frames.length);
    let rot = 0;
    let pos = 0;
    let moved = 0;
    const first = clip.frames[0].poses;
    clip.frames.forEach((f, i) => {
      for (let b = 0; b < clip.character.bodies.length; b++) {
        const o = b * 7;
        const q = (a: Float32Array) => new Quaternion().fromArray(a, o + 3).normalize(); // f32: a hair off unit length
        rot = Math.max(rot, q(f.poses).angleTo(q(back[i])));
        pos = Math.max(pos, Math.hypot(f.poses[o] - back[i][o], f.poses[o + 1] - back[i][o + 1], f.poses[o + 2] - back[i][o + 2]));
        moved = Math.max(moved, Math.hypot(f.poses[o] - first[o], f.poses[o + 2] - first[o + 2]));
      }
    });
    console.log(`BVH round trip over ${clip.frames.length} frames: worst rotation ${(rot * 180 / Math.PI).toFixed(5)} deg, worst body position ${(pos * 1000).toFixed(3)} mm (bodies moved up to ${(moved * 1000).toFixed(0)} mm)`);
    expect(moved).toBeGreaterThan(0.02); // the push made motion to check
    expect(rot).toBeLessThan((0.01 * Math.PI) / 180); // 4 decimals of a degree
    expect(pos).toBeLessThan(0.002); // the joints of the simulation are soft by < 2 mm
  });

  it("says where a broken file is broken (the core's line-numbered messages)", () => {
    expect(() => parseBvh('HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n')).toThrow('BVH line 4: the file ends where OFFSET z was expected');
    expect(() => parseBvh('HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n}\n')).toThrow(/^BVH line 4: OFFSET z: /);
    expect(() => parseBvh('hello')).toThrow('BVH line 1: expected HIERARCHY at the start of a BVH file, found "hello"');
  });
});
