/**
 * What changed between two versions of a graph document: nodes added and removed, a
 * node's type, label and parameters (old -> new), wires added and removed, nodes moved, and
 * the file's other sections (settings, templates, sampling...). Pure: the history panel
 * lists it and the diff canvas colours it.
 */
import { edgeId } from '../document/store';
import type { GraphDoc, GraphEdge, GraphNode } from '../document/types';

export interface ValueChange {
  /** "params.gain", "type", "label", or a top-level section ("settings"). */
  path: string;
  before: unknown;
  after: unknown;
}

export interface NodeChange {
  id: string;
  type: string;
  changes: ValueChange[];
}

export interface GraphDiff {
  added: GraphNode[];
  removed: GraphNode[];
  changed: NodeChange[];
  /** Nodes whose only change is their position. */
  moved: string[];
  addedEdges: GraphEdge[];
  removedEdges: GraphEdge[];
  /** Top-level sections other than the nodes and wires. */
  sections: ValueChange[];
}

export type DiffStatus = 'added' | 'removed' | 'changed' | 'same';

const same = (a: unknown, b: unknown): boolean => JSON.stringify(a) === JSON.stringify(b);

function nodeChanges(a: GraphNode, b: GraphNode): ValueChange[] {
  const out: ValueChange[] = [];
  if (a.type !== b.type) out.push({ path: 'type', before: a.type, after: b.type });
  if ((a.label ?? '') !== (b.label ?? '')) out.push({ path: 'label', before: a.label, after: b.label });
  const pa = a.params ?? {};
  const pb = b.params ?? {};
  const keys = [...new Set([...Object.keys(pa), ...Object.keys(pb)])].sort();
  for (const k of keys) if (!same(pa[k], pb[k])) out.push({ path: `params.${k}`, before: pa[k], after: pb[k] });
  return out;
}

/** The changes from `a` (older) to `b` (newer). */
export function diffDocs(a: GraphDoc, b: GraphDoc): GraphDiff {
  const inA = new Map(a.nodes.map((n) => [n.id, n]));
  const inB = new Map(b.nodes.map((n) => [n.id, n]));
  const changed: NodeChange[] = [];
  const moved: string[] = [];
  for (const n of b.nodes) {
    const old = inA.get(n.id);
    if (!old) continue;
    const changes = nodeChanges(old, n);
    if (changes.length) changed.push({ id: n.id, type: n.type, changes });
    else if (!same(old.position, n.position)) moved.push(n.id);
  }
  const edgesA = new Set(a.edges.map(edgeId));
  const edgesB = new Set(b.edges.map(edgeId));
  const sections: ValueChange[] = [];
  const keys = [...new Set([...Object.keys(a), ...Object.keys(b)])].filter((k) => k !== 'nodes' && k !== 'edges').sort();
  for (const k of keys) if (!same(a[k], b[k])) sections.push({ path: k, before: a[k], after: b[k] });
  return {
    added: b.nodes.filter((n) => !inA.has(n.id)),
    removed: a.nodes.filter((n) => !inB.has(n.id)),
    changed,
    moved,
    addedEdges: b.edges.filter((e) => !edgesA.has(edgeId(e))),
    removedEdges: a.edges.filter((e) => !edgesB.has(edgeId(e))),
    sections,
  };
}

export function isEmptyDiff(d: GraphDiff): boolean {
  return !d.added.length && !d.removed.length && !d.changed.length && !d.moved.length && !d.addedEdges.length && !d.removedEdges.length && !d.sections.length;
}

/** A value as the list shows it: numbers as they are, the rest as short JSON. */
export function showValue(v: unknown, max = 60): string {
  if (v === undefined) return '(none)';
  const text = typeof v === 'string' ? JSON.stringify(v) : JSON.stringify(v) ?? String(v);
  return text.length > max ? `${text.slice(0, max - 1)}…` : text;
}

/**
 * Both versions on one canvas: the newer one's nodes and wires, plus the older one's removed
 * nodes (where they were) and wires, each with its status.
 */
export function unionView(a: GraphDoc, b: GraphDoc, d: GraphDiff = diffDocs(a, b)): { doc: GraphDoc; nodes: Map<string, DiffStatus>; edges: Map<string, DiffStatus> } {
  const nodes = new Map<string, DiffStatus>(b.nodes.map((n) => [n.id, 'same']));
  for (const n of d.added) nodes.set(n.id, 'added');
  for (const c of d.changed) nodes.set(c.id, 'changed');
  for (const n of d.removed) nodes.set(n.id, 'removed');
  const edges = new Map<string, DiffStatus>(b.edges.map((e) => [edgeId(e), 'same']));
  for (const e of d.addedEdges) edges.set(edgeId(e), 'added');
  for (const e of d.removedEdges) edges.set(edgeId(e), 'removed');
  const templates = [...(b.templates ?? []), ...(a.templates ?? []).filter((t) => !(b.templates ?? []).some((u) => u.id === t.id))];
  const doc: GraphDoc = { ...b, nodes: [...b.nodes, ...d.removed], edges: [...b.edges, ...d.removedEdges], templates };
  return { doc, nodes, edges };
}
