import { describe, expect, it } from 'vitest';
import { makeLayout, Timeline } from '../sim/timeline';
import { laneData, scopeWindow } from './lanes';
import { ScopeStore } from './ScopeStore';

function timeline(): Timeline {
  const tl = new Timeline(30);
  const layout = makeLayout(
    [
      { node: 'k', port: 'out', type: 'scalar' },
      { node: 'b', port: 'out', type: 'bool' },
      { node: 'c', port: 'out', type: 'vec3' },
    ],
    [],
  );
  const times = Array.from({ length: 61 }, (_, i) => i / 10);
  tl.addBatch(
    {
      times: Float64Array.from(times),
      poses: new Float32Array(times.length * 7),
      values: new Float32Array(times.flatMap((t) => [Math.sin(t), t >= 3 ? 1 : 0, t, -t, 0])),
      clocks: new Float32Array(0),
    },
    layout,
  );
  return tl;
}

describe('scope lanes', () => {
  it('plots the window of sim time, per component, with its range', () => {
    const tl = timeline();
    const d = laneData(tl, 'c.out', 1, 2);
    expect(d.kind).toBe('vec3');
    expect(d.times.length).toBe(11);
    expect(d.series.length).toBe(3);
    expect(d.series[1][0]).toBeCloseTo(-1, 6);
    expect(d.min).toBeCloseTo(-2, 5);
    expect(d.max).toBeCloseTo(2, 5);
    const b = laneData(tl, 'b.out', 2, 4);
    expect(b.kind).toBe('bool');
    expect([b.min, b.max]).toEqual([0, 1]);
    expect(b.series[0][b.times.indexOf(3)]).toBe(1);
    expect(laneData(tl, 'gone.out', 0, 6).kind).toBe('missing');
  });

  it('ends the window now, or around the frame being viewed', () => {
    expect(scopeWindow(0, 20, null, 5)).toEqual([15, 20]);
    expect(scopeWindow(0, 20, 10, 5)).toEqual([6.25, 11.25]);
    // near the start of the kept frames the window does not run before them
    expect(scopeWindow(0, 20, 1, 5)).toEqual([0, 5]);
  });

  it('keeps the scoped ports in storage', () => {
    const mem = new Map<string, string>();
    const storage = { getItem: (k: string) => mem.get(k) ?? null, setItem: (k: string, v: string) => void mem.set(k, v) } as Storage;
    const s = new ScopeStore(storage);
    expect(s.add('k.out')).toBe(true);
    expect(s.add('k.out')).toBe(false);
    s.add('b.out', 'mod.step ← b.out');
    expect(new ScopeStore(storage).getEntries()).toEqual([
      { ref: 'k.out', label: 'k.out' },
      { ref: 'b.out', label: 'mod.step ← b.out' },
    ]);
    s.remove('k.out');
    expect(new ScopeStore(storage).getEntries().map((e) => e.ref)).toEqual(['b.out']);
  });
});
