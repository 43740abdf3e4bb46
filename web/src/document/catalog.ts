/**
 * The node catalog as the core reports it (`catalog_json()`), and the ports of a graph
 * node looked up in it. Nothing here knows what a node means: it reads the catalog.
 */
import type { ChannelSpec, EditorCatalog, NodeSpec, ParamSpec, PortSpec } from './coreTypes';
import type { GraphDoc, GraphNode } from './types';

// The catalog's shapes are generated from the core's Rust types (coreTypes.ts, by ts-rs),
// so they cannot drift from what `catalog_json()` returns.
/** A port as the editor shows it: the catalog's, or one it made up for a template instance
 *  or an unknown node type (name and type only). */
export type CatalogPort = Pick<PortSpec, 'name' | 'type'> & Partial<PortSpec>;
export type CatalogParam = ParamSpec;
export type CatalogNode = NodeSpec;
export type CatalogChannel = ChannelSpec;
export type Catalog = EditorCatalog;

export function parseCatalog(json: string): Catalog {
  const c = JSON.parse(json) as Catalog;
  if (!c || !Array.isArray(c.nodes)) throw new Error('the core returned a catalog without nodes');
  return c;
}

export function nodeType(catalog: Catalog, type: string): CatalogNode | null {
  return catalog.nodes.find((n) => n.type === type) ?? null;
}

export interface NodePorts {
  inputs: CatalogPort[];
  outputs: CatalogPort[];
  /** False when the type is not in the catalog (shown as a placeholder). */
  known: boolean;
}

/**
 * The ports a graph node has: the catalog's for its type; a template instance's from its
 * template's exposed inputs/outputs (type `any`: the core resolves them); an unknown
 * type's from the edges that name it, so a graph that names something unknown still opens.
 */
export function portsOf(catalog: Catalog, doc: GraphDoc, node: GraphNode): NodePorts {
  if (node.type === 'template') {
    const t = doc.templates?.find((x) => x.id === node.params?.template);
    return {
      known: true,
      inputs: (t?.inputs ?? []).map((p) => ({ name: p.name, type: 'any' as const, multiple: false })),
      outputs: (t?.outputs ?? []).map((p) => ({ name: p.name, type: 'any' as const })),
    };
  }
  const def = nodeType(catalog, node.type);
  if (def) return { known: true, inputs: def.inputs, outputs: def.outputs };
  const ins = new Set<string>();
  const outs = new Set<string>();
  for (const e of doc.edges) {
    const [fn, fp] = split(e.from);
    const [tn, tp] = split(e.to);
    if (fn === node.id) outs.add(fp);
    if (tn === node.id) ins.add(tp);
  }
  return {
    known: false,
    inputs: [...ins].map((name) => ({ name, type: 'any' as const })),
    outputs: [...outs].map((name) => ({ name, type: 'any' as const })),
  };
}

function split(ref: string): [string, string] {
  const i = ref.indexOf('.');
  return i < 0 ? [ref, ''] : [ref.slice(0, i), ref.slice(i + 1)];
}

/** The value a param has when the node does not set it. */
export function paramValue(node: GraphNode, p: CatalogParam): unknown {
  const v = node.params?.[p.name];
  return v === undefined ? p.default : v;
}
