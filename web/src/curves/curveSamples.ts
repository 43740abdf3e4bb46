/** The core's samples of one trajectory node, asked for with a one-node graph (cheap, and
 *  independent of problems elsewhere in the document). */
import { useMemo } from 'react';
import type { Core, CurveSamples } from '../document/core';
import type { GraphNode } from '../document/types';
import { AFTER_END } from './curveView';

/** Samples across the plot; enough that a dense curve keeps its detail. */
export function sampleCount(node: GraphNode): number {
  const values = node.params?.values;
  const dense = Array.isArray(values) ? values.length * (1 + AFTER_END) * 2 : 0;
  return Math.min(10000, Math.max(600, Math.ceil(dense)));
}

export function sampleNode(core: Core, node: GraphNode, duration: number): CurveSamples | { error: string } {
  const graph = JSON.stringify({ format: core.catalog.format, nodes: [{ id: node.id, type: node.type, params: node.params ?? {} }] });
  return core.sample(graph, node.id, 0, duration * (1 + AFTER_END), sampleCount(node));
}

export function useCurveSamples(core: Core, node: GraphNode, duration: number): CurveSamples | { error: string } {
  const key = JSON.stringify([node.id, node.type, node.params, duration]);
  return useMemo(() => sampleNode(core, node, duration), [core, key]);
}
