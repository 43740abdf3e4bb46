import { describe, expect, it } from 'vitest';
import { graphFile } from '../document/testCore';
import { parseDoc } from '../document/store';
import type { GraphDoc } from '../document/types';
import { diffDocs, isEmptyDiff, showValue, unionView } from './diff';

const base = (): GraphDoc => ({
  format: 'mnet-graph/1',
  settings: { physics_hz: 1200 },
  nodes: [
    { id: 'clock', type: 'time', position: [0, 0] },
    { id: 'gain', type: 'constant', params: { value: 2 }, position: [200, 0] },
    { id: 'out', type: 'joint_targets', params: { channels: ['joint/left_knee/angle/x'] }, position: [400, 0] },
  ],
  edges: [
    { from: 'clock.out', to: 'out.in' },
    { from: 'gain.out', to: 'out.gain' },
  ],
});

describe('diffDocs', () => {
  it('finds nothing between a graph and itself', () => {
    const walk = parseDoc(graphFile('walk'));
    expect(isEmptyDiff(diffDocs(walk, structuredClone(walk)))).toBe(true);
  });

  it('lists added and removed nodes and wires', () => {
    const a = base();
    const b = base();
    b.nodes = b.nodes.filter((n) => n.id !== 'clock');
    b.nodes.push({ id: 'wave', type: 'sine', params: { period: 1 }, position: [0, 100] });
    b.edges = [{ from: 'gain.out', to: 'out.gain' }, { from: 'wave.out', to: 'out.in' }];
    const d = diffDocs(a, b);
    expect(d.added.map((n) => n.id)).toEqual(['wave']);
    expect(d.removed.map((n) => n.id)).toEqual(['clock']);
    expect(d.addedEdges).toEqual([{ from: 'wave.out', to: 'out.in' }]);
    expect(d.removedEdges).toEqual([{ from: 'clock.out', to: 'out.in' }]);
    expect(d.changed).toEqual([]);
  });

  it('gives each changed parameter, type and label with its old and new value', () => {
    const a = base();
    const b = base();
    b.nodes[1] = { ...b.nodes[1], params: { value: 3.5, extra: true }, label: 'Knee gain' };
    b.nodes[2] = { ...b.nodes[2], type: 'joint_targets_2' };
    const d = diffDocs(a, b);
    expect(d.changed).toEqual([
      {
        id: 'gain',
        type: 'constant',
        changes: [
          { path: 'label', before: undefined, after: 'Knee gain' },
          { path: 'params.extra', before: undefined, after: true },
          { path: 'params.value', before: 2, after: 3.5 },
        ],
      },
      { id: 'out', type: 'joint_targets_2', changes: [{ path: 'type', before: 'joint_targets', after: 'joint_targets_2' }] },
    ]);
  });

  it('tells a move from a change, and sees other sections', () => {
    const a = base();
    const b = base();
    b.nodes[0] = { ...b.nodes[0], position: [10, 10] };
    b.settings = { physics_hz: 600 };
    const d = diffDocs(a, b);
    expect(d.changed).toEqual([]);
    expect(d.moved).toEqual(['clock']);
    expect(d.sections).toEqual([{ path: 'settings', before: { physics_hz: 1200 }, after: { physics_hz: 600 } }]);
  });

  it('reads a real edit of the walk: one gain changed', () => {
    const a = parseDoc(graphFile('walk'));
    const b = structuredClone(a);
    const n = b.nodes.find((x) => x.params && typeof Object.values(x.params)[0] === 'number')!;
    const key = Object.keys(n.params!)[0];
    const old = n.params![key] as number;
    n.params![key] = old + 1;
    const d = diffDocs(a, b);
    expect(d.changed).toEqual([{ id: n.id, type: n.type, changes: [{ path: `params.${key}`, before: old, after: old + 1 }] }]);
    expect(d.added.length + d.removed.length + d.addedEdges.length + d.removedEdges.length).toBe(0);
  });
});

describe('unionView', () => {
  it('draws the newer graph plus what was removed, each with its status', () => {
    const a = base();
    const b = base();
    b.nodes = b.nodes.filter((n) => n.id !== 'clock');
    b.nodes.push({ id: 'wave', type: 'sine', position: [0, 100] });
    b.nodes[0] = { ...b.nodes[0], params: { value: 4 } };
    b.edges = [{ from: 'gain.out', to: 'out.gain' }];
    const u = unionView(a, b);
    expect(u.doc.nodes.map((n) => n.id).sort()).toEqual(['clock', 'gain', 'out', 'wave']);
    expect(Object.fromEntries(u.nodes)).toEqual({ gain: 'changed', out: 'same', wave: 'added', clock: 'removed' });
    expect(Object.fromEntries(u.edges)).toEqual({ 'gain.out->out.gain': 'same', 'clock.out->out.in': 'removed' });
  });
});

describe('showValue', () => {
  it('keeps numbers readable and cuts long values', () => {
    expect(showValue(230)).toBe('230');
    expect(showValue(undefined)).toBe('(none)');
    expect(showValue('a')).toBe('"a"');
    expect(showValue(Array.from({ length: 50 }, (_, i) => i), 20)).toHaveLength(20);
  });
});
