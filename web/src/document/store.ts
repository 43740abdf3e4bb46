/**
 * The graph document store (tldraw-style): the `mnet-graph` file as plain data plus a
 * history of snapshots for undo/redo. Framework-free; React Flow is only a view of it and
 * the worker is fed from it. Every change makes a new document object (structural
 * sharing), so a snapshot is just a reference. The observed part (the document and what
 * last changed it) is a zustand vanilla store; the undo stacks hold those same references.
 */
import { createStore } from 'zustand/vanilla';
import * as ed from './editorData';
import { groupNodes } from './group';
import { parseRef, type GraphDoc, type GraphEdge, type GraphNode, type PortRef } from './types';

export type ChangeOrigin = 'edit' | 'undo' | 'redo' | 'open';
type Listener = (origin: ChangeOrigin) => void;

export interface DocState {
  doc: GraphDoc;
  /** What made the last change (before any: 'open'). */
  origin: ChangeOrigin;
}

const HISTORY_LIMIT = 200;
/** Edits with the same merge key within this time are one undo step (typing a number). */
const MERGE_MS = 1000;
const ID_RE = /^[A-Za-z0-9_-]{1,100}$/;

export interface Clip {
  nodes: GraphNode[];
  edges: GraphEdge[];
}

export const edgeId = (e: GraphEdge): string => `${e.from}->${e.to}`;

/** Parses a graph file into a document, with a clear message when it is not one. */
export function parseDoc(json: string): GraphDoc {
  let v: unknown;
  try {
    v = JSON.parse(json);
  } catch (err) {
    throw new Error(`not JSON: ${(err as Error).message}`);
  }
  const d = v as GraphDoc;
  if (!d || typeof d !== 'object' || Array.isArray(d)) throw new Error('not a graph file (not an object)');
  if (typeof d.format !== 'string') throw new Error('not a graph file (no "format")');
  if (!Array.isArray(d.nodes)) throw new Error('not a graph file ("nodes" is not a list)');
  if (d.edges !== undefined && !Array.isArray(d.edges)) throw new Error('not a graph file ("edges" is not a list)');
  for (const n of d.nodes) {
    if (!n || typeof n !== 'object' || typeof n.id !== 'string' || typeof n.type !== 'string') {
      throw new Error('not a graph file (a node without a string "id" and "type")');
    }
    // the views render these as they are: another kind of value would break them
    const bad = (what: string) => new Error(`not a graph file (node "${n.id.slice(0, 100)}": ${what})`);
    if (n.label !== undefined && typeof n.label !== 'string') throw bad('"label" is not a text');
    if (n.params !== undefined && (!n.params || typeof n.params !== 'object' || Array.isArray(n.params))) throw bad('"params" is not an object');
    if (n.position !== undefined && !(Array.isArray(n.position) && n.position.length === 2 && n.position.every(Number.isFinite))) {
      throw bad('"position" is not two finite numbers');
    }
  }
  if (d.edges?.some((e) => !e || typeof e.from !== 'string' || typeof e.to !== 'string')) {
    throw new Error('not a graph file (an edge without a string "from" and "to")');
  }
  return { ...d, edges: d.edges ?? [] };
}

export function serializeDoc(doc: GraphDoc): string {
  return `${JSON.stringify(doc, null, 2)}\n`;
}

export class GraphStore {
  readonly state;
  private past: GraphDoc[] = [];
  private future: GraphDoc[] = [];
  private lastMerge: { key: string; at: number } | null = null;
  private clip: Clip | null = null;

  constructor(doc: GraphDoc, private now: () => number = () => Date.now()) {
    this.state = createStore<DocState>()(() => ({ doc, origin: 'open' }));
  }

  // ---- store -------------------------------------------------------------------------
  subscribe = (fn: Listener): (() => void) => this.state.subscribe((s) => fn(s.origin));
  getDoc = (): GraphDoc => this.state.getState().doc;
  private get current(): GraphDoc {
    return this.getDoc();
  }
  get canUndo(): boolean {
    return this.past.length > 0;
  }
  get canRedo(): boolean {
    return this.future.length > 0;
  }
  serialize(): string {
    return serializeDoc(this.current);
  }

  /** Every change notifies, also one back to the same document (undo after redo). */
  private emit(doc: GraphDoc, origin: ChangeOrigin): void {
    this.state.setState({ doc, origin }, true);
  }

