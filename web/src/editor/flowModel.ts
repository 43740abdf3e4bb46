/** The document as React Flow nodes and edges (a view: nothing here is stored). Frames and
 *  notes are React Flow nodes too (ids `frame:<id>`, `note:<id>`: a node id has no colon). */
import type { Edge } from '@xyflow/react';
import { nodeType, portsOf, type Catalog } from '../document/catalog';
import type { Problem } from '../document/core';
import { editorOf, FRAME_COLORS, NOTE_SIZE, reroutesOf, type Editor, type FrameDef, type NoteDef, type Point } from '../document/editorData';
import type { GraphFlowNode, NodeData } from './NodeView';
import { PORT_COLORS } from './ports';
import { edgeId } from '../document/store';
import { parseRef, type GraphDoc, type GraphNode } from '../document/types';
import { frameRect, type Rect } from './frameGeometry';
import { estimateNodeSize } from './nodeSize';
import type { Node } from '@xyflow/react';

export interface FrameData extends Record<string, unknown> {
  frame: FrameDef;
  color: string;
  /** Flow ids of the nodes and notes it holds. */
  members: string[];
  /** A dragged node would land in it. */
  hot?: boolean;
}
export interface NoteData extends Record<string, unknown> {
  note: NoteDef;
}
export interface WireData extends Record<string, unknown> {
  wire: { from: string; to: string };
  points: Point[];
}
export type FrameFlowNode = Node<FrameData, 'frame'>;
export type NoteFlowNode = Node<NoteData, 'note'>;
export type FlowNode = GraphFlowNode | FrameFlowNode | NoteFlowNode;

export const FRAME_ID = 'frame:';
export const NOTE_ID = 'note:';
export const frameFlowId = (id: string) => FRAME_ID + id;
export const noteFlowId = (id: string) => NOTE_ID + id;
export const isFrame = (n: FlowNode): n is FrameFlowNode => n.type === 'frame';
export const isNote = (n: FlowNode): n is NoteFlowNode => n.type === 'note';
export const isGraphNode = (n: FlowNode): n is GraphFlowNode => n.type === 'mnet';

/** A node's title: its label; else a template instance's template; else its id when a
 *  person named it (`forward_velocity`), the type when the id is the editor's own
 *  (`spline`, `spline_2`). */
export function nodeTitle(n: { id: string; type: string; label?: string; params?: Record<string, unknown> }): string {
  if (n.label) return n.label;
  if (n.type === 'template' && typeof n.params?.template === 'string') return n.params.template;
  const own = n.id === n.type || (n.id.startsWith(`${n.type}_`) && /^\d+$/.test(n.id.slice(n.type.length + 1)));
  return own ? n.type : n.id;
}

/** What a node box shows (also what its size is estimated from). */
export function nodeData(catalog: Catalog, doc: GraphDoc, n: GraphNode, problems: Problem[] = [], collapsed = false): NodeData {
  const def = nodeType(catalog, n.type);
  return {
    collapsed,
    title: nodeTitle(n),
    type: n.type,
    category: def?.category ?? (n.type === 'template' ? 'template' : 'unknown'),
    ports: portsOf(catalog, doc, n),
    problems,
    channels: (def?.params ?? [])
      .filter((p) => p.kind === 'channels')
      .flatMap((p) => (Array.isArray(n.params?.[p.name]) ? (n.params![p.name] as unknown[]).map(String) : [])),
  };
}

export function toFlowNodes(
  catalog: Catalog,
  doc: GraphDoc,
  problems: Map<string, Problem[]>,
  prev: Map<string, FlowNode>,
  select: Set<string> | null,
): FlowNode[] {
  const e = editorOf(doc);
  const collapsed = new Set(e.collapsed);
  const hiddenBy = new Map<string, string>();
  for (const f of e.frames) if (f.collapsed) for (const id of [...f.nodes, ...(f.notes ?? []).map(noteFlowId)]) hiddenBy.set(id, f.id);
  const selected = (id: string, old?: FlowNode) => (select ? select.has(id) : (old?.selected ?? false));
  const nodes: FlowNode[] = doc.nodes.map((n, i) => {
    const old = prev.get(n.id) as GraphFlowNode | undefined;
    const position = n.position ? { x: n.position[0], y: n.position[1] } : { x: 40 + (i % 4) * 220, y: 40 + Math.floor(i / 4) * 120 };
    const data = nodeData(catalog, doc, n, problems.get(n.id) ?? [], collapsed.has(n.id));
    const hidden = hiddenBy.has(n.id);
    const next: GraphFlowNode = {
      id: n.id,
      type: 'mnet',
      position: old?.dragging ? old.position : position,
      selected: !hidden && selected(n.id, old),
      measured: old?.measured,
      dragging: old?.dragging,
      hidden,
      // unchanged data keeps its object, so the memoised node view does not re-render
      data: old && sameData(old.data, data) ? old.data : data,
    };
    return old && old.data === next.data && old.selected === next.selected && !!old.hidden === hidden && samePos(old.position, next.position) ? old : next;
  });
  const notes: NoteFlowNode[] = e.notes.map((n) => {
    const id = noteFlowId(n.id);
    const old = prev.get(id) as NoteFlowNode | undefined;
    const size = n.size ?? NOTE_SIZE;
    const hidden = hiddenBy.has(id);
    return {
      id,
      type: 'note',
      position: old?.dragging ? old.position : { x: n.position[0], y: n.position[1] },
      width: size[0],
      height: size[1],
      selected: !hidden && selected(id, old),
      dragging: old?.dragging,
      measured: old?.measured,
      hidden,
      dragHandle: '.note-head',
      data: old && JSON.stringify(old.data.note) === JSON.stringify(n) ? old.data : { note: n },
    };
  });
  const frames: FrameFlowNode[] = e.frames.map((f, i) => {
    const id = frameFlowId(f.id);
    const old = prev.get(id) as FrameFlowNode | undefined;
    const data: FrameData = {
      frame: f,
      color: f.color ?? FRAME_COLORS[i % FRAME_COLORS.length],
      members: [...f.nodes, ...(f.notes ?? []).map(noteFlowId)],
    };
    return {
      id,
      type: 'frame',
      position: old?.position ?? { x: 0, y: 0 },
      selected: selected(id, old),
      dragging: old?.dragging,
      measured: old?.measured,
      // under the wires and the nodes
      zIndex: -1,
      dragHandle: '.frame-head',
      data: old && JSON.stringify(old.data) === JSON.stringify(data) ? old.data : data,
    };
  });
  return fitFrames(catalog, doc, [...frames, ...nodes, ...notes]);
}

