/** Shows the skin kept for the document's embedded character (skinStore.ts), once the
 *  simulation runs that character's bodies; none for a shipped character or a share link
 *  from another browser. */
import { useEffect, type RefObject } from 'react';
import { useStore } from 'zustand';
import { createStore } from 'zustand/vanilla';
import type { GraphStore } from '../../document/store';
import type { GraphDoc } from '../../document/types';
import type { BodyInfo } from '../../sim/protocol';
import type { CharacterView } from '../CharacterView';
import { shownSkin } from './shown';
import { parseGlb, SkinRig, type RigBody } from './SkinRig';
import { loadSkin, skinKey } from './skinStore';

const NO_DOC = createStore<{ doc: GraphDoc }>()(() => ({ doc: { nodes: [] } as unknown as GraphDoc }));

/** The character's rest centres in the running bodies' order, or null when the simulation
 *  does not (yet) run this character. */
function rigBodies(character: unknown, bodies: BodyInfo[]): RigBody[] | null {
  const list = (character as { bodies?: { name: string; center: [number, number, number] }[] }).bodies;
  if (!Array.isArray(list) || list.length !== bodies.length) return null;
  const center = new Map(list.map((b) => [b.name, b.center]));
  const out = bodies.map((b) => ({ name: b.name, center: center.get(b.name) }));
  return out.every((b) => b.center) ? (out as RigBody[]) : null;
}

export function useSkin(view: RefObject<CharacterView | null>, store: GraphStore | undefined, bodies: BodyInfo[], bodiesVersion: number): void {
  const character = useStore(store?.state ?? NO_DOC, (s) => s.doc.character);
  const key = skinKey(character);
  useEffect(() => {
    let live = true;
    let made: SkinRig | null = null;
    shownSkin.setState({ rig: null, glb: null, error: null });
    view.current?.setSkin(null);
    const rest = key ? rigBodies(character, bodies) : null;
    if (!key || !rest) return;
    void (async () => {
      const rec = await loadSkin(key);
      if (!rec || !live) return;
      try {
        const scene = await parseGlb(rec.glb);
        if (!live) return;
        made = new SkinRig(scene, rec.placement, rec.boneBodies, rec.bodyBind ?? [], rest);
        view.current?.setSkin(made);
        shownSkin.setState({ rig: made, file: rec.file, glb: rec.glb, mode: 'mesh', error: null });
      } catch (err) {
        if (live) shownSkin.setState({ error: `The mesh of ${rec.file} could not be shown: ${(err as Error).message}` });
      }
    })();
    return () => {
      live = false;
      if (made) view.current?.setSkin(null);
      if (shownSkin.getState().rig === made) shownSkin.setState({ rig: null, glb: null, mode: 'boxes' });
    };
    // eslint-disable-next-line react-hooks/exhaustive-deps -- the key stands for the character
  }, [key, bodiesVersion]);
}
