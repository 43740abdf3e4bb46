import { describe, expect, it } from 'vitest';
import { fitView, fromX, fromY, grid, handlePoint, slopeFromHandle, snap, toX, toY } from './curveView';

describe('curve view', () => {
  const v = fitView(2, [0, 1], 600, 200);

  it('shows the duration and what comes after it, fitting the values', () => {
    expect(v.t1).toBeCloseTo(3, 6);
    expect(v.v0).toBeLessThan(0);
    expect(v.v1).toBeGreaterThan(1);
    expect(fromX(v, toX(v, 1.3))).toBeCloseTo(1.3, 9);
    expect(fromY(v, toY(v, 0.4))).toBeCloseTo(0.4, 9);
    const flat = fitView(1, [0.5, 0.5], 100, 100);
    expect(flat.v1 - flat.v0).toBeGreaterThan(0.9);
    expect(fitView(1, [], 100, 100, [0, 1]).v0).toBeLessThan(0);
  });

  it('snaps to the grid it draws', () => {
    const g = grid(v);
    expect(g.dt).toBeCloseTo(0.1, 9);
    expect(snap(0.437, g.dt)).toBeCloseTo(0.4, 9);
    expect(g.t).toContain(0.5);
  });

  it('puts tangent handles along the slope and reads the slope back', () => {
    for (const slope of [0, 1.5, -3]) {
      const h = handlePoint(v, 1, 0.5, slope, 'out');
      expect(slopeFromHandle(v, 1, 0.5, h.x, h.y, 'out')).toBeCloseTo(slope, 6);
      const i = handlePoint(v, 1, 0.5, slope, 'in');
      expect(i.x).toBeLessThan(toX(v, 1));
      expect(slopeFromHandle(v, 1, 0.5, i.x, i.y, 'in')).toBeCloseTo(slope, 6);
    }
    // a handle dragged across its key stays on its side
    expect(Number.isFinite(slopeFromHandle(v, 1, 0.5, toX(v, 1) - 50, 10, 'out'))).toBe(true);
  });
});