/** The drawn box of a node or note: as measured, else as estimated. */
function boxOf(catalog: Catalog, doc: GraphDoc, n: FlowNode, collapsed: Set<string>): Rect {
  let width = n.measured?.width ?? n.width;
  let height = n.measured?.height ?? n.height;
  if (!width || !height) {
    const g = doc.nodes.find((x) => x.id === n.id);
    const est = g ? estimateNodeSize(nodeData(catalog, doc, g), collapsed.has(g.id)) : { width: 168, height: 60 };
    width = est.width;
    height = est.height;
  }
  return { x: n.position.x, y: n.position.y, width, height };
}

/**
 * Each frame's box around its members as they are now (positions mid-drag, sizes as
 * measured). A member being dragged on its own does not stretch its frame: where it is
 * dropped decides whether it stays in it. Returns `nodes` itself when nothing moved.
 */
export function fitFrames(catalog: Catalog, doc: GraphDoc, nodes: FlowNode[]): FlowNode[] {
  if (!nodes.some(isFrame)) return nodes;
  const e = editorOf(doc);
  const collapsed = new Set(e.collapsed);
  const byId = new Map(nodes.map((n) => [n.id, n]));
  let changed = false;
  const out = nodes.map((n) => {
    if (!isFrame(n)) return n;
    const framed = n.dragging;
    const members = n.data.members.map((id) => byId.get(id)).filter((m): m is FlowNode => !!m && (framed || !m.dragging));
    const r = frameRect(members.map((m) => boxOf(catalog, doc, m, collapsed)), !!n.data.frame.collapsed);
    if (!r) return n;
    if (samePos(n.position, r) && n.width === r.width && n.height === r.height) return n;
    changed = true;
    return { ...n, position: n.dragging ? n.position : { x: r.x, y: r.y }, width: r.width, height: r.height };
  });
  return changed ? out : nodes;
}

const sameData = (a: NodeData, b: NodeData): boolean => JSON.stringify(a) === JSON.stringify(b);
const samePos = (a: { x: number; y: number }, b: { x: number; y: number }): boolean => a.x === b.x && a.y === b.y;

/**
 * The wires, each drawn through its reroute points. A wire into or out of a collapsed frame
 * ends at the frame's header; one between two members of the same collapsed frame is hidden.
 */
export function toFlowEdges(catalog: Catalog, doc: GraphDoc, prev: Map<string, Edge>): Edge<WireData>[] {
  const byId = new Map(doc.nodes.map((n) => [n.id, n]));
  const e: Editor = editorOf(doc);
  const shutIn = new Map<string, string>();
  for (const f of e.frames) if (f.collapsed) for (const id of f.nodes) shutIn.set(id, frameFlowId(f.id));
  return doc.edges.map((w) => {
    const f = parseRef(w.from);
    const t = parseRef(w.to);
    const src = byId.get(f.node);
    const type = src ? (portsOf(catalog, doc, src).outputs.find((p) => p.name === f.port)?.type ?? 'any') : 'any';
    const id = edgeId(w);
    const sf = shutIn.get(f.node);
    const tf = shutIn.get(t.node);
    return {
      id,
      type: 'wire',
      source: sf ?? f.node,
      sourceHandle: sf ? 'out' : f.port,
      target: tf ?? t.node,
      targetHandle: tf ? 'in' : t.port,
      hidden: !!sf && sf === tf,
      selected: prev.get(id)?.selected ?? false,
      className: `wire wire-${type}`,
      style: { stroke: PORT_COLORS[type] },
      data: { wire: { from: w.from, to: w.to }, points: sf || tf ? [] : reroutesOf(e, w) },
    };
  });
}
