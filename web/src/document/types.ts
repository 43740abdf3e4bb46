/**
 * The graph document: the `mnet-graph` file as plain data, exactly as it is stored
 * (docs/graph-format.md). The editor keeps unknown top-level fields (settings, templates,
 * editor, description) verbatim so that saving gives back the file it opened.
 */

/** The format this build writes: the core's (`catalog.format`; a unit test keeps them equal). */
export const GRAPH_FORMAT = 'mnet-graph/2';
export type PortType = 'scalar' | 'bool' | 'vec3' | 'any';

export interface GraphNode {
  id: string;
  type: string;
  params?: Record<string, unknown>;
  position?: [number, number];
  label?: string;
}

export interface GraphEdge {
  /** "node.port" of an output. */
  from: string;
  /** "node.port" of an input. */
  to: string;
}

export interface TemplateDef {
  id: string;
  inputs?: { name: string; to?: string[] }[];
  outputs?: { name: string; from?: string }[];
  [key: string]: unknown;
}

export interface GraphDoc {
  format: string;
  name?: string;
  nodes: GraphNode[];
  edges: GraphEdge[];
  templates?: TemplateDef[];
  [key: string]: unknown;
}

export interface PortRef {
  node: string;
  port: string;
}

/** "node.port" -> {node, port}; node ids never contain a dot, so split at the first. */
export function parseRef(ref: string): PortRef {
  const i = ref.indexOf('.');
  return i < 0 ? { node: ref, port: '' } : { node: ref.slice(0, i), port: ref.slice(i + 1) };
}

export const refString = (r: PortRef): string => `${r.node}.${r.port}`;
