import { describe, expect, it } from 'vitest';
import { clockValue, makeLayout, portValue, Timeline } from './timeline';
import type { FrameBatch } from './protocol';

const layout = makeLayout(
  [
    { node: 'k', port: 'out', type: 'scalar' },
    { node: 'b', port: 'out', type: 'bool' },
    { node: 'c', port: 'out', type: 'vec3' },
  ],
  ['s'],
);

/** A batch of frames at `times` whose values encode the time (k = t, b = t > 1, c = t, 2t, 3t). */
function batch(times: number[]): FrameBatch {
  return {
    times: Float64Array.from(times),
    poses: new Float32Array(times.flatMap((t) => [t, 1, 0, 0, 0, 0, 1])),
    values: new Float32Array(times.flatMap((t) => [t, t > 1 ? 1 : 0, t, 2 * t, 3 * t])),
    clocks: new Float32Array(times.map((t) => (t > 2 ? NaN : t / 2))),
  };
}

const frames = (from: number, to: number, dt = 0.5) => {
  const out: number[] = [];
  for (let t = from; t <= to + 1e-9; t += dt) out.push(Number(t.toFixed(6)));
  return out;
};

describe('timeline', () => {
  it('splits batches into frames and reads ports and clocks by name', () => {
    const tl = new Timeline(30);
    tl.addBatch(batch([0, 0.5, 1, 1.5, 2.5]), layout);
    expect(tl.length).toBe(5);
    const f = tl.at(1.5)!;
    expect(f.time).toBe(1.5);
    expect(portValue(f, 'k.out')).toBe(1.5);
    expect(portValue(f, 'b.out')).toBe(true);
    expect(portValue(f, 'c.out')).toEqual([1.5, 3, 4.5]);
    expect(portValue(f, 'nope.out')).toBeUndefined();
    expect(clockValue(f, 's')).toBe(0.75);
    expect(clockValue(tl.at(2.5)!, 's')).toBeNull(); // NaN: the trajectory rests
    expect(Array.from(f.poses.slice(0, 2))).toEqual([1.5, 1]);
  });

  it('keeps only the last seconds, replaces a frame posted again and starts over after a reset', () => {
    const tl = new Timeline(2);
    tl.addBatch(batch(frames(0, 5)), layout);
    expect(tl.first!.time).toBe(3);
    expect(tl.last!.time).toBe(5);
    const v = tl.version;
    tl.addBatch(batch([5]), makeLayout([{ node: 'x', port: 'out', type: 'scalar' }], []));
    expect(tl.length).toBe(5);
    expect(portValue(tl.last!, 'x.out')).toBe(5);
    expect(tl.version).toBeGreaterThan(v);
    tl.addBatch(batch([0]), layout); // time went back: a reset
    expect(tl.length).toBe(1);
    expect(tl.first!.time).toBe(0);
  });

  it('finds the nearest frame and iterates a range', () => {
    const tl = new Timeline(30);
    tl.addBatch(batch(frames(0, 3)), layout);
    expect(tl.at(1.2)!.time).toBe(1);
    expect(tl.at(1.3)!.time).toBe(1.5);
    expect(tl.at(-5)!.time).toBe(0);
    expect(tl.at(99)!.time).toBe(3);
    expect([...tl.range(0.9, 2)].map((f) => f.time)).toEqual([1, 1.5, 2]);
    expect(new Timeline().at(1)).toBeNull();
  });

  it('stays bounded over a long run', () => {
    const tl = new Timeline(1);
    for (let k = 0; k < 5000; k++) tl.addBatch(batch([k / 60]), layout);
    expect(tl.length).toBe(61);
    expect(tl.first!.time).toBeCloseTo(tl.last!.time - 1, 6);
  });
});
