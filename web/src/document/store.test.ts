import { describe, expect, it } from 'vitest';
import { GraphStore, parseDoc, serializeDoc } from './store';
import { graphFile, testCore } from './testCore';

const stand = () => parseDoc(graphFile('stand'));

describe('GraphStore', () => {
  it('serialises the file it opened to an equal, valid graph', () => {
    const text = graphFile('stand');
    const s = new GraphStore(parseDoc(text));
    expect(JSON.parse(s.serialize())).toEqual(JSON.parse(text));
    expect(testCore().validate(s.serialize()).ok).toBe(true);
  });

  it('tells its subscribers what changed it, and nothing for an edit that changes nothing', () => {
    const s = new GraphStore(stand());
    const seen: string[] = [];
    const off = s.subscribe((origin) => seen.push(origin));
    s.setParam('knee_bend', 'value', 0.5);
    s.setParam('knee_bend', 'value', 0.5); // the same value: no edit
    s.undo();
    s.redo();
    s.open(stand());
    off();
    s.setParam('knee_bend', 'value', 0.7);
    expect(seen).toEqual(['edit', 'undo', 'redo', 'open']);
    expect(s.state.getState().origin).toBe('edit');
  });

  it('undoes and redoes edits in order', () => {
    const s = new GraphStore(stand());
    const d0 = s.getDoc();
    s.setParam('knee_bend', 'value', 0.5);
    const d1 = s.getDoc();
    s.remove(['hips'], []);
    expect(s.getDoc().nodes.find((n) => n.id === 'hips')).toBeUndefined();
    expect(s.getDoc().edges.some((e) => e.to === 'hips.in')).toBe(false);
    s.undo();
    expect(s.getDoc()).toBe(d1);
    s.undo();
    expect(s.getDoc()).toBe(d0);
    expect(s.canUndo).toBe(false);
    s.redo();
    expect(s.getDoc()).toBe(d1);
    s.setLabel('knees', 'Knees');
    expect(s.canRedo).toBe(false);
  });

  it('merges quick edits of one parameter into one undo step', () => {
    let t = 0;
    const s = new GraphStore(stand(), () => t);
    const d0 = s.getDoc();
    for (const v of [0.1, 0.12, 0.123]) {
      s.setParam('knee_bend', 'value', v);
      t += 100;
    }
    s.undo();
    expect(s.getDoc()).toBe(d0);
  });

  it('a no-op edit records nothing', () => {
    const s = new GraphStore(stand());
    s.setParam('knee_bend', 'value', 0.08);
    // where the file has it (the shipped graphs are re-arranged now and then)
    s.moveNodes([{ id: 'knees', position: s.getDoc().nodes.find((n) => n.id === 'knees')!.position! }]);
    expect(s.canUndo).toBe(false);
  });

  it('replaces the edge into a single input', () => {
    const s = new GraphStore(stand());
    s.connect({ node: 'hip_bend', port: 'out' }, { node: 'knees', port: 'in' }, true);
    const into = s.getDoc().edges.filter((e) => e.to === 'knees.in');
    expect(into).toEqual([{ from: 'hip_bend.out', to: 'knees.in' }]);
  });

  it('pastes with fresh ids, keeps internal edges, and stays valid', () => {
    const s = new GraphStore(stand());
    s.copy(['knee_bend', 'knees', 'hips']);
    const ids = s.paste();
    expect(ids).toEqual(['knee_bend_2', 'knees_2', 'hips_2']);
    const doc = s.getDoc();
    expect(new Set(doc.nodes.map((n) => n.id)).size).toBe(doc.nodes.length);
    expect(doc.edges).toContainEqual({ from: 'knee_bend_2.out', to: 'knees_2.in' });
    // the edge from hip_bend (not copied) into hips is not carried over
    expect(doc.edges.some((e) => e.to === 'hips_2.in')).toBe(false);
    const [x, y] = stand().nodes.find((n) => n.id === 'knee_bend')!.position!;
    expect(doc.nodes.find((n) => n.id === 'knee_bend_2')!.position).toEqual([x + 40, y + 40]);
    // a second paste counts on
    expect(s.paste()[0]).toBe('knee_bend_3');
    s.undo();
    s.undo();
    expect(s.getDoc().nodes.length).toBe(stand().nodes.length);
  });

  it('duplicates a copied output onto the same channel: the core says so, naming the node', () => {
    const s = new GraphStore(stand());
    s.duplicate(['knee_bend', 'knees']);
    const r = testCore().validate(s.serialize());
    expect(r.ok).toBe(false);
    expect(r.errors.some((e) => e.node === 'knees_2' || e.node === 'knees')).toBe(true);
  });

  it('adds nodes with unique ids from their type', () => {
    const s = new GraphStore(stand());
    expect(s.addNode('constant', [1.4, 2.6])).toBe('constant');
    expect(s.addNode('constant', [0, 0])).toBe('constant_2');
    expect(s.getDoc().nodes.find((n) => n.id === 'constant')!.position).toEqual([1, 3]);
  });

  it('keeps fields it does not edit verbatim', () => {
    const doc = { ...stand(), editor: { zoom: 2 }, templates: [] };
    const s = new GraphStore(doc);
    s.setParam('knee_bend', 'value', 0.3);
    const out = JSON.parse(s.serialize());
    expect(out.editor).toEqual({ zoom: 2 });
    expect(out.settings).toEqual(stand().settings);
    expect(out.description).toBe(stand().description);
  });

  it('refuses text that is not a graph with a clear message', () => {
    expect(() => parseDoc('{')).toThrow(/not JSON/);
    expect(() => parseDoc('[]')).toThrow(/not a graph/);
    expect(() => parseDoc('{"format":"mnet-graph/1"}')).toThrow(/nodes/);
    expect(serializeDoc(parseDoc('{"format":"x","nodes":[]}'))).toContain('"edges": []');
  });
});
