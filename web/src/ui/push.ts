/**
 * The push tool's force: a direction named in the character's frame (it faces +z, its left
 * is +x, y up) or an angle, scaled to the force in newtons. Pure.
 */
import type { Vec3 } from '../sim/protocol';

export const DIRECTIONS: Record<string, Vec3> = {
  forward: [0, 0, 1],
  backward: [0, 0, -1],
  left: [1, 0, 0],
  right: [-1, 0, 0],
  up: [0, 1, 0],
  down: [0, -1, 0],
};

export const CUSTOM = 'angle';

/** A unit vector `azimuth` degrees from forward towards the left, `elevation` degrees up. */
export function angleDirection(azimuth: number, elevation: number): Vec3 {
  const a = (azimuth * Math.PI) / 180;
  const e = (elevation * Math.PI) / 180;
  const c = Math.cos(e);
  const clean = (x: number) => (Math.abs(x) < 1e-12 ? 0 : x);
  return [clean(Math.sin(a) * c), clean(Math.sin(e)), clean(Math.cos(a) * c)];
}

export function pushForce(direction: string, force: number, azimuth = 0, elevation = 0): Vec3 {
  const d = direction === CUSTOM ? angleDirection(azimuth, elevation) : (DIRECTIONS[direction] ?? DIRECTIONS.backward);
  return [d[0] * force, d[1] * force, d[2] * force];
}

/** A push's description for the page, e.g. "150 N backward on torso for 0.2 s at 1 s". */
export function describePush(p: { body: string; direction: string; force: number; duration: number; azimuth?: number; elevation?: number; at?: number }): string {
  const dir = p.direction === CUSTOM ? `at ${p.azimuth ?? 0}° (${p.elevation ?? 0}° up)` : p.direction;
  return `${p.force} N ${dir} on ${p.body} for ${p.duration} s${p.at === undefined ? '' : ` at ${p.at} s`}`;
}
