import { overlaps, type Rect } from './frameGeometry';

/** Flow units between the view's edge and the content it is moved to. */
const MARGIN = 40;

/**
 * Where (flow coordinates) the top-left corner of a big graph's first view goes, for a view
 * `view.width` x `view.height` flow units big over content whose bounds are `bounds`: the
 * bounds' corner, unless nothing of `items` (the nodes, notes and collapsed frames a person
 * reads) would be in view there, as when frames leave that corner empty; then the item
 * nearest the corner (distances in view sizes, so a wide view looks along the top first),
 * a margin in from the view's edge.
 */
export function firstViewCorner(bounds: Rect, view: { width: number; height: number }, items: Rect[]): { x: number; y: number } {
  const corner = { x: bounds.x, y: bounds.y };
  const seen = { ...corner, ...view };
  if (items.length === 0 || items.some((r) => overlaps(r, seen))) return corner;
  const reach = (r: Rect) => (r.x - bounds.x) / view.width + (r.y - bounds.y) / view.height;
  const near = items.reduce((a, r) => (reach(r) < reach(a) ? r : a));
  return { x: Math.max(bounds.x, near.x - MARGIN), y: Math.max(bounds.y, near.y - MARGIN) };
}
