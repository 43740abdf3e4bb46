import { describe, expect, it } from 'vitest';
import { angleDirection, describePush, pushForce } from './push';

describe('push tool forces', () => {
  it('names directions in the character frame (facing +z, left +x)', () => {
    expect(pushForce('backward', 150)).toEqual([0, 0, -150]);
    expect(pushForce('left', 100)).toEqual([100, 0, 0]);
    expect(pushForce('up', 10)).toEqual([0, 10, 0]);
  });

  it('turns an angle into a unit direction', () => {
    expect(angleDirection(0, 0)).toEqual([0, 0, 1]);
    const l = angleDirection(90, 0);
    expect(l[0]).toBeCloseTo(1, 12);
    expect(l[2]).toBeCloseTo(0, 12);
    const d = angleDirection(30, 45);
    expect(Math.hypot(...d)).toBeCloseTo(1, 12);
    expect(pushForce('angle', 200, 180, 0)[2]).toBeCloseTo(-200, 9);
  });

  it('describes a push', () => {
    expect(describePush({ body: 'torso', direction: 'backward', force: 150, duration: 0.2, at: 1 })).toBe('150 N backward on torso for 0.2 s at 1 s');
  });
});
