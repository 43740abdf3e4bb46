/** Mapping between a position on a time track (0..1) and a time in `[first, last]`. */

export function trackTime(fraction: number, first: number, last: number): number {
  const f = Math.min(1, Math.max(0, Number.isFinite(fraction) ? fraction : 0));
  return first + f * Math.max(0, last - first);
}

export function trackFraction(time: number, first: number, last: number): number {
  if (!(last > first)) return 1;
  return Math.min(1, Math.max(0, (time - first) / (last - first)));
}

/** A "nice" grid step (1, 2 or 5 times a power of ten) near `span / count`. */
export function niceStep(span: number, count: number): number {
  const raw = Math.abs(span) / Math.max(1, count);
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

/** Grid values `k * step` within `[lo, hi]`. */
export function ticks(lo: number, hi: number, step: number): number[] {
  if (!(step > 0) || !(hi >= lo)) return [];
  const out: number[] = [];
  for (let k = Math.ceil(lo / step - 1e-9); k * step <= hi + 1e-9 && out.length < 1000; k++) out.push(Number((k * step).toPrecision(12)));
  return out;
}
