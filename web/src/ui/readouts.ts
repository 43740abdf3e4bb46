/**
 * Turns whatever `sensors_json()` reports into flat rows for the side panel, without
 * knowing the sensor names (the core owns them): nested objects and arrays of objects
 * become "feet 1 · in contact" style labels; numeric arrays stay vectors.
 */
export type ReadoutValue =
  | { kind: 'number'; value: number }
  | { kind: 'vector'; value: number[] }
  | { kind: 'bool'; value: boolean }
  | { kind: 'text'; value: string };

export interface ReadoutRow {
  label: string;
  value: ReadoutValue;
}

const words = (k: string) => k.replace(/_/g, ' ');

export function flattenReadouts(obj: Record<string, unknown>, prefix = '', maxRows = 64): ReadoutRow[] {
  const rows: ReadoutRow[] = [];
  const visit = (label: string, v: unknown) => {
    if (rows.length >= maxRows) return;
    if (typeof v === 'number') rows.push({ label, value: { kind: 'number', value: v } });
    else if (typeof v === 'boolean') rows.push({ label, value: { kind: 'bool', value: v } });
    else if (Array.isArray(v) && v.length > 0 && v.every((x) => typeof x === 'number')) {
      rows.push({ label, value: { kind: 'vector', value: v as number[] } });
    } else if (Array.isArray(v)) {
      v.forEach((x, i) => visit(`${label} ${i + 1}`, x));
    } else if (v && typeof v === 'object') {
      for (const [k, x] of Object.entries(v)) visit(label ? `${label} · ${words(k)}` : words(k), x);
    } else rows.push({ label, value: { kind: 'text', value: v === null || v === undefined ? '—' : String(v) } });
  };
  for (const [k, v] of Object.entries(obj)) visit(prefix + words(k), v);
  return rows;
}

export function formatNumber(v: number, digits = 3): string {
  if (!Number.isFinite(v)) return String(v);
  const s = v.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
}
