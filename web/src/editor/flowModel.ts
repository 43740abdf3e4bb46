/** The document as React Flow nodes and edges (a view: nothing here is stored). */
import type { Edge } from '@xyflow/react';
import { nodeType, portsOf, type Catalog } from '../document/catalog';
import type { Problem } from '../document/core';
import type { GraphFlowNode, NodeData } from './NodeView';
import { PORT_COLORS } from './ports';
import { edgeId } from '../document/store';
import { parseRef, type GraphDoc, type GraphNode } from '../document/types';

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
export function nodeData(catalog: Catalog, doc: GraphDoc, n: GraphNode, problems: Problem[] = []): NodeData {
  const def = nodeType(catalog, n.type);
  return {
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
  prev: Map<string, GraphFlowNode>,
  select: Set<string> | null,
): GraphFlowNode[] {
  return doc.nodes.map((n, i) => {
    const old = prev.get(n.id);
    const position = n.position ? { x: n.position[0], y: n.position[1] } : { x: 40 + (i % 4) * 220, y: 40 + Math.floor(i / 4) * 120 };
    const data = nodeData(catalog, doc, n, problems.get(n.id) ?? []);
    const next: GraphFlowNode = {
      id: n.id,
      type: 'mnet',
      position: old?.dragging ? old.position : position,
      selected: select ? select.has(n.id) : (old?.selected ?? false),
      measured: old?.measured,
      dragging: old?.dragging,
      // unchanged data keeps its object, so the memoised node view does not re-render
      data: old && sameData(old.data, data) ? old.data : data,
    };
    return old && old.data === next.data && old.selected === next.selected && samePos(old.position, next.position) ? old : next;
  });
}

const sameData = (a: NodeData, b: NodeData): boolean => JSON.stringify(a) === JSON.stringify(b);
const samePos = (a: { x: number; y: number }, b: { x: number; y: number }): boolean => a.x === b.x && a.y === b.y;

export function toFlowEdges(catalog: Catalog, doc: GraphDoc, prev: Map<string, Edge>): Edge[] {
  const byId = new Map(doc.nodes.map((n) => [n.id, n]));
  return doc.edges.map((e) => {
    const f = parseRef(e.from);
    const t = parseRef(e.to);
    const src = byId.get(f.node);
    const type = src ? (portsOf(catalog, doc, src).outputs.find((p) => p.name === f.port)?.type ?? 'any') : 'any';
    const id = edgeId(e);
    return {
      id,
      source: f.node,
      sourceHandle: f.port,
      target: t.node,
      targetHandle: t.port,
      selected: prev.get(id)?.selected ?? false,
      className: `wire wire-${type}`,
      style: { stroke: PORT_COLORS[type] },
    };
  });
}
