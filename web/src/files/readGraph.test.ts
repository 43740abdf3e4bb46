/** Opening files with the real core: what opens, what is refused, and what the designer is told. */
import { describe, expect, it } from 'vitest';
import { graphFile, testCore } from '../document/testCore';
import { baseName, readGraphFile } from './readGraph';
import { fileNameFor } from './download';
import { GRAPH_FORMAT } from '../document/types';

const core = testCore();

describe('opening graph files', () => {
  it('opens a valid graph', () => {
    const r = readGraphFile(core, graphFile('stand'), 'stand.json');
    if ('error' in r) throw new Error(r.error);
    expect(r.report.ok).toBe(true);
    expect(r.doc.nodes.length).toBeGreaterThan(10);
    expect(r.notice).toEqual({ kind: 'info', text: 'Opened stand.json.' });
  });

  it('refuses what is not a graph, or of a newer format, with the core reason', () => {
    const bad = (text: string) => {
      const r = readGraphFile(core, text, 'x.json');
      if (!('error' in r)) throw new Error('opened');
      return r.error;
    };
    expect(bad('{"nodes": [')).toMatch(/^Could not open x.json: .*not valid JSON.*Your graph is kept\.$/);
    expect(bad('[1, 2, 3]')).toMatch(/not a graph file/);
    expect(bad('{"format": "mnet-graph/9", "nodes": []}')).toMatch(/unsupported graph format "mnet-graph\/9"; this build reads mnet-graph\/0, mnet-graph\/1, mnet-graph\/2\./);
  });

  it('migrates an older format', () => {
    const v0 = JSON.stringify({
      format: 'mnet-graph/0', name: 'old',
      nodes: [{ id: 'k', kind: 'constant', value: 0.25, x: 10, y: 20 }, { id: 'o', kind: 'output', channel: 'joint/left_knee/angle/x' }],
      links: [{ from: ['k', 'out'], to: ['o', 'in'] }],
    });
    const r = readGraphFile(core, v0, 'old.json');
    if ('error' in r) throw new Error(r.error);
    expect(r.doc.format).toBe(GRAPH_FORMAT);
    expect(r.doc.edges).toEqual([{ from: 'k.out', to: 'o.in' }]);
    expect(r.doc.nodes[0].position).toEqual([10, 20]);
  });

  it('opens a graph naming an unknown node type, saying which node shows as a placeholder', () => {
    const g = JSON.parse(graphFile('stand'));
    g.nodes.push({ id: 'mystery', type: 'flux_capacitor', params: {} });
    const r = readGraphFile(core, JSON.stringify(g), 'future.json');
    if ('error' in r) throw new Error(r.error);
    expect(r.doc.nodes.some((n) => n.id === 'mystery')).toBe(true);
    expect(r.notice.kind).toBe('error');
    expect(r.notice.text).toContain('node "mystery" (flux_capacitor) of a type this build does not know shows as a placeholder');
    expect(r.notice.text).toContain('keeps running the previous graph');
  });

  it('names files', () => {
    expect(baseName('C:\\graphs\\walk.JSON')).toBe('walk');
    expect(fileNameFor('My walk / v2', 'json')).toBe('My_walk_v2.json');
  });
});