  /** Replaces the document. `undoable`: the old one stays reachable with undo. */
  open(doc: GraphDoc, { undoable = false } = {}): void {
    if (undoable) this.push(this.current);
    else {
      this.past = [];
      this.future = [];
    }
    this.lastMerge = null;
    this.emit(doc, 'open');
  }

  /** Replaces the document just opened, without an undo step of its own: the first
   *  arrangement of a file whose nodes have no positions belongs to opening it. */
  amendOpen(doc: GraphDoc): void {
    this.emit(doc, 'open');
  }

  /** Applies one edit; a no-op edit (same object back) records nothing. Editor data that
   *  names what the edit removed (a deleted node in a frame) goes in the same step. */
  apply(mutate: (d: GraphDoc) => GraphDoc, merge?: string): void {
    const next = ed.pruneEditor(mutate(this.current));
    if (next === this.current) return;
    const t = this.now();
    const merging = merge !== undefined && this.lastMerge?.key === merge && t - this.lastMerge.at < MERGE_MS;
    if (!merging) this.push(this.current);
    this.future = [];
    this.lastMerge = merge !== undefined ? { key: merge, at: t } : null;
    this.emit(next, 'edit');
  }

  private push(doc: GraphDoc): void {
    this.past.push(doc);
    if (this.past.length > HISTORY_LIMIT) this.past.shift();
  }

  undo(): void {
    const prev = this.past.pop();
    if (!prev) return;
    this.future.push(this.current);
    this.lastMerge = null;
    this.emit(prev, 'undo');
  }

  redo(): void {
    const next = this.future.pop();
    if (!next) return;
    this.push(this.current);
    this.lastMerge = null;
    this.emit(next, 'redo');
  }

