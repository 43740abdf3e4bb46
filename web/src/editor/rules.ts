/**
 * Which wires the editor lets a designer draw. The verdict on types and cycles is the
 * core's (`check_edge_json` compiles the graph with the wire added); the editor only checks
 * what it can see itself (the ports exist, the wire is new) and reads the type pairs the
 * catalog lists for filtering the palette.
 */
import { portsOf, type Catalog, type CatalogPort } from '../document/catalog';
import type { Core, Verdict } from '../document/core';
import { serializeDoc } from '../document/store';
import { refString, type GraphDoc, type PortRef, type PortType } from '../document/types';

export type { Verdict };

/** May an output of type `from` feed an input of type `to`? As the catalog's `wires` say. */
export function typesCompatible(catalog: Catalog, from: PortType, to: PortType): boolean {
  return catalog.wires.some(([a, b]) => a === from && b === to);
}

function findPort(catalog: Catalog, doc: GraphDoc, ref: PortRef, side: 'inputs' | 'outputs'): CatalogPort | null {
  const node = doc.nodes.find((n) => n.id === ref.node);
  if (!node) return null;
  return portsOf(catalog, doc, node)[side].find((p) => p.name === ref.port) ?? null;
}

/** Checks a wire from an output to an input. */
export function checkConnection(core: Core, doc: GraphDoc, from: PortRef, to: PortRef): Verdict {
  if (!findPort(core.catalog, doc, from, 'outputs')) return { ok: false, reason: `"${refString(from)}" is not an output` };
  if (!findPort(core.catalog, doc, to, 'inputs')) return { ok: false, reason: `"${refString(to)}" is not an input` };
  if (doc.edges.some((e) => e.from === refString(from) && e.to === refString(to))) {
    return { ok: false, reason: 'already connected' };
  }
  return core.checkEdge(serializeDoc(doc), refString(from), refString(to));
}

/** Catalog node types with a port that can take (or feed) a wire of `type`, for the palette
 *  opened by dropping a wire: `side` is the side of the new node's port. */
export function compatiblePort(
  catalog: Catalog,
  ports: CatalogPort[],
  type: PortType,
  side: 'inputs' | 'outputs',
): CatalogPort | null {
  return (
    ports.find((p) => (side === 'inputs' ? typesCompatible(catalog, type, p.type) : typesCompatible(catalog, p.type, type))) ??
    null
  );
}
