import { useStore } from 'zustand';
import type { SimClient } from '../sim/SimClient';
import { portValue } from '../sim/timeline';
import { formatValue } from '../ui/formatValue';

/** The live value of one output, as text (a string, so equal values do not re-render). */
export function useLiveValue(client: SimClient, ref: string): string {
  return useStore(client.values, (f) => formatValue(f ? portValue(f, ref) : undefined));
}
