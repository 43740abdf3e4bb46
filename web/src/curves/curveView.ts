/**
 * The curve editor's view: which span of time and value fills the plot, the mapping to
 * pixels, the grid and snapping to it. Pure.
 */
import { niceStep, ticks } from '../timeline/track';

export interface View {
  t0: number;
  t1: number;
  v0: number;
  v1: number;
  /** Plot size in px. */
  w: number;
  h: number;
}

/** How far past the end the plot shows what the loop mode does (loop, once, hold). */
export const AFTER_END = 0.5;
const PAD = 0.12;

/** A view of `[0, duration * (1 + AFTER_END)]` fitting every value given (samples, keys). */
export function fitView(duration: number, values: number[], w: number, h: number, fixed?: [number, number]): View {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of values) {
    if (Number.isFinite(v)) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
  }
  if (fixed) [lo, hi] = fixed;
  if (!(hi >= lo)) [lo, hi] = [-1, 1];
  if (hi - lo < 1e-3) [lo, hi] = [lo - 0.5, hi + 0.5];
  const pad = (hi - lo) * PAD;
  const d = duration > 0 ? duration : 1;
  return { t0: -d * 0.02, t1: d * (1 + AFTER_END), v0: lo - pad, v1: hi + pad, w: Math.max(1, w), h: Math.max(1, h) };
}

export const toX = (v: View, t: number): number => ((t - v.t0) / (v.t1 - v.t0)) * v.w;
export const toY = (v: View, x: number): number => (1 - (x - v.v0) / (v.v1 - v.v0)) * v.h;
export const fromX = (v: View, px: number): number => v.t0 + (px / v.w) * (v.t1 - v.t0);
export const fromY = (v: View, py: number): number => v.v0 + (1 - py / v.h) * (v.v1 - v.v0);

/** Grid: labelled lines and the finer lines keys snap to. */
export function grid(v: View): { t: number[]; tMinor: number[]; v: number[]; vMinor: number[]; dt: number; dv: number } {
  const dt = niceStep(v.t1 - v.t0, 30);
  const dv = niceStep(v.v1 - v.v0, 16);
  return {
    t: ticks(Math.max(0, v.t0), v.t1, niceStep(v.t1 - v.t0, 6)),
    tMinor: ticks(Math.max(0, v.t0), v.t1, dt),
    v: ticks(v.v0, v.v1, niceStep(v.v1 - v.v0, 4)),
    vMinor: ticks(v.v0, v.v1, dv),
    dt,
    dv,
  };
}

export function snap(x: number, step: number): number {
  return step > 0 ? Number((Math.round(x / step) * step).toPrecision(10)) : x;
}

/** Where a tangent handle sits, `len` px from its key along the slope (value per second). */
export function handlePoint(v: View, t: number, value: number, slope: number, side: 'in' | 'out', len = 42): { x: number; y: number } {
  const sx = v.w / (v.t1 - v.t0);
  const sy = v.h / (v.v1 - v.v0);
  const dx = sx;
  const dy = -slope * sy;
  const n = Math.hypot(dx, dy) || 1;
  const k = (side === 'out' ? 1 : -1) * (len / n);
  return { x: toX(v, t) + dx * k, y: toY(v, value) + dy * k };
}

/** The slope a handle dragged to pixel `(x, y)` gives its key (never vertical). */
export function slopeFromHandle(v: View, t: number, value: number, x: number, y: number, side: 'in' | 'out'): number {
  const sx = v.w / (v.t1 - v.t0);
  const sy = v.h / (v.v1 - v.v0);
  let dx = x - toX(v, t);
  const dy = y - toY(v, value);
  // the handle stays on its own side of the key
  dx = side === 'out' ? Math.max(2, dx) : Math.min(-2, dx);
  return -(dy / sy) / (dx / sx);
}
