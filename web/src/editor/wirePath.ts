/**
 * The SVG path of a wire through its reroute points: a curve leaving and entering each
 * point horizontally, like the wires between sockets (and Blender's reroutes), so a wire
 * with points looks like one without, bent where the designer put the points.
 */
import type { Point } from '../document/editorData';

export function wirePath(source: Point, points: Point[], target: Point): string {
  const path = [source, ...points, target];
  let d = `M${path[0][0]},${path[0][1]}`;
  for (let i = 1; i < path.length; i++) {
    const [ax, ay] = path[i - 1];
    const [bx, by] = path[i];
    const pull = Math.max(Math.abs(bx - ax) / 2, 24);
    d += ` C${ax + pull},${ay} ${bx - pull},${by} ${bx},${by}`;
  }
  return d;
}
