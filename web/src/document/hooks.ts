/** React reads the document and the session through these (views never keep copies). */
import { useMemo } from 'react';
import { useStore } from 'zustand';
import { applyOverlay, type Overlay, type OverlayStore } from './overlay';
import type { EditorSession, SessionState } from './session';
import type { GraphStore } from './store';
import type { GraphDoc } from './types';

export function useDoc(store: GraphStore): GraphDoc {
  return useStore(store.state, (s) => s.doc);
}

export function useSession(session: EditorSession): SessionState {
  return useStore(session.state);
}

/** What runs: the document with the sampler overlay on top (views show these values; edits
 *  still go to the store). Computed here, in step with the document, not a frame later. */
export function useShownDoc(store: GraphStore, overlays: OverlayStore): GraphDoc {
  const doc = useDoc(store);
  const overlay = useStore(overlays.state);
  return useMemo(() => applyOverlay(doc, overlay), [doc, overlay]);
}

/** The overlay, for the banner and the inspector's marks. */
export function useOverlay(overlays: OverlayStore): Overlay | null {
  return useStore(overlays.state);
}
