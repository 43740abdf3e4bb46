/**
 * The sampler overlay: parameter values laid over the document, visible and explicit.
 * The sampler's sliders interpolate a controller from its archive; the values it changes
 * (the exposed points) become an overlay instead of a graph swapped in behind the
 * editor's back. The session runs the document with the overlay on top (an ordinary
 * edit keeps it, re-applied), the inspector shows those values, and the designer commits
 * the overlay into the graph (one undoable edit) or drops it. Framework-free.
 */
import { createStore } from 'zustand/vanilla';
import type { GraphDoc, GraphNode } from './types';

/** One overlaid value: node `node`'s param `param` runs with `value`. */
export interface OverlayValue {
  node: string;
  param: string;
  value: unknown;
}

export interface Overlay {
  /** Who made it, for the banner ("sampler"). */
  source: string;
  values: OverlayValue[];
}

/** Equal as JSON, numbers within f32 rounding (the core may write them back as f32). */
function near(a: unknown, b: unknown): boolean {
  if (typeof a === 'number' && typeof b === 'number') return a === b || Math.abs(a - b) <= 1e-6 * Math.max(1, Math.abs(a), Math.abs(b));
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => near(x, b[i]));
  if (a && b && typeof a === 'object' && typeof b === 'object' && !Array.isArray(a) && !Array.isArray(b)) {
    const ka = Object.keys(a);
    const kb = Object.keys(b);
    return ka.length === kb.length && ka.every((k) => near((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]));
  }
  return a === b;
}

/** The params of `next` that differ from those of `base` (nodes matched by id). */
export function paramsChanged(base: GraphDoc, next: GraphDoc): OverlayValue[] {
  const byId = new Map(base.nodes.map((n) => [n.id, n]));
  const out: OverlayValue[] = [];
  for (const n of next.nodes) {
    const b = byId.get(n.id);
    if (!b || b.type !== n.type) continue;
    for (const [param, value] of Object.entries(n.params ?? {})) {
      if (!near(b.params?.[param], value)) out.push({ node: n.id, param, value });
    }
  }
  return out;
}

/** `doc` with the overlay's values in place (nodes it names that are gone are skipped). */
export function applyOverlay(doc: GraphDoc, overlay: Overlay | null): GraphDoc {
  if (!overlay?.values.length) return doc;
  const byNode = new Map<string, OverlayValue[]>();
  for (const v of overlay.values) byNode.set(v.node, [...(byNode.get(v.node) ?? []), v]);
  const nodes = doc.nodes.map((n): GraphNode => {
    const vs = byNode.get(n.id);
    if (!vs) return n;
    const params = { ...n.params };
    for (const v of vs) params[v.param] = v.value;
    return { ...n, params };
  });
  return { ...doc, nodes };
}

/** The overlay without the values whose param was edited between `before` and `after`:
 *  the designer's edit of a value wins over the overlay's. */
export function withoutEdited(overlay: Overlay, before: GraphDoc, after: GraphDoc): Overlay {
  const param = (d: GraphDoc, v: OverlayValue) => d.nodes.find((n) => n.id === v.node)?.params?.[v.param];
  const values = overlay.values.filter((v) => near(param(before, v), param(after, v)));
  return values.length === overlay.values.length ? overlay : { ...overlay, values };
}

/** The overlay the sampler proposes; the session applies it. A zustand vanilla store. */
export class OverlayStore {
  readonly state = createStore<Overlay | null>()(() => null);

  subscribe = (fn: () => void): (() => void) => this.state.subscribe(() => fn());
  get = (): Overlay | null => this.state.getState();

  /** An empty overlay is none; setting the same one again notifies nobody (zustand skips it). */
  set(overlay: Overlay | null): void {
    this.state.setState(overlay && overlay.values.length ? overlay : null, true);
  }
}
