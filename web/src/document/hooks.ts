/** React reads the document and the session through these (views never keep copies). */
import { useSyncExternalStore } from 'react';
import type { EditorSession, SessionState } from './session';
import type { GraphStore } from './store';
import type { GraphDoc } from './types';

export function useDoc(store: GraphStore): GraphDoc {
  return useSyncExternalStore(store.subscribe, store.getDoc);
}

export function useSession(session: EditorSession): SessionState {
  return useSyncExternalStore(session.subscribe, session.getState);
}
