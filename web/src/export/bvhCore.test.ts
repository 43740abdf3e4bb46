/**
 * The exported BVH read by the core's own motion-capture importer (`import_bvh_json`, the
 * mocap module) and played back kinematically: the joints come back with the simulated
 * angles. The importer retargets (it rebuilds each shin from the leg's points and keeps an
 * ankle's two free axes, and its playback keeps a stance foot planted), so ankles and the
 * root are compared more loosely than the rest; the numbers measured are printed.
 */
import { describe, expect, it } from 'vitest';
import * as wasm from '../wasm/sim_core.js';
import { graphFile, testCore } from '../document/testCore';
import { toBvh } from './bvh';
import { parseCharacter } from './clip';
import { Quaternion } from 'three';

testCore();
const DEG = 180 / Math.PI;

describe('BVH export read by the core importer', () => {
  it('maps every joint and plays back the simulated joint angles', () => {
    const sim = new wasm.Sim(graphFile('stand'));
    const character = parseCharacter(sim.character_json());
    const frames: Float32Array[] = [];
    sim.push('torso', 30, 0, -60, 0.25);
    for (let k = 0; k < 120; k++) {
      sim.step_frames(1);
      frames.push(sim.poses());
    }
    sim.free();
    const imported = JSON.parse(wasm.import_bvh_json(toBvh({ character, frameTime: 1 / 60, frames: frames.map((poses, k) => ({ time: (k + 1) / 60, poses })) }), 'round trip', false, 0, true));
    // every joint of the export is understood (Hips, Spine, ..., LeftHand), none ignored
    expect(imported.summary.joints_mapped.length).toBe(16);
    expect(imported.summary.joints_ignored).toEqual([]);
    expect(imported.summary.units).toBe('cm');

    // playback: the pose after k + 1 frames is the clip's frame k, as the simulated one was
    const play = new wasm.Sim(imported.graph);
    const back: Float32Array[] = [];
    for (let k = 0; k < 120; k++) {
      play.step_frames(1);
      back.push(play.poses());
    }
    play.free();
    const idx = new Map(character.bodies.map((b, i) => [b.name, i]));
    // normalised: f32 quaternions are a hair off unit length, which angleTo's acos magnifies
    const q = (p: Float32Array, i: number) => new Quaternion().fromArray(p, i * 7 + 3).normalize();
    const local = (p: Float32Array, parent: string, child: string) => q(p, idx.get(parent)!).invert().multiply(q(p, idx.get(child)!));
    const worst: Record<string, number> = {};
    let pelvisRot = 0;
    let pelvisPos = 0;
    const pv = idx.get(character.root)!;
    for (let k = 1; k < 119; k++) {
      for (const j of character.joints) {
        const e = local(frames[k], j.parent, j.child).angleTo(local(back[k], j.parent, j.child)) * DEG;
        worst[j.name] = Math.max(worst[j.name] ?? 0, e);
      }
      pelvisRot = Math.max(pelvisRot, q(frames[k], pv).angleTo(q(back[k], pv)) * DEG);
      pelvisPos = Math.max(pelvisPos, Math.hypot(...[0, 1, 2].map((c) => frames[k][pv * 7 + c] - back[k][pv * 7 + c])));
    }
    console.log(`core importer round trip: worst joint angle errors (deg) ${JSON.stringify(Object.fromEntries(Object.entries(worst).map(([k, v]) => [k, +v.toFixed(3)])))}; pelvis ${pelvisRot.toFixed(3)} deg, ${(pelvisPos * 1000).toFixed(1)} mm`);
    for (const [name, e] of Object.entries(worst)) expect(e, name).toBeLessThan(name.endsWith('ankle') ? 3 : 0.05);
    expect(pelvisRot).toBeLessThan(0.5);
    expect(pelvisPos).toBeLessThan(0.02);
  });
});
