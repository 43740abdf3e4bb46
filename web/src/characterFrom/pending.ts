/** The skeleton file waiting in the "New character from" dialog (dropped or opened), or
 *  none. Not part of the document: nothing is loaded until "Use this character". */
import { createStore } from 'zustand/vanilla';
import type { SkeletonKind } from './fromCore';

export interface PendingSkeleton {
  name: string;
  kind: SkeletonKind;
  bytes: Uint8Array;
}

export const pendingSkeleton = createStore<{ file: PendingSkeleton | null }>()(() => ({ file: null }));

/** A skeleton file over this is refused from its size, before any of it is read. */
export const SKELETON_FILE_LIMIT = 64 << 20;
