import { describe, expect, it } from 'vitest';
import { checkPoseBuffer, parseBodies, poseAt, poseIsFinite, posesByName, rootIndex } from './poses';
import type { BodyInfo } from './protocol';

const bodies: BodyInfo[] = [
  { name: 'torso', size: [0.3, 0.3, 0.2], side: 'center' },
  { name: 'pelvis', size: [0.3, 0.2, 0.2], side: 'center' },
];
const buf = new Float32Array([0, 1.4, 0, 0, 0, 0, 1, 0.5, 0.98, -0.25, 0, 0.7071068, 0, 0.7071068]);

describe('pose buffer', () => {
  it('decodes position and quaternion of each body', () => {
    const p = poseAt(buf, 1);
    expect(p.position).toEqual([0.5, Math.fround(0.98), -0.25]);
    expect(p.quaternion[1]).toBeCloseTo(0.7071068, 6);
    expect(p.quaternion[3]).toBeCloseTo(0.7071068, 6);
    expect(poseAt(buf, 0).position[1]).toBeCloseTo(1.4, 6);
  });

  it('refuses an index outside the buffer', () => {
    expect(() => poseAt(buf, 2)).toThrow(RangeError);
    expect(() => poseAt(buf, -1)).toThrow(RangeError);
  });

  it('checks the length against the body count', () => {
    expect(() => checkPoseBuffer(buf, 2)).not.toThrow();
    expect(() => checkPoseBuffer(buf, 3)).toThrow(/14 floats, expected 3 bodies x 7 = 21/);
  });

  it('maps poses by name', () => {
    const m = posesByName(bodies, buf);
    expect(Object.keys(m)).toEqual(['torso', 'pelvis']);
    expect(m.pelvis.position[0]).toBe(0.5);
  });

  it('flags non-finite poses', () => {
    const bad = buf.slice();
    bad[9] = NaN;
    expect(poseIsFinite(bad, 0)).toBe(true);
    expect(poseIsFinite(bad, 1)).toBe(false);
  });

  it('follows the pelvis when there is one', () => {
    expect(rootIndex(bodies)).toBe(1);
    expect(rootIndex([bodies[0]])).toBe(0);
  });
});

describe('parseBodies', () => {
  it('parses the core body list', () => {
    const b = parseBodies('[{"name":"left_foot","size":[0.1,0.05,0.24],"side":"left"},{"name":"x","size":[1,1,1]}]');
    expect(b).toEqual([
      { name: 'left_foot', size: [0.1, 0.05, 0.24], side: 'left' },
      { name: 'x', size: [1, 1, 1], side: 'center' },
    ]);
  });

  it('names the bad entry', () => {
    expect(() => parseBodies('{}')).toThrow(/not an array/);
    expect(() => parseBodies('[{"size":[1,1,1]}]')).toThrow(/body 0 has no name/);
    expect(() => parseBodies('[{"name":"head","size":[1,0,1]}]')).toThrow(/"head" has a bad size/);
    expect(() => parseBodies('nope')).toThrow(/not JSON/);
  });
});
