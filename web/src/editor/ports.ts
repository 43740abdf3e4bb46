/** Socket colours per port type, the same on handles, wires, the palette and the inspector
 *  (Blender: grey for numbers, pink for booleans, violet for vectors). */
import type { PortType } from './types';

export const PORT_COLORS: Record<PortType, string> = {
  scalar: '#a1a8b3',
  bool: '#e86fb4',
  vec3: '#7b6cf0',
  any: '#e0c050',
};

export const PORT_LABEL: Record<PortType, string> = {
  scalar: 'scalar',
  bool: 'bool / step',
  vec3: 'vec3',
  any: 'any',
};

/** A live value as a short text for a socket. */
export function formatValue(v: unknown): string {
  if (typeof v === 'boolean') return v ? 'on' : 'off';
  if (typeof v === 'number') return fmt(v);
  if (Array.isArray(v)) return v.map((x) => (typeof x === 'number' ? fmt(x) : String(x))).join(' ');
  return '';
}

function fmt(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return x.toExponential(1);
  return String(Number(x.toFixed(a >= 100 ? 1 : 3)));
}
