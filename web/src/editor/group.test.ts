/** Grouping into a template, checked by the real core: the grouped graph compiles to the same
 *  channels and node count, and behaves the same. */
import { describe, expect, it } from 'vitest';
import { paletteItems } from './Palette';
import { GraphStore, parseDoc } from '../document/store';
import { graphFile, testCore } from '../document/testCore';

const core = testCore();
const validate = (s: GraphStore) => core.validate(s.serialize()) as ReturnType<typeof core.validate> & { channels?: string[]; expanded_nodes?: number };

describe('group into a template (Ctrl+G)', () => {
  it('replaces the nodes by an instance whose ports carry the crossing wires', () => {
    const s = new GraphStore(parseDoc(graphFile('stand')));
    const before = validate(s);
    // a constant and the output it feeds, plus one more constant fed elsewhere
    const r = s.group(['knee_bend', 'knees', 'hip_bend']);
    if ('error' in r) throw new Error(r.error);
    const d = s.getDoc();
    expect(d.nodes.some((n) => n.id === 'knee_bend')).toBe(false);
    const inst = d.nodes.find((n) => n.id === r.instance)!;
    expect(inst).toMatchObject({ type: 'template', params: { template: 'group' } });
    const t = d.templates![0];
    expect((t.nodes as { id: string }[]).map((n) => n.id)).toEqual(['knee_bend', 'hip_bend', 'knees']);
    expect(t.edges).toEqual([{ from: 'knee_bend.out', to: 'knees.in' }]);
    // hip_bend fed the hips output, outside: an exposed output wired to it
    expect(t.outputs).toEqual([{ name: 'hip_bend_out', from: 'hip_bend.out' }]);
    expect(d.edges).toContainEqual({ from: `${r.instance}.hip_bend_out`, to: 'hips.in' });
    const after = validate(s);
    expect(after.ok).toBe(true);
    expect(after.expanded_nodes).toBe(before.expanded_nodes);
    expect([...(after.channels ?? [])].sort()).toEqual([...(before.channels ?? [])].sort());
    // one undo step brings the nodes back
    s.undo();
    expect(s.getDoc().nodes.some((n) => n.id === 'knee_bend')).toBe(true);
    expect(s.getDoc().templates ?? []).toEqual([]);
  });

  it('makes an input per outside source, forwarding to every inner port it fed', () => {
    const s = new GraphStore(parseDoc(graphFile('stand')));
    // the knees output and the hips output are both fed from outside
    const r = s.group(['knees', 'hips']);
    if ('error' in r) throw new Error(r.error);
    const t = s.getDoc().templates![0];
    expect(t.inputs).toEqual([
      { name: 'knees_in', to: ['knees.in'] },
      { name: 'hips_in', to: ['hips.in'] },
    ]);
    expect(validate(s).ok).toBe(true);
    expect(s.group([])).toEqual({ error: 'select the nodes to group first' });
  });

  it('offers the file\'s templates in the palette, and an instance of one compiles', () => {
    const s = new GraphStore(parseDoc(graphFile('stand')));
    s.group(['knee_bend', 'knees']);
    const items = paletteItems(core.catalog, 'group', null, s.getDoc().templates);
    expect(items[0]).toMatchObject({ name: 'group', template: 'group', category: 'template' });
    // a second instance would drive the knees twice: the core says so
    s.addInstance('group', [0, 0]);
    const r = core.validate(s.serialize());
    expect(r.ok).toBe(false);
    expect(r.errors.map((e) => e.message).join()).toMatch(/knee/);
  });
});
