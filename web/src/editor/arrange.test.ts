/** Arrange on the shipped graphs, with the real core's catalog: no two boxes overlap,
 *  no frame overlaps another or a node not its own, every wire runs left to right, the
 *  outputs share the last column (of their frame, when framed), and nothing but positions
 *  changes. */
import { readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { graphFile, testCore } from '../document/testCore';
import { parseDoc } from '../document/store';
import { parseRef, type GraphDoc } from '../document/types';
import { editorOf } from '../document/editorData';
import { arrangeLayout, withLayout } from './arrange';
import { frameRect, overlaps as hit } from './frameGeometry';
import { nodeData } from './flowModel';
import { estimateNodeSize } from './nodeSize';

const shipped = readdirSync(fileURLToPath(new URL('../../../graphs', import.meta.url)))
  .filter((f) => f.endsWith('.json') && !f.endsWith('.archive.json'))
  .map((f) => f.replace(/\.json$/, ''));

function boxes(doc: GraphDoc) {
  const catalog = testCore().catalog;
  return new Map(
    doc.nodes.map((n) => {
      const { width, height } = estimateNodeSize(nodeData(catalog, doc, n));
      return [n.id, { x: n.position![0], y: n.position![1], width, height }];
    }),
  );
}

describe('arrange', () => {
  it('finds the shipped graphs', () => expect(shipped).toContain('walk'));

  for (const name of shipped) {
    it(`${name}: no overlaps, wires left to right, outputs last`, async () => {
      const doc = parseDoc(graphFile(name));
      const laid = withLayout(doc, await arrangeLayout(testCore().catalog, doc));
      const b = [...boxes(laid).entries()];
      const overlaps = [];
      for (let i = 0; i < b.length; i++) {
        for (let j = i + 1; j < b.length; j++) {
          const [p, q] = [b[i][1], b[j][1]];
          if (p.x < q.x + q.width && q.x < p.x + p.width && p.y < q.y + q.height && q.y < p.y + p.height) overlaps.push(`${b[i][0]}/${b[j][0]}`);
        }
      }
      expect(overlaps).toEqual([]);
      const at = boxes(laid);
      const backwards = laid.edges.filter((e) => {
        const f = at.get(parseRef(e.from).node)!;
        const t = at.get(parseRef(e.to).node)!;
        return f.x + f.width >= t.x;
      });
      expect(backwards).toEqual([]);
      // frames: around their members, apart from each other and from every other node
      const frames = editorOf(laid).frames.map((f) => ({ f, r: frameRect(f.nodes.map((id) => at.get(id)!))! }));
      const covered = frames.flatMap(({ f, r }) => [
        ...frames.filter((g) => g.f.id > f.id && hit(r, g.r)).map((g) => `${f.id}/${g.f.id}`),
        ...[...at].filter(([id, b]) => !f.nodes.includes(id) && hit(r, b)).map(([id]) => `${f.id}/${id}`),
      ]);
      expect(covered).toEqual([]);
      // the outputs of each frame (and of the nodes in none) share its last column
      const groups = [...frames.map(({ f }) => new Set(f.nodes)), new Set(laid.nodes.map((n) => n.id).filter((id) => !frames.some(({ f }) => f.nodes.includes(id))))];
      for (const g of groups) {
        const inG = laid.nodes.filter((n) => g.has(n.id));
        const outputs = inG.filter((n) => n.type === 'output').map((n) => n.position![0]);
        const others = inG.filter((n) => n.type !== 'output').map((n) => n.position![0]);
        if (outputs.length) {
          expect(new Set(outputs).size).toBe(1);
          if (others.length) expect(Math.max(...others)).toBeLessThan(outputs[0]);
        }
      }
      if (name === 'walk') expect(frames.length).toBe(6);
      // only positions move: the rest of the file means the same
      const strip = (d: GraphDoc) => JSON.stringify({ ...d, nodes: d.nodes.map(({ position: _p, ...n }) => n) });
      expect(strip(laid)).toBe(strip(doc));
    }, 30_000);
  }
});
