import { useCallback, useSyncExternalStore } from 'react';
import type { SimClient } from '../sim/SimClient';
import { formatValue } from '../ui/formatValue';

/** The live value of one output, as text (a string, so equal values do not re-render). */
export function useLiveValue(client: SimClient, ref: string): string {
  const get = useCallback(() => formatValue(client.valueOf(ref)), [client, ref]);
  return useSyncExternalStore(client.subscribeValues, get);
}
