/** The curve editor draws what the real core samples (no curve is evaluated in TS). */
import { describe, expect, it } from 'vitest';
import { testCore } from '../document/testCore';
import { curveSpec } from './curveKind';
import { sampleNode } from './curveSamples';

const core = testCore();

describe('curve samples from the core', () => {
  it('picks the editor from the catalog param kinds', () => {
    const kind = (type: string) => curveSpec(core.catalog, { id: 'x', type })?.kind ?? null;
    expect(kind('spline')).toBe('spline');
    expect(kind('step')).toBe('step');
    expect(kind('samples')).toBe('dense');
    expect(kind('constant')).toBeNull();
    expect(kind('output')).toBeNull();
    expect(curveSpec(core.catalog, { id: 'x', type: 'spline' })?.modes).toEqual(['loop', 'once', 'hold']);
  });

  it('samples a spline with its tangent modes and a step function with its intervals', () => {
    const s = sampleNode(core, { id: 's', type: 'spline', params: { mode: 'hold', points: [{ t: 0, v: 0, tangent: 'linear' }, { t: 1, v: 2, tangent: 'linear' }] } }, 1);
    if ('error' in s) throw new Error(s.error);
    // a straight line 0 -> 2 over the duration, then held
    s.times.forEach((t, i) => expect(s.values[i]).toBeCloseTo(t <= 1 ? 2 * t : 2, 4));
    expect(s.knots![0].out).toBeCloseTo(2, 6);
    const g = sampleNode(core, { id: 'g', type: 'step', params: { duration: 0.6, points: [{ t: 0, v: 1 }, { t: 0.3, v: 0 }] } }, 0.6);
    if ('error' in g) throw new Error(g.error);
    expect(g.intervals!.map((i) => i.value)).toEqual([true, false, true]);
  });

  it('says what is wrong with bad points, naming the node', () => {
    const r = sampleNode(core, { id: 'bad', type: 'spline', params: { points: [{ t: 0.5, v: 0 }, { t: 0.1, v: 1 }] } }, 1);
    expect('error' in r && r.error).toMatch(/bad.*points/);
    const m = sampleNode(core, { id: 'm', type: 'spline', params: { points: [{ t: 0, v: 0, tangent: 'wobbly' }] } }, 1);
    expect('error' in m && m.error).toMatch(/tangent/);
  });
});
