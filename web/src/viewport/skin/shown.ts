/** The skin the 3D view shows now (for the Mesh / Boxes / Both toggle and the exporters),
 *  and what is drawn. Not part of the document: a share link shows boxes. */
import { createStore } from 'zustand/vanilla';
import type { ShowMode } from '../CharacterView';
import type { SkinRig } from './SkinRig';

export interface ShownSkin {
  rig: SkinRig | null;
  /** The glTF file's name. */
  file: string;
  glb: ArrayBuffer | null;
  mode: ShowMode;
  /** Why a kept skin could not be shown (the boxes are). */
  error: string | null;
}

export const shownSkin = createStore<ShownSkin>()(() => ({ rig: null, file: '', glb: null, mode: 'boxes', error: null }));

/** The rig when the mesh is drawn (Mesh or Both): exports then use the user's skeleton. */
export function skinInUse(): SkinRig | null {
  const s = shownSkin.getState();
  return s.rig && s.mode !== 'boxes' ? s.rig : null;
}
