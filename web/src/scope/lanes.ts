/**
 * What one scope lane plots: a port's values over a window of sim time, read from the
 * timeline's kept frames. Pure, so it is tested without a canvas.
 */
import { portValue, type Timeline } from '../sim/timeline';

export interface LaneData {
  times: number[];
  /** One series per component (vec3: x, y, z); NaN where the port did not exist. */
  series: number[][];
  kind: 'scalar' | 'bool' | 'vec3' | 'missing';
  min: number;
  max: number;
}

/** The window `[t0, t1]` a scope of `seconds` shows: ending now, or around the frame being
 *  viewed while scrubbing (it stays inside the kept frames). */
export function scopeWindow(first: number, last: number, scrub: number | null, seconds: number): [number, number] {
  if (scrub === null) return [last - seconds, last];
  const end = Math.min(last, Math.max(scrub + seconds * 0.25, first + seconds));
  return [end - seconds, end];
}

export function laneData(timeline: Timeline, ref: string, t0: number, t1: number): LaneData {
  const times: number[] = [];
  const series: number[][] = [[], [], []];
  let kind: LaneData['kind'] = 'missing';
  let min = Infinity;
  let max = -Infinity;
  for (const f of timeline.range(t0, t1)) {
    const v = portValue(f, ref);
    times.push(f.time);
    const xs = v === undefined ? [NaN] : Array.isArray(v) ? v : [typeof v === 'boolean' ? (v ? 1 : 0) : v];
    if (v !== undefined) kind = Array.isArray(v) ? 'vec3' : typeof v === 'boolean' ? 'bool' : 'scalar';
    for (let k = 0; k < 3; k++) {
      const x = xs[k] ?? NaN;
      series[k].push(x);
      if (Number.isFinite(x)) {
        min = Math.min(min, x);
        max = Math.max(max, x);
      }
    }
  }
  const n = kind === 'vec3' ? 3 : 1;
  if (kind === 'bool') {
    min = 0;
    max = 1;
  } else if (!(max >= min)) {
    min = -1;
    max = 1;
  } else if (max - min < 1e-6) {
    min -= 0.5;
    max += 0.5;
  }
  return { times, series: series.slice(0, n), kind, min, max };
}
