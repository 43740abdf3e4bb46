import { useStore } from 'zustand';
import type { SimClient, SimSnapshot } from '../sim/SimClient';

export function useSim(client: SimClient): SimSnapshot {
  return useStore(client.state);
}
