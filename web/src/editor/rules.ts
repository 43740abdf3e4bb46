/**
 * Which wires the editor lets a designer draw: the core's connection rules as the catalog
 * states them (docs/graph-format.md "Ports and types"), checked while dragging so a wire
 * the core would refuse is refused at once, with its reason. The core still validates the
 * whole graph; this is only the early, local answer.
 */
import { portsOf, type Catalog, type CatalogPort } from './catalog';
import { parseRef, type GraphDoc, type PortRef, type PortType } from './types';

export type Verdict = { ok: true } | { ok: false; reason: string };

/** May an output of type `from` feed an input of type `to`? (bool feeds scalar as 0/1.) */
export function typesCompatible(from: PortType, to: PortType): boolean {
  return from === 'any' || to === 'any' || from === to || (from === 'bool' && to === 'scalar');
}

function findPort(catalog: Catalog, doc: GraphDoc, ref: PortRef, side: 'inputs' | 'outputs'): CatalogPort | null {
  const node = doc.nodes.find((n) => n.id === ref.node);
  if (!node) return null;
  return portsOf(catalog, doc, node)[side].find((p) => p.name === ref.port) ?? null;
}

/** True when `target` already reaches `source` along the edges (so source -> target closes a loop). */
export function reaches(doc: GraphDoc, start: string, goal: string): boolean {
  const next = new Map<string, string[]>();
  for (const e of doc.edges) {
    const a = parseRef(e.from).node;
    const b = parseRef(e.to).node;
    next.set(a, [...(next.get(a) ?? []), b]);
  }
  const seen = new Set<string>();
  const stack = [start];
  while (stack.length) {
    const n = stack.pop()!;
    if (n === goal) return true;
    if (seen.has(n)) continue;
    seen.add(n);
    stack.push(...(next.get(n) ?? []));
  }
  return false;
}

/** Checks a wire from an output to an input. */
export function checkConnection(catalog: Catalog, doc: GraphDoc, from: PortRef, to: PortRef): Verdict {
  const out = findPort(catalog, doc, from, 'outputs');
  const inp = findPort(catalog, doc, to, 'inputs');
  if (!out) return { ok: false, reason: `"${from.node}.${from.port}" is not an output` };
  if (!inp) return { ok: false, reason: `"${to.node}.${to.port}" is not an input` };
  if (from.node === to.node) return { ok: false, reason: 'a node cannot feed itself (cycle)' };
  if (!typesCompatible(out.type, inp.type)) {
    return { ok: false, reason: `type mismatch: ${out.type} output cannot feed ${inp.type} input "${to.port}"` };
  }
  if (reaches(doc, to.node, from.node)) {
    return { ok: false, reason: `would create a cycle: "${to.node}" already feeds "${from.node}"` };
  }
  if (doc.edges.some((e) => e.from === `${from.node}.${from.port}` && e.to === `${to.node}.${to.port}`)) {
    return { ok: false, reason: 'already connected' };
  }
  return { ok: true };
}

/** Catalog node types with a port that can take (or feed) a wire of `type`, for the palette
 *  opened by dropping a wire: `side` is the side of the new node's port. */
export function compatiblePort(ports: CatalogPort[], type: PortType, side: 'inputs' | 'outputs'): CatalogPort | null {
  return ports.find((p) => (side === 'inputs' ? typesCompatible(type, p.type) : typesCompatible(p.type, type))) ?? null;
}
