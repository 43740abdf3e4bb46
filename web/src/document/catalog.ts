/**
 * The node catalog as the core reports it (`catalog_json()`), and the ports of a graph
 * node looked up in it. Nothing here knows what a node means: it reads the catalog.
 */
import type { GraphDoc, GraphNode, PortType } from './types';

export interface CatalogPort {
  name: string;
  type: PortType;
  doc?: string;
  required?: boolean;
  multiple?: boolean;
  default?: unknown;
}

export interface CatalogParam {
  name: string;
  kind: string;
  default?: unknown;
  min?: number;
  max?: number;
  doc?: string;
  choices?: string[];
}

export interface CatalogNode {
  type: string;
  category: string;
  doc: string;
  inputs: CatalogPort[];
  outputs: CatalogPort[];
  params: CatalogParam[];
}

export interface CatalogChannel {
  pattern: string;
  type: PortType;
  doc?: string;
}

export interface Catalog {
  format: string;
  nodes: CatalogNode[];
  channels: CatalogChannel[];
  channel_prefixes: { prefix: string; doc: string }[];
  /** `[output type, input type]` pairs a wire may join, as the core states them. */
  wires: [PortType, PortType][];
  humanoid: { channels: string[]; joints: { name: string; axes: string[]; kind: string }[]; feet?: string[] };
}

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
