/**
 * The document's `editor` section (mnet-graph/2, docs/graph-format.md *Editor data*):
 * frames, notes, collapsed nodes and reroute points on wires. Editor-only: the core checks
 * and keeps them but never reads them, so no edit here changes what the graph computes.
 * Pure functions from a document to a document, so the store's undo keeps them like any
 * other edit. Reading is forgiving (an entry of the wrong shape is skipped, never drawn).
 */
import type { FrameDef, NoteDef, RerouteDef } from './coreTypes';
import type { GraphDoc, GraphEdge } from './types';

export type { FrameDef, NoteDef, RerouteDef };
export type Point = [number, number];

export interface Editor {
  frames: FrameDef[];
  notes: NoteDef[];
  collapsed: string[];
  reroutes: RerouteDef[];
  /** Everything else the section holds, kept as it was. */
  rest: Record<string, unknown>;
}

/** Muted colours that keep the nodes readable on top (Blender's frame colours are dim too). */
export const FRAME_COLORS = ['#3d5a80', '#4f7a4f', '#8a6a3a', '#774f7a', '#3f7a7a', '#8a4a4a', '#5c5f66'] as const;
export const NOTE_SIZE: Point = [240, 120];

const isObj = (v: unknown): v is Record<string, unknown> => !!v && typeof v === 'object' && !Array.isArray(v);
const isPoint = (v: unknown): v is Point => Array.isArray(v) && v.length === 2 && v.every(Number.isFinite);
const strings = (v: unknown): string[] => (Array.isArray(v) ? v.filter((s): s is string => typeof s === 'string') : []);

