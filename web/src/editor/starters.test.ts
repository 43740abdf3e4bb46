/** The New menu's templates are graph files the core accepts (graphs/templates is not one of
 *  the folders the core's own graph-file test reads). */
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { testCore } from '../document/testCore';

const dir = fileURLToPath(new URL('../../../graphs/templates/', import.meta.url));
const files = readdirSync(dir).filter((f) => f.endsWith('.json'));

describe('New templates', () => {
  it('ships a blank document and two starters', () => expect(files.sort()).toEqual(['blank.json', 'gait-start.json', 'stand-start.json']));
  for (const f of files) {
    it(`${f} validates in the core without warnings`, () => {
      const r = testCore().validate(readFileSync(dir + f, 'utf8'));
      expect(r.errors).toEqual([]);
      expect(r.ok).toBe(true);
      expect(r.warnings).toEqual([]);
    });
  }
  it('the gait skeleton drives stance from a step function and has a clock', () => {
    const g = JSON.parse(readFileSync(dir + 'gait-start.json', 'utf8')) as { nodes: { id: string; type: string; params?: { channels?: string[] } }[]; edges: { from: string; to: string }[] };
    const stanceOut = g.nodes.find((n) => n.params?.channels?.includes('stance'))!;
    const feed = g.edges.find((e) => e.to === `${stanceOut.id}.in`)!.from.split('.')[0];
    expect(g.nodes.find((n) => n.id === feed)?.type).toBe('step');
    expect(g.nodes.some((n) => n.type === 'clock')).toBe(true);
  });
});
