/**
 * Which curve editor a node gets, read from the catalog (never from a list of type names):
 * a param of kind `spline_points` (keys with tangents), `step_points` (0/1 holds) or, for a
 * trajectory, `numbers` (dense samples, e.g. mocap).
 */
import { nodeType, type Catalog } from '../document/catalog';
import type { GraphNode } from '../document/types';

export type CurveKind = 'spline' | 'step' | 'dense';

export interface CurveSpec {
  kind: CurveKind;
  /** The param holding the points or values. */
  param: string;
  /** The params for the duration and the loop mode, when the type has them. */
  duration: string | null;
  mode: string | null;
  modes: string[];
}

export function curveSpec(catalog: Catalog, node: GraphNode | undefined): CurveSpec | null {
  if (!node) return null;
  const def = nodeType(catalog, node.type);
  if (!def) return null;
  const find = (kind: string) => def.params.find((p) => p.kind === kind);
  const spline = find('spline_points');
  const step = find('step_points');
  const dense = def.category === 'trajectory' ? find('numbers') : undefined;
  const points = spline ?? step ?? dense;
  if (!points) return null;
  const duration = def.params.find((p) => p.kind === 'number' && p.name === 'duration');
  const mode = def.params.find((p) => p.kind === 'choice' && p.name === 'mode');
  return {
    kind: spline ? 'spline' : step ? 'step' : 'dense',
    param: points.name,
    duration: duration?.name ?? null,
    mode: mode?.name ?? null,
    modes: mode?.choices ?? [],
  };
}
