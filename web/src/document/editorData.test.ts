/** Frames, notes, collapse and reroutes as document edits: membership, undo, what is saved,
 *  what the core reads back, and older files opening in the current format. */
import { describe, expect, it } from 'vitest';
import { readGraphFile } from '../files/readGraph';
import { editorOf, insertIndex, pruneEditor } from './editorData';
import { GraphStore, parseDoc } from './store';
import { graphFile, testCore } from './testCore';
import { GRAPH_FORMAT, type GraphDoc } from './types';
import { upgradeOpenDoc } from './upgrade';

const stand = () => parseDoc(graphFile('stand'));
const ids = (d: GraphDoc) => d.nodes.map((n) => n.id);

describe('frames', () => {
  it('frames a selection, keeps a node in one frame, and drops what is deleted', () => {
    const s = new GraphStore(stand());
    const [a, b, c] = ids(s.getDoc());
    const f1 = s.frameSelection([a, b])!;
    const f2 = s.frameSelection([b, c])!;
    let e = editorOf(s.getDoc());
    expect(e.frames.map((f) => [f.id, f.nodes])).toEqual([[f1, [a]], [f2, [b, c]]]);
    expect(f1).toBe('frame');
    expect(f2).toBe('frame_2');
    // dropping a node elsewhere moves it; out of every frame takes it out
    s.place({ frames: { nodes: new Map([[a, f2]]) } });
    e = editorOf(s.getDoc());
    expect(e.frames.map((f) => f.id)).toEqual([f2]); // the frame left empty went
    expect(e.frames[0].nodes).toEqual([b, c, a]);
    s.place({ frames: { nodes: new Map([[c, null]]) } });
    expect(editorOf(s.getDoc()).frames[0].nodes).toEqual([b, a]);
    // deleting a node takes it out of its frame in the same step
    s.remove([b], []);
    expect(editorOf(s.getDoc()).frames[0].nodes).toEqual([a]);
    s.undo();
    expect(editorOf(s.getDoc()).frames[0].nodes).toEqual([b, a]);
  });

  it('renames, recolours and deletes a frame (its nodes stay), each one undo step', () => {
    let t = 0;
    const s = new GraphStore(stand(), () => t);
    const id = s.frameSelection(ids(s.getDoc()).slice(0, 3))!;
    const framed = s.getDoc();
    for (const label of ['S', 'St', 'Stance']) {
      s.updateFrame(id, { label });
      t += 100;
    }
    s.updateFrame(id, { color: '#112233' });
    expect(editorOf(s.getDoc()).frames[0]).toMatchObject({ label: 'Stance', color: '#112233' });
    const nodes = s.getDoc().nodes;
    s.remove([], [], { frames: [id] });
    expect(editorOf(s.getDoc()).frames).toEqual([]);
    expect(s.getDoc().nodes).toBe(nodes);
    s.undo(); // the frame is back
    s.undo(); // its colour
    s.undo(); // its title, typed in one go
    expect(s.getDoc()).toBe(framed);
  });

  it('a dragged frame moves its members and the reroute points of the wires inside it', () => {
    const s = new GraphStore(stand());
    const w = s.getDoc().edges[0];
    const [from, to] = [w.from.split('.')[0], w.to.split('.')[0]];
    s.frameSelection([from, to]);
    s.addReroute(w, 0, [100, 100]);
    const at = (id: string) => s.getDoc().nodes.find((n) => n.id === id)!.position!;
    const [fx, fy] = at(from);
    s.place({
      nodes: [from, to].map((id) => ({ id, position: [at(id)[0] + 30, at(id)[1] - 10] as [number, number] })),
      shift: { wires: new Set([`${w.from}->${w.to}`]), by: [30, -10] },
    });
    expect(at(from)).toEqual([fx + 30, fy - 10]);
    expect(editorOf(s.getDoc()).reroutes[0].points).toEqual([[130, 90]]);
    s.undo();
    expect(at(from)).toEqual([fx, fy]);
    expect(editorOf(s.getDoc()).reroutes[0].points).toEqual([[100, 100]]);
  });
});