  // ---- edits -------------------------------------------------------------------------
  /** A fresh id from `base` (the type, or a copied id): base, base_2, base_3 ... */
  uniqueId(base: string, taken: Set<string> = new Set(this.current.nodes.map((n) => n.id))): string {
    let stem = base.replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 90) || 'node';
    if (!ID_RE.test(stem)) stem = 'node';
    if (!taken.has(stem)) return stem;
    const root = stem.replace(/_\d+$/, '');
    for (let i = 2; ; i++) {
      const id = `${root}_${i}`;
      if (!taken.has(id)) return id;
    }
  }

  addNode(type: string, position: [number, number], params?: Record<string, unknown>): string {
    const id = this.uniqueId(type);
    const node: GraphNode = { id, type, params: params ?? {}, position: roundPos(position) };
    this.apply((d) => ({ ...d, nodes: [...d.nodes, node] }));
    return id;
  }

  /** Adds an edge; with `single`, an edge already into that input is replaced (Blender does). */
  connect(from: PortRef, to: PortRef, single: boolean): void {
    const edge: GraphEdge = { from: `${from.node}.${from.port}`, to: `${to.node}.${to.port}` };
    this.apply((d) => {
      if (d.edges.some((e) => e.from === edge.from && e.to === edge.to)) return d;
      const kept = single ? d.edges.filter((e) => e.to !== edge.to) : d.edges;
      return { ...d, edges: [...kept, edge] };
    });
  }

  /** Adds a node and wires it in one undo step (a wire dropped on the canvas). */
  addConnected(
    type: string,
    position: [number, number],
    wire: { from: PortRef; to: PortRef; single: boolean },
    newId: string,
    params: Record<string, unknown> = {},
  ): void {
    const node: GraphNode = { id: newId, type, params, position: roundPos(position) };
    const edge: GraphEdge = { from: `${wire.from.node}.${wire.from.port}`, to: `${wire.to.node}.${wire.to.port}` };
    this.apply((d) => {
      const kept = wire.single ? d.edges.filter((e) => e.to !== edge.to) : d.edges;
      return { ...d, nodes: [...d.nodes, node], edges: [...kept, edge] };
    });
  }

  /** Removes nodes (and their edges), edges, frames (their nodes stay) and notes, in one
   *  undo step. */
  remove(nodeIds: string[], edgeIds: string[], layout: { frames?: string[]; notes?: string[] } = {}): void {
    const frames = layout.frames ?? [];
    const notes = layout.notes ?? [];
    if (!nodeIds.length && !edgeIds.length && !frames.length && !notes.length) return;
    const nodes = new Set(nodeIds);
    const edges = new Set(edgeIds);
    this.apply((d) => {
      const kept = nodes.size || edges.size
        ? {
            ...d,
            nodes: d.nodes.filter((n) => !nodes.has(n.id)),
            edges: d.edges.filter(
              (e) => !edges.has(edgeId(e)) && !nodes.has(parseRef(e.from).node) && !nodes.has(parseRef(e.to).node),
            ),
          }
        : d;
      return ed.removeNotes(ed.removeFrames(kept, frames), notes);
    });
  }

  moveNodes(moves: { id: string; position: [number, number] }[]): void {
    const at = new Map(moves.map((m) => [m.id, roundPos(m.position)]));
    this.apply((d) => {
      let changed = false;
      const nodes = d.nodes.map((n) => {
        const p = at.get(n.id);
        if (!p || (n.position && n.position[0] === p[0] && n.position[1] === p[1])) return n;
        changed = true;
        return { ...n, position: p };
      });
      return changed ? { ...d, nodes } : d;
    });
  }

  /**
   * The end of a drag, one undo step: nodes and notes at their new places, the frame each
   * one was dropped in (`null`: none; absent: unchanged), and the reroute points of the
   * wires inside a dragged frame shifted with it.
   */
  place(p: {
    nodes?: { id: string; position: [number, number] }[];
    notes?: { id: string; position: [number, number] }[];
    frames?: { nodes?: Map<string, string | null>; notes?: Map<string, string | null> };
    shift?: { wires: Set<string>; by: [number, number] };
  }): void {
    const at = new Map((p.nodes ?? []).map((m) => [m.id, roundPos(m.position)]));
    this.apply((d) => {
      let changed = false;
      const nodes = d.nodes.map((n) => {
        const q = at.get(n.id);
        if (!q || (n.position && n.position[0] === q[0] && n.position[1] === q[1])) return n;
        changed = true;
        return { ...n, position: q };
      });
      let next = changed ? { ...d, nodes } : d;
      for (const m of p.notes ?? []) next = ed.updateNote(next, m.id, { position: roundPos(m.position) });
      if (p.frames?.nodes) next = ed.setMembership(next, 'nodes', p.frames.nodes);
      if (p.frames?.notes) next = ed.setMembership(next, 'notes', p.frames.notes);
      if (p.shift) next = ed.translateEditor(next, new Set(), p.shift.wires, p.shift.by[0], p.shift.by[1]);
      return next;
    });
  }

  // ---- frames, notes, collapse, reroutes (editor data: docs/graph-format.md) ----------
  /** Ctrl+J: a new frame around the nodes and notes; returns its id, or null when nothing
   *  was given. */
  frameSelection(nodeIds: string[], noteIds: string[] = []): string | null {
    const e = ed.editorOf(this.current);
    const known = new Set(this.current.nodes.map((n) => n.id));
    const notes = new Set(e.notes.map((n) => n.id));
    const frame: ed.FrameDef = {
      id: ed.freshId('frame', e.frames.map((f) => f.id)),
      label: 'Frame',
      color: ed.FRAME_COLORS[e.frames.length % ed.FRAME_COLORS.length],
      nodes: nodeIds.filter((id) => known.has(id)),
    };
    const inNotes = noteIds.filter((id) => notes.has(id));
    if (inNotes.length) frame.notes = inNotes;
    if (!frame.nodes.length && !inNotes.length) return null;
    this.apply((d) => ed.addFrame(d, frame));
    return frame.id;
  }

  /** Rename (typing merges into one step), recolour, collapse or expand a frame. */
  updateFrame(id: string, patch: Partial<Pick<ed.FrameDef, 'label' | 'color' | 'collapsed'>>): void {
    this.apply((d) => ed.updateFrame(d, id, patch), patch.label !== undefined ? `frame-label:${id}` : undefined);
  }

  /** H: collapse the nodes and frames, or expand them when all are collapsed. */
  toggleCollapsed(nodeIds: string[], frameIds: string[] = []): void {
    this.apply((d) => ed.toggleCollapsed(d, nodeIds, frameIds));
  }

  /** A note at `position`; returns its id. */
  addNote(position: [number, number], text = ''): string {
    const id = ed.freshId('note', ed.editorOf(this.current).notes.map((n) => n.id));
    this.apply((d) => ed.addNote(d, { id, text, position: roundPos(position), size: [...ed.NOTE_SIZE] }));
    return id;
  }

  /** Typing in a note: one undo step per pause. */
  setNoteText(id: string, text: string): void {
    this.apply((d) => ed.updateNote(d, id, { text }), `note-text:${id}`);
  }

  resizeNote(id: string, position: [number, number], size: [number, number]): void {
    this.apply((d) => ed.updateNote(d, id, { position: roundPos(position), size: roundPos(size) }));
  }

  addReroute(wire: GraphEdge, index: number, at: [number, number]): void {
    this.apply((d) => ed.addReroute(d, wire, index, at));
  }

  moveReroute(wire: GraphEdge, index: number, at: [number, number]): void {
    this.apply((d) => ed.moveReroute(d, wire, index, at));
  }

  removeReroute(wire: GraphEdge, index: number): void {
    this.apply((d) => ed.removeReroute(d, wire, index));
  }

  /** Sets a param; edits with the same `merge` key (default: this param) within a second
   *  are one undo step (typing a number, dragging a key). */
  setParam(id: string, name: string, value: unknown, merge = `param:${id}:${name}`): void {
    this.apply(
      (d) => mapNode(d, id, (n) => (sameJson(n.params?.[name], value) ? n : { ...n, params: { ...n.params, [name]: value } })),
      merge,
    );
  }

  setLabel(id: string, label: string): void {
    this.apply(
      (d) =>
        mapNode(d, id, (n) => {
          if ((n.label ?? '') === label) return n;
          const { label: _old, ...rest } = n;
          return label ? { ...rest, label } : rest;
        }),
      `label:${id}`,
    );
  }

  /** Ctrl+G: the nodes become a template and one instance of it (see group.ts); one undo
   *  step. Returns the instance's id, or the reason nothing was grouped. */
  group(ids: string[]): { instance: string } | { error: string } {
    const r = groupNodes(this.current, ids, this.uniqueId('group'));
    if ('error' in r) return r;
    this.apply(() => r.doc);
    return { instance: r.instance };
  }

  /** Adds an instance of the file's template `template`. */
  addInstance(template: string, position: [number, number]): string {
    const id = this.uniqueId(template);
    this.apply((d) => ({ ...d, nodes: [...d.nodes, { id, type: 'template', params: { template }, position: roundPos(position) }] }));
    return id;
  }

  // ---- clipboard ---------------------------------------------------------------------
  /** The nodes and the edges between them. */
  copy(ids: string[]): Clip | null {
    const set = new Set(ids);
    const nodes = this.current.nodes.filter((n) => set.has(n.id));
    if (!nodes.length) return null;
    const edges = this.current.edges.filter((e) => set.has(parseRef(e.from).node) && set.has(parseRef(e.to).node));
    this.clip = structuredClone({ nodes, edges });
    return this.clip;
  }

  /** Pastes a clip with fresh ids, offset; returns the new ids. */
  paste(clip: Clip | null = this.clip, offset: [number, number] = [40, 40]): string[] {
    if (!clip || !clip.nodes.length) return [];
    const taken = new Set(this.current.nodes.map((n) => n.id));
    const rename = new Map<string, string>();
    for (const n of clip.nodes) {
      const id = this.uniqueId(n.id, taken);
      taken.add(id);
      rename.set(n.id, id);
    }
    const nodes = clip.nodes.map((n) => {
      const p = n.position ?? [0, 0];
      return { ...structuredClone(n), id: rename.get(n.id)!, position: roundPos([p[0] + offset[0], p[1] + offset[1]]) };
    });
    const edges = clip.edges.map((e) => {
      const f = parseRef(e.from);
      const t = parseRef(e.to);
      return { from: `${rename.get(f.node)}.${f.port}`, to: `${rename.get(t.node)}.${t.port}` };
    });
    this.apply((d) => ({ ...d, nodes: [...d.nodes, ...nodes], edges: [...d.edges, ...edges] }));
    return nodes.map((n) => n.id);
  }

  duplicate(ids: string[]): string[] {
    const set = new Set(ids);
    const nodes = this.current.nodes.filter((n) => set.has(n.id));
    const edges = this.current.edges.filter((e) => set.has(parseRef(e.from).node) && set.has(parseRef(e.to).node));
    return this.paste(structuredClone({ nodes, edges }));
  }
}

function mapNode(d: GraphDoc, id: string, f: (n: GraphNode) => GraphNode): GraphDoc {
  let changed = false;
  const nodes = d.nodes.map((n) => {
    if (n.id !== id) return n;
    const m = f(n);
    if (m !== n) changed = true;
    return m;
  });
  return changed ? { ...d, nodes } : d;
}

function roundPos(p: [number, number]): [number, number] {
  return [Math.round(p[0]), Math.round(p[1])];
}

function sameJson(a: unknown, b: unknown): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}
