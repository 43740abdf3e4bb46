/** The clip waiting in the Tracking panel ("Simulate this clip" on an opened .bvh), or
 *  none. Not part of the document: nothing is loaded until "Open the simulated result". */
import { createStore } from 'zustand/vanilla';

export interface PendingClip {
  /** The file's name, as opened. */
  file: string;
  bvh: string;
}

export const pendingClip = createStore<{ clip: PendingClip | null }>()(() => ({ clip: null }));
