/** The editor's Arrange: the layout of arrange.ts with the boxes React Flow measured. */
import { useReactFlow, type Edge } from '@xyflow/react';
import { useCallback } from 'react';
import { useEditor } from '../document/context';
import type { GraphDoc } from '../document/types';
import { arrangeLayout, withLayout } from './arrange';
import type { FlowNode } from './flowModel';

/** A file whose nodes have no positions at all (written by hand or by another tool). */
export const unplaced = (doc: GraphDoc): boolean => doc.nodes.length > 0 && doc.nodes.every((n) => !n.position);

/**
 * Arrange the document. `'edit'`: one undo step (the toolbar button, Shift+L); `'open'`:
 * part of opening a file without positions, so Undo goes straight back to the graph that
 * was open before. An edit made while the layout ran wins: nothing is moved then.
 */
export function useArrange(): (how?: 'edit' | 'open') => Promise<void> {
  const { store, core, session } = useEditor();
  const rf = useReactFlow<FlowNode, Edge>();
  return useCallback(
    async (how: 'edit' | 'open' = 'edit') => {
      const doc = store.getDoc();
      if (!doc.nodes.length) return;
      const drawn = new Map(rf.getNodes().map((n) => [n.id, n.measured]));
      let layout;
      try {
        layout = await arrangeLayout(core.catalog, doc, (id) => {
          const m = drawn.get(id);
          return m?.width && m.height ? { width: m.width, height: m.height } : undefined;
        });
      } catch (err) {
        session.notify({ kind: 'error', text: `Arrange failed: ${(err as Error).message}. The graph is as it was.` });
        return;
      }
      if (store.getDoc() !== doc) return;
      const laid = withLayout(doc, layout);
      if (how === 'open') store.amendOpen(laid);
      else {
        // nodes, framed notes and the removal of reroute points: one undo step
        if (JSON.stringify(laid) !== JSON.stringify(doc)) store.apply(() => laid);
        requestAnimationFrame(() => void rf.fitView({ padding: 0.1, duration: 200 }));
      }
    },
    [store, core, session, rf],
  );
}
