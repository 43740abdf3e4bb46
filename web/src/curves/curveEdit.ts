/**
 * Edits of trajectory params as the curve editor makes them: keys moved, added, removed,
 * tangent modes and slopes set, step edges moved, dense samples shifted. They only rewrite
 * the points the file stores; what a curve looks like between them is the core's business
 * (it samples them, see curveSamples.ts). Pure functions, each returning new arrays.
 */

export type FileTangent = 'auto' | 'linear' | 'flat' | 'step';
/** A key's tangent mode as the editor shows it: `free` when slopes are given by hand. */
export type TangentMode = FileTangent | 'free';

export interface SplinePoint {
  t: number;
  v: number;
  in?: number;
  out?: number;
  tangent?: FileTangent;
}

export interface StepPoint {
  t: number;
  v: number | boolean;
}

/** Keys closer than this in time (s) are not allowed (the core needs increasing times). */
export const MIN_GAP = 1e-3;

const round = (x: number) => Number(x.toPrecision(7));

/** The spline points of a param value (anything malformed is left out). */
export function splinePoints(value: unknown): SplinePoint[] {
  if (!Array.isArray(value)) return [];
  return value.filter((p): p is SplinePoint => !!p && typeof p === 'object' && Number.isFinite(p.t) && Number.isFinite(p.v));
}

export function stepPoints(value: unknown): StepPoint[] {
  if (!Array.isArray(value)) return [];
  return value.filter((p): p is StepPoint => !!p && typeof p === 'object' && Number.isFinite(p.t));
}

export function keyMode(p: SplinePoint): TangentMode {
  if (p.tangent && p.tangent !== 'auto') return p.tangent;
  return p.in !== undefined || p.out !== undefined ? 'free' : 'auto';
}

/** Sets a key's tangent mode; `auto`, `linear`, `flat` and `step` drop hand-set slopes. */
export function setMode(points: SplinePoint[], i: number, mode: FileTangent): SplinePoint[] {
  return points.map((p, j) => {
    if (j !== i) return p;
    const { in: _in, out: _out, tangent: _t, ...rest } = p;
    return mode === 'auto' ? rest : { ...rest, tangent: mode };
  });
}

/** The time range key `i` may move in: between its neighbours and inside `[0, duration]`. */
export function keyRange(times: number[], i: number, duration: number): [number, number] {
  const lo = i > 0 ? times[i - 1] + MIN_GAP : 0;
  const hi = i < times.length - 1 ? times[i + 1] - MIN_GAP : duration;
  return [lo, Math.max(lo, hi)];
}

const clamp = (x: number, [lo, hi]: [number, number]) => Math.min(hi, Math.max(lo, x));

/** Moves key `i` to `(t, v)`; time stays between the neighbouring keys (keys keep order). */
export function moveKey(points: SplinePoint[], i: number, t: number, v: number, duration: number): SplinePoint[] {
  const range = keyRange(points.map((p) => p.t), i, duration);
  return points.map((p, j) => (j === i ? { ...p, t: round(clamp(t, range)), v: round(v) } : p));
}

/** Inserts a key at `(t, v)` in time order; null when a key is already that close. */
export function addKey(points: SplinePoint[], t: number, v: number, duration: number): { points: SplinePoint[]; index: number } | null {
  const tt = round(Math.min(duration, Math.max(0, t)));
  if (points.some((p) => Math.abs(p.t - tt) < MIN_GAP)) return null;
  const index = points.filter((p) => p.t < tt).length;
  const next = [...points.slice(0, index), { t: tt, v: round(v) }, ...points.slice(index)];
  return { points: next, index };
}

/** Removes key `i`; null when it is the last one (a curve needs one). */
export function removeAt<T>(points: T[], i: number): T[] | null {
  if (points.length <= 1 || i < 0 || i >= points.length) return null;
  return points.filter((_, j) => j !== i);
}

/**
 * Sets a slope by dragging a tangent handle: both sides together (aligned handles), or only
 * the dragged side when `broken`. The key becomes `free`, except a step key, which keeps
 * holding and takes the incoming slope only.
 */
export function setSlope(points: SplinePoint[], i: number, side: 'in' | 'out', slope: number, broken: boolean): SplinePoint[] {
  const s = round(slope);
  return points.map((p, j) => {
    if (j !== i) return p;
    if (p.tangent === 'step') return { ...p, in: s };
    const { tangent: _t, ...rest } = p;
    if (!broken) return { ...rest, in: s, out: s };
    return { ...rest, in: p.in ?? s, out: p.out ?? s, [side]: s };
  });
}

/** Moves step edge (point) `i` to time `t`, between its neighbours. */
export function moveEdge(points: StepPoint[], i: number, t: number, duration: number): StepPoint[] {
  const range = keyRange(points.map((p) => p.t), i, duration);
  return points.map((p, j) => (j === i ? { ...p, t: round(clamp(t, range)) } : p));
}

/** Adds an edge at `t` inside a hold of value `holding`: from `t` on the value flips. */
export function addEdge(points: StepPoint[], t: number, holding: boolean, duration: number): { points: StepPoint[]; index: number } | null {
  const tt = round(Math.min(duration, Math.max(0, t)));
  if (points.some((p) => Math.abs(p.t - tt) < MIN_GAP)) return null;
  const index = points.filter((p) => p.t < tt).length;
  return { points: [...points.slice(0, index), { t: tt, v: holding ? 0 : 1 }, ...points.slice(index)], index };
}

/** Flips the value point `i` starts. */
export function flipHold(points: StepPoint[], i: number): StepPoint[] {
  return points.map((p, j) => (j === i ? { ...p, v: p.v === true || p.v === 1 ? 0 : 1 } : p));
}

export const isHigh = (p: StepPoint): boolean => p.v === true || p.v === 1;

/** The point whose hold contains time `t` (the last at or before it), or -1 before the first. */
export function holdAt(points: StepPoint[], t: number): number {
  let k = -1;
  points.forEach((p, i) => {
    if (p.t <= t) k = i;
  });
  return k;
}

/** Dense samples moved up or down by `dv` (the editable offset of a mocap curve). */
export function shiftValues(values: number[], dv: number): number[] {
  return values.map((v) => round(v + dv));
}

export function denseValues(value: unknown): number[] {
  return Array.isArray(value) ? value.filter((v): v is number => Number.isFinite(v)) : [];
}
