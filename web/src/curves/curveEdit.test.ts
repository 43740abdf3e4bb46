import { describe, expect, it } from 'vitest';
import { addEdge, addKey, flipHold, holdAt, keyMode, moveEdge, moveKey, removeAt, setMode, setSlope, shiftValues, type SplinePoint } from './curveEdit';

const pts: SplinePoint[] = [
  { t: 0, v: 0 },
  { t: 0.5, v: 1, in: 2, out: 2 },
  { t: 1, v: 0, tangent: 'flat' },
];

describe('curve edits', () => {
  it('names the tangent mode of a key', () => {
    expect(pts.map(keyMode)).toEqual(['auto', 'free', 'flat']);
  });

  it('moves a key but keeps it between its neighbours and inside the duration', () => {
    expect(moveKey(pts, 1, 0.7, 2, 1)[1]).toMatchObject({ t: 0.7, v: 2, in: 2 });
    expect(moveKey(pts, 1, 5, 0, 1)[1].t).toBeCloseTo(0.999, 6);
    expect(moveKey(pts, 0, -1, 0, 1)[0].t).toBe(0);
    expect(moveKey(pts, 2, 3, 0, 1)[2].t).toBe(1);
  });

  it('adds keys in time order and refuses one on top of another', () => {
    const a = addKey(pts, 0.25, 0.5, 1)!;
    expect(a.index).toBe(1);
    expect(a.points.map((p) => p.t)).toEqual([0, 0.25, 0.5, 1]);
    expect(addKey(pts, 0.5004, 0, 1)).toBeNull();
    expect(removeAt(pts, 1)!.map((p) => p.t)).toEqual([0, 1]);
    expect(removeAt([pts[0]], 0)).toBeNull();
  });

  it('sets modes (dropping hand-set slopes) and slopes from a dragged handle', () => {
    expect(setMode(pts, 1, 'linear')[1]).toEqual({ t: 0.5, v: 1, tangent: 'linear' });
    expect(setMode(pts, 2, 'auto')[2]).toEqual({ t: 1, v: 0 });
    // aligned by default, one side with Alt; a flat key becomes free
    expect(setSlope(pts, 2, 'out', 3, false)[2]).toEqual({ t: 1, v: 0, in: 3, out: 3 });
    expect(setSlope(pts, 1, 'in', -1, true)[1]).toMatchObject({ in: -1, out: 2 });
    // a step key keeps holding and takes the incoming slope only
    const step = setMode(pts, 0, 'step');
    expect(setSlope(step, 0, 'out', 4, false)[0]).toEqual({ t: 0, v: 0, tangent: 'step', in: 4 });
  });

  it('edits step points: edges move, split holds and flip; holds are found by time', () => {
    const s = [
      { t: 0, v: 1 },
      { t: 0.5, v: 0 },
    ];
    expect(moveEdge(s, 1, 0.7, 1)[1].t).toBe(0.7);
    expect(moveEdge(s, 1, -3, 1)[1].t).toBeCloseTo(0.001, 6);
    const a = addEdge(s, 0.75, false, 1)!;
    expect(a.points[2]).toEqual({ t: 0.75, v: 1 });
    expect(flipHold(s, 0)[0].v).toBe(0);
    expect(holdAt(s, 0.6)).toBe(1);
    expect(holdAt([{ t: 0.2, v: 1 }], 0.1)).toBe(-1);
  });

  it('offsets dense samples', () => {
    expect(shiftValues([0, 0.5], 0.25)).toEqual([0.25, 0.75]);
  });
});
