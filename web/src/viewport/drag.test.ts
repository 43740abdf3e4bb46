import { describe, expect, it } from 'vitest';
import { dragForce, followAlpha, length, rayPlane } from './drag';

const spring = { stiffness: 1000, damping: 50, maxForce: 300 };

describe('dragForce', () => {
  it('is proportional to the distance below the clamp', () => {
    const f = dragForce([0, 1, 0], [0.1, 1, 0], [0, 0, 0], spring);
    expect(f[0]).toBeCloseTo(100, 9);
    expect(f[1]).toBeCloseTo(0, 9);
    const f2 = dragForce([0, 1, 0], [0.2, 1, 0], [0, 0, 0], spring);
    expect(f2[0]).toBeCloseTo(200, 9);
  });

  it('is zero when the cursor is on the anchor and it is at rest', () => {
    expect(length(dragForce([1, 2, 3], [1, 2, 3], [0, 0, 0], spring))).toBe(0);
  });

  it('clamps the magnitude and keeps the direction', () => {
    const f = dragForce([0, 0, 0], [3, 4, 0], [0, 0, 0], spring); // 5000 N unclamped
    expect(length(f)).toBeCloseTo(300, 9);
    expect(f[0] / f[1]).toBeCloseTo(3 / 4, 9);
  });

  it('damps the anchor velocity', () => {
    const f = dragForce([0, 0, 0], [0, 0, 0], [2, 0, 0], spring);
    expect(f[0]).toBeCloseTo(-100, 9);
    expect(Math.abs(f[1]) + Math.abs(f[2])).toBe(0);
  });

  it('gives zero for non-finite input', () => {
    expect(dragForce([NaN, 0, 0], [0, 0, 0], [0, 0, 0], spring)).toEqual([0, 0, 0]);
  });
});

describe('rayPlane', () => {
  it('hits a plane facing the ray', () => {
    const p = rayPlane([0, 1, 5], [0, 0, -1], [0, 0, 0], [0, 0, 1]);
    expect(p).toEqual([0, 1, 0]);
  });
  it('misses a parallel plane or one behind the origin', () => {
    expect(rayPlane([0, 1, 5], [1, 0, 0], [0, 0, 0], [0, 0, 1])).toBeNull();
    expect(rayPlane([0, 1, 5], [0, 0, 1], [0, 0, 0], [0, 0, 1])).toBeNull();
  });
});

describe('followAlpha', () => {
  it('closes half the gap per half-life, independent of the step size', () => {
    expect(followAlpha(0.2, 0.2)).toBeCloseTo(0.5, 12);
    const a = followAlpha(0.1, 0.2);
    expect(1 - (1 - a) * (1 - a)).toBeCloseTo(0.5, 12);
  });
  it('handles degenerate inputs', () => {
    expect(followAlpha(0, 0.2)).toBe(0);
    expect(followAlpha(0.1, 0)).toBe(1);
  });
});
