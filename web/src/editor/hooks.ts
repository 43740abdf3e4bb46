import { useCallback, useSyncExternalStore } from 'react';
import type { SimClient } from '../sim/SimClient';
import { formatValue } from './ports';
import type { EditorSession, SessionState } from './session';
import type { GraphStore } from './store';
import type { GraphDoc } from './types';

export function useDoc(store: GraphStore): GraphDoc {
  return useSyncExternalStore(store.subscribe, store.getDoc);
}

export function useSession(session: EditorSession): SessionState {
  return useSyncExternalStore(session.subscribe, session.getState);
}

/** The live value of one output, as text (a string, so equal values do not re-render). */
export function useLiveValue(client: SimClient, ref: string): string {
  const get = useCallback(() => formatValue(client.valueOf(ref)), [client, ref]);
  return useSyncExternalStore(client.subscribeValues, get);
}
