import { useSyncExternalStore } from 'react';
import type { SimClient, SimSnapshot } from '../sim/SimClient';

export function useSim(client: SimClient): SimSnapshot {
  return useSyncExternalStore(client.subscribe, client.getSnapshot);
}