describe('collapse, notes and reroutes', () => {
  it('H collapses nodes and frames, and expands them when all are collapsed', () => {
    const s = new GraphStore(stand());
    const [a, b] = ids(s.getDoc());
    const f = s.frameSelection([b])!;
    s.toggleCollapsed([a]);
    expect(editorOf(s.getDoc()).collapsed).toEqual([a]);
    s.toggleCollapsed([a, b], [f]); // b is not collapsed: all collapse
    expect(editorOf(s.getDoc()).collapsed).toEqual([a, b]);
    expect(editorOf(s.getDoc()).frames[0].collapsed).toBe(true);
    s.toggleCollapsed([a, b], [f]);
    expect(editorOf(s.getDoc()).collapsed).toEqual([]);
    expect(editorOf(s.getDoc()).frames[0].collapsed).toBeUndefined();
    s.remove([a], []);
    s.undo();
    s.undo();
    expect(editorOf(s.getDoc()).collapsed).toEqual([a, b]);
  });

  it('notes are added, typed into (one step per pause), resized and deleted', () => {
    let t = 0;
    const s = new GraphStore(stand(), () => t);
    const id = s.addNote([10.4, 20.6]);
    const added = s.getDoc();
    s.setNoteText(id, 'knees');
    t += 50;
    s.setNoteText(id, 'knees bent');
    s.resizeNote(id, [10, 20], [300.2, 80]);
    expect(editorOf(s.getDoc()).notes).toEqual([{ id, text: 'knees bent', position: [10, 20], size: [300, 80] }]);
    const f = s.frameSelection([], [id])!;
    s.remove([], [], { notes: [id] });
    expect(editorOf(s.getDoc()).notes).toEqual([]);
    expect(editorOf(s.getDoc()).frames.find((x) => x.id === f)).toBeUndefined();
    s.undo();
    s.undo();
    s.undo();
    s.undo();
    expect(s.getDoc()).toBe(added);
  });

  it('a reroute point goes between its neighbours on the wire, and goes with the wire', () => {
    // source at x 0, target at x 300, points at 100 and 200: a click at 150 goes between them
    expect(insertIndex([[100, 0], [200, 0]], [0, 0], [300, 0], [150, 5])).toBe(1);
    expect(insertIndex([[100, 0], [200, 0]], [0, 0], [300, 0], [40, 0])).toBe(0);
    expect(insertIndex([[100, 0], [200, 0]], [0, 0], [300, 0], [260, -3])).toBe(2);
    const s = new GraphStore(stand());
    const w = s.getDoc().edges[0];
    s.addReroute(w, 0, [10, 10]);
    s.addReroute(w, 1, [20.7, 20]);
    s.moveReroute(w, 0, [5, 5]);
    expect(editorOf(s.getDoc()).reroutes).toEqual([{ from: w.from, to: w.to, points: [[5, 5], [21, 20]] }]);
    s.removeReroute(w, 1);
    expect(editorOf(s.getDoc()).reroutes[0].points).toEqual([[5, 5]]);
    s.remove([], [`${w.from}->${w.to}`]);
    expect(editorOf(s.getDoc()).reroutes).toEqual([]);
    // a wire that does not exist gets no points
    const before = s.getDoc();
    s.addReroute({ from: 'x.out', to: 'y.in' }, 0, [0, 0]);
    expect(s.getDoc()).toBe(before);
  });
});

describe('the file', () => {
  it('is saved in the editor section, which the core reads back and leaves out of the graph', () => {
    const s = new GraphStore(stand());
    const [a, b] = ids(s.getDoc());
    s.frameSelection([a, b]);
    s.toggleCollapsed([a]);
    s.addNote([0, 0], 'why');
    s.addReroute(s.getDoc().edges[0], 0, [1, 2]);
    const json = s.serialize();
    const saved = JSON.parse(json);
    expect(Object.keys(saved.editor).sort()).toEqual(['collapsed', 'frames', 'notes', 'reroutes']);
    const core = testCore();
    const read = core.readGraph(json);
    if ('error' in read) throw new Error(read.error);
    expect(JSON.parse(read.json).editor).toEqual(saved.editor);
    const report = core.validate(json);
    expect(report.ok).toBe(true);
    expect(report.warnings).toEqual([]);
  });

  it('is written in the format the core writes', () => {
    expect(testCore().catalog.format).toBe(GRAPH_FORMAT);
    expect(parseDoc(graphFile('walk')).format).toBe(GRAPH_FORMAT);
  });

  it('an older file (mnet-graph/1) opens in the current format with its graph unchanged', () => {
    const walk = JSON.parse(graphFile('walk'));
    const v1 = JSON.stringify({ ...walk, format: 'mnet-graph/1', editor: { zoom: 1 } });
    const r = readGraphFile(testCore(), v1, 'old-walk.json');
    if ('error' in r) throw new Error(r.error);
    expect(r.report.ok).toBe(true);
    expect(r.doc.format).toBe(GRAPH_FORMAT);
    expect(r.doc.nodes.map((n) => n.id)).toEqual(walk.nodes.map((n: { id: string }) => n.id));
    expect(r.doc.edges).toEqual(walk.edges);
    expect(editorOf(r.doc).frames).toEqual([]);
    expect(editorOf(r.doc).rest).toEqual({ zoom: 1 });
  });

  it('an autosave in an older format is read again through the core when the editor starts', () => {
    const old = { format: 'mnet-graph/1', nodes: stand().nodes, edges: stand().edges, editor: { frames: 'not ours' } };
    const s = new GraphStore(parseDoc(JSON.stringify(old)));
    upgradeOpenDoc(s, testCore());
    expect(s.getDoc().format).toBe(GRAPH_FORMAT);
    expect(s.canUndo).toBe(false); // part of opening it
    expect(editorOf(s.getDoc()).frames).toEqual([]);
    expect(editorOf(s.getDoc()).rest).toEqual({ v1: { frames: 'not ours' } });
  });

  it('reading is forgiving and pruning changes nothing that is consistent', () => {
    const doc = { ...stand(), editor: { frames: [{ id: 'f' }, 3, { id: 'g', nodes: ['knee_bend'] }], notes: [{ id: 'n' }] } };
    const e = editorOf(doc);
    expect(e.frames.map((f) => f.id)).toEqual(['f', 'g']);
    expect(e.notes).toEqual([]);
    const clean = pruneEditor(doc);
    expect(editorOf(clean).frames.map((f) => f.id)).toEqual(['g']);
    expect(pruneEditor(clean)).toBe(clean);
  });
});
