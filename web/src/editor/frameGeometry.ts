/**
 * Where a frame is drawn: around its members' boxes with a margin and a title row above
 * them (Blender's frame with Shrink on), or its title row alone when collapsed. Arrange
 * gives ELK the same margins (arrange.ts), so a laid-out frame is exactly the box ELK made.
 */
export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** Space between a frame's edge and its members. */
export const FRAME_PAD = 16;
/** The title row above the members. */
export const FRAME_HEAD = 30;

/** The frame around `members` (top-left boxes), or null when it has none. */
export function frameRect(members: Rect[], collapsed = false): Rect | null {
  if (!members.length) return null;
  const x0 = Math.min(...members.map((m) => m.x));
  const y0 = Math.min(...members.map((m) => m.y));
  const x1 = Math.max(...members.map((m) => m.x + m.width));
  const y1 = Math.max(...members.map((m) => m.y + m.height));
  const x = x0 - FRAME_PAD;
  const y = y0 - FRAME_PAD - FRAME_HEAD;
  const width = x1 - x0 + 2 * FRAME_PAD;
  return collapsed ? { x, y, width, height: FRAME_HEAD } : { x, y, width, height: y1 - y + FRAME_PAD };
}

export const overlaps = (a: Rect, b: Rect): boolean =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

export const contains = (r: Rect, x: number, y: number): boolean => x >= r.x && x <= r.x + r.width && y >= r.y && y <= r.y + r.height;
