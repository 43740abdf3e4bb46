import { describe, expect, it } from 'vitest';
import { WORLDS, withWorld, worldChoice } from '../worlds';

describe('the world picker', () => {
  it('offers every shipped world', () => {
    const names = WORLDS.map((w) => w.name);
    for (const n of ['slope-up-5', 'stairs-down-15cm', 'rubble', 'beam', 'ice']) expect(names).toContain(n);
    expect(WORLDS.find((w) => w.name === 'ice')?.description).toMatch(/0\.2/);
  });
  it('reads and writes the document world', () => {
    const doc = { format: 'mnet-graph/1', nodes: [], edges: [] };
    expect(worldChoice((doc as Record<string, unknown>).world)).toBe('');
    const named = withWorld(doc, 'rubble');
    expect(named.world).toBe('rubble');
    expect(worldChoice(named.world)).toBe('rubble');
    expect('world' in withWorld(named, '')).toBe(false);
    expect(worldChoice({ format: 'mnet-world/1', boxes: [] })).toBe('embedded');
  });
});