function readFrame(v: unknown): FrameDef | null {
  if (!isObj(v) || typeof v.id !== 'string') return null;
  const f: FrameDef = { id: v.id, label: typeof v.label === 'string' ? v.label : '', nodes: strings(v.nodes) };
  if (typeof v.color === 'string' && /^#[0-9a-fA-F]{6}$/.test(v.color)) f.color = v.color;
  if (Array.isArray(v.notes)) f.notes = strings(v.notes);
  if (v.collapsed === true) f.collapsed = true;
  return f;
}

function readNote(v: unknown): NoteDef | null {
  if (!isObj(v) || typeof v.id !== 'string' || !isPoint(v.position)) return null;
  const n: NoteDef = { id: v.id, text: typeof v.text === 'string' ? v.text : '', position: v.position };
  if (isPoint(v.size)) n.size = v.size;
  return n;
}

function readReroute(v: unknown): RerouteDef | null {
  if (!isObj(v) || typeof v.from !== 'string' || typeof v.to !== 'string' || !Array.isArray(v.points)) return null;
  return { from: v.from, to: v.to, points: v.points.filter(isPoint) };
}

const read = <T>(v: unknown, f: (x: unknown) => T | null): T[] => (Array.isArray(v) ? v.map(f).filter((x): x is T => x !== null) : []);

/** The editor section of `doc`, every list present (empty when the file has none). */
export function editorOf(doc: GraphDoc): Editor {
  const e = isObj(doc.editor) ? doc.editor : {};
  const { frames, notes, collapsed, reroutes, ...rest } = e;
  return {
    frames: read(frames, readFrame),
    notes: read(notes, readNote),
    collapsed: strings(collapsed),
    reroutes: read(reroutes, readReroute),
    rest,
  };
}

/** `doc` with the editor section `e` (empty lists are left out, other keys kept). */
export function withEditor(doc: GraphDoc, e: Editor): GraphDoc {
  const out: Record<string, unknown> = { ...e.rest };
  if (e.frames.length) out.frames = e.frames;
  if (e.notes.length) out.notes = e.notes;
  if (e.collapsed.length) out.collapsed = e.collapsed;
  if (e.reroutes.length) out.reroutes = e.reroutes;
  return { ...doc, editor: out };
}

const edit = (doc: GraphDoc, f: (e: Editor) => Editor | null): GraphDoc => {
  const next = f(editorOf(doc));
  return next ? withEditor(doc, next) : doc;
};

/**
 * Drops what names something the document no longer has (a deleted node from its frame,
 * the points of a removed wire) and frames left empty. The same object back when there is
 * nothing to drop, so an edit that changes nothing stays a no-op.
 */
export function pruneEditor(doc: GraphDoc): GraphDoc {
  if (!isObj(doc.editor)) return doc;
  const e = editorOf(doc);
  const nodes = new Set(doc.nodes.map((n) => n.id));
  const notes = new Set(e.notes.map((n) => n.id));
  const wires = new Set(doc.edges.map(wireKey));
  let dropped = false;
  const keep = <T>(xs: T[], ok: (x: T) => boolean): T[] => {
    const kept = xs.filter(ok);
    if (kept.length !== xs.length) dropped = true;
    return kept;
  };
  const frames = keep(
    e.frames.map((f) => {
      const fn = keep(f.nodes, (id) => nodes.has(id));
      const fo = keep(f.notes ?? [], (id) => notes.has(id));
      return fn.length === f.nodes.length && fo.length === (f.notes ?? []).length ? f : { ...f, nodes: fn, ...(f.notes ? { notes: fo } : {}) };
    }),
    (f) => f.nodes.length + (f.notes?.length ?? 0) > 0,
  );
  const collapsed = keep(e.collapsed, (id) => nodes.has(id));
  const reroutes = keep(e.reroutes, (r) => wires.has(wireKey(r)) && r.points.length > 0);
  return dropped ? withEditor(doc, { ...e, frames, collapsed, reroutes }) : doc;
}

export const wireKey = (w: GraphEdge | RerouteDef): string => `${w.from}->${w.to}`;

/** base, base_2, base_3 ... not in `taken`. */
export function freshId(base: string, taken: Iterable<string>): string {
  const used = new Set(taken);
  if (!used.has(base)) return base;
  for (let i = 2; ; i++) if (!used.has(`${base}_${i}`)) return `${base}_${i}`;
}

// ---- frames ------------------------------------------------------------------------
export type MemberKind = 'nodes' | 'notes';

/** The frame holding node (or note) `id`, if any. */
export function frameOf(e: Editor, kind: MemberKind, id: string): FrameDef | undefined {
  return e.frames.find((f) => (f[kind] ?? []).includes(id));
}

/** Members leave the frames they were in (a node is in one frame at most). */
function withoutMembers(frames: FrameDef[], kind: MemberKind, ids: Set<string>): FrameDef[] {
  return frames.map((f) => {
    const list = f[kind] ?? [];
    if (!list.some((id) => ids.has(id))) return f;
    return { ...f, [kind]: list.filter((id) => !ids.has(id)) };
  });
}

/** A new frame around `nodes` and `notes` (taken out of their old frames); no members, no frame. */
export function addFrame(doc: GraphDoc, frame: FrameDef): GraphDoc {
  if (!frame.nodes.length && !frame.notes?.length) return doc;
  return edit(doc, (e) => {
    let frames = withoutMembers(e.frames, 'nodes', new Set(frame.nodes));
    frames = withoutMembers(frames, 'notes', new Set(frame.notes ?? []));
    return { ...e, frames: [...frames, frame] };
  });
}

/** Renames, recolours, collapses or expands a frame. */
export function updateFrame(doc: GraphDoc, id: string, patch: Partial<Pick<FrameDef, 'label' | 'color' | 'collapsed'>>): GraphDoc {
  return edit(doc, (e) => {
    const f = e.frames.find((x) => x.id === id);
    if (!f) return null;
    const next: FrameDef = { ...f, ...patch };
    if (!next.collapsed) delete next.collapsed;
    if (JSON.stringify(next) === JSON.stringify(f)) return null;
    return { ...e, frames: e.frames.map((x) => (x === f ? next : x)) };
  });
}

/** Deletes frames; their nodes and notes stay where they are. */
export function removeFrames(doc: GraphDoc, ids: string[]): GraphDoc {
  const gone = new Set(ids);
  return edit(doc, (e) => (e.frames.some((f) => gone.has(f.id)) ? { ...e, frames: e.frames.filter((f) => !gone.has(f.id)) } : null));
}

/**
 * Sets which frame each member is in (`null`: none): where a dragged node was dropped.
 * A frame left empty goes (pruneEditor).
 */
export function setMembership(doc: GraphDoc, kind: MemberKind, to: Map<string, string | null>): GraphDoc {
  return edit(doc, (e) => {
    const moving = new Set([...to].filter(([id, f]) => (frameOf(e, kind, id)?.id ?? null) !== f).map(([id]) => id));
    if (!moving.size) return null;
    const frames = withoutMembers(e.frames, kind, moving).map((f) => {
      const joining = [...moving].filter((id) => to.get(id) === f.id);
      return joining.length ? { ...f, [kind]: [...(f[kind] ?? []), ...joining] } : f;
    });
    return { ...e, frames };
  });
}

// ---- collapse ----------------------------------------------------------------------
/** H: collapses the nodes and frames given, or expands them when all already are. */
export function toggleCollapsed(doc: GraphDoc, nodeIds: string[], frameIds: string[] = []): GraphDoc {
  const e = editorOf(doc);
  const shut = new Set(e.collapsed);
  const nodes = nodeIds.filter((id) => doc.nodes.some((n) => n.id === id));
  const frames = e.frames.filter((f) => frameIds.includes(f.id));
  if (!nodes.length && !frames.length) return doc;
  const collapse = nodes.some((id) => !shut.has(id)) || frames.some((f) => !f.collapsed);
  for (const id of nodes) collapse ? shut.add(id) : shut.delete(id);
  const want = new Set(frames.map((f) => f.id));
  return withEditor(doc, {
    ...e,
    collapsed: doc.nodes.map((n) => n.id).filter((id) => shut.has(id)),
    frames: e.frames.map((f) => (!want.has(f.id) ? f : collapse ? { ...f, collapsed: true } : withoutKey(f, 'collapsed'))),
  });
}

function withoutKey<T extends object, K extends keyof T>(o: T, k: K): T {
  const copy = { ...o };
  delete copy[k];
  return copy;
}

// ---- notes -------------------------------------------------------------------------
export function addNote(doc: GraphDoc, note: NoteDef): GraphDoc {
  return edit(doc, (e) => ({ ...e, notes: [...e.notes, note] }));
}

export function updateNote(doc: GraphDoc, id: string, patch: Partial<Pick<NoteDef, 'text' | 'position' | 'size'>>): GraphDoc {
  return edit(doc, (e) => {
    const n = e.notes.find((x) => x.id === id);
    if (!n) return null;
    const next = { ...n, ...patch };
    if (JSON.stringify(next) === JSON.stringify(n)) return null;
    return { ...e, notes: e.notes.map((x) => (x === n ? next : x)) };
  });
}

/** Deletes notes (and takes them out of their frames). */
export function removeNotes(doc: GraphDoc, ids: string[]): GraphDoc {
  const gone = new Set(ids);
  return edit(doc, (e) =>
    e.notes.some((n) => gone.has(n.id)) ? { ...e, notes: e.notes.filter((n) => !gone.has(n.id)), frames: withoutMembers(e.frames, 'notes', gone) } : null,
  );
}

// ---- reroutes ----------------------------------------------------------------------
export function reroutesOf(e: Editor, wire: GraphEdge): Point[] {
  return (e.reroutes.find((r) => r.from === wire.from && r.to === wire.to)?.points ?? []) as Point[];
}

function setPoints(doc: GraphDoc, wire: GraphEdge, f: (points: Point[]) => Point[] | null): GraphDoc {
  return edit(doc, (e) => {
    const old = reroutesOf(e, wire);
    const points = f(old);
    if (!points) return null;
    const others = e.reroutes.filter((r) => !(r.from === wire.from && r.to === wire.to));
    return { ...e, reroutes: points.length ? [...others, { from: wire.from, to: wire.to, points }] : others };
  });
}

/**
 * Where a new point goes in a wire's list: the segment (source, points..., target) whose
 * detour through `p` is the shortest, so a dot added on a wire lands between its neighbours.
 */
export function insertIndex(points: Point[], source: Point, target: Point, p: Point): number {
  const path = [source, ...points, target];
  const d = (a: Point, b: Point) => Math.hypot(a[0] - b[0], a[1] - b[1]);
  let best = 0;
  let cost = Infinity;
  for (let i = 0; i + 1 < path.length; i++) {
    const c = d(path[i], p) + d(p, path[i + 1]) - d(path[i], path[i + 1]);
    if (c < cost) {
      cost = c;
      best = i;
    }
  }
  return best;
}

export function addReroute(doc: GraphDoc, wire: GraphEdge, index: number, p: Point): GraphDoc {
  if (!doc.edges.some((w) => w.from === wire.from && w.to === wire.to)) return doc;
  const at = roundPoint(p);
  return setPoints(doc, wire, (pts) => [...pts.slice(0, index), at, ...pts.slice(index)]);
}

export function moveReroute(doc: GraphDoc, wire: GraphEdge, index: number, p: Point): GraphDoc {
  const at = roundPoint(p);
  return setPoints(doc, wire, (pts) => (index < pts.length && (pts[index][0] !== at[0] || pts[index][1] !== at[1]) ? pts.map((q, i) => (i === index ? at : q)) : null));
}

export function removeReroute(doc: GraphDoc, wire: GraphEdge, index: number): GraphDoc {
  return setPoints(doc, wire, (pts) => (index < pts.length ? pts.filter((_, i) => i !== index) : null));
}

/**
 * Moves nodes, notes and reroute points in one go: a dragged frame takes its members and
 * the points of the wires between them along. `null` offsets nothing.
 */
export function translateEditor(doc: GraphDoc, notes: Set<string>, wiresOf: Set<string>, dx: number, dy: number): GraphDoc {
  if (!dx && !dy) return doc;
  return edit(doc, (e) => {
    const shift = (p: Point): Point => [Math.round(p[0] + dx), Math.round(p[1] + dy)];
    const movesNotes = e.notes.some((n) => notes.has(n.id));
    const movesPoints = e.reroutes.some((r) => wiresOf.has(wireKey(r)));
    if (!movesNotes && !movesPoints) return null;
    return {
      ...e,
      notes: e.notes.map((n) => (notes.has(n.id) ? { ...n, position: shift(n.position as Point) } : n)),
      reroutes: e.reroutes.map((r) => (wiresOf.has(wireKey(r)) ? { ...r, points: (r.points as Point[]).map(shift) } : r)),
    };
  });
}

const roundPoint = (p: Point): Point => [Math.round(p[0]), Math.round(p[1])];
