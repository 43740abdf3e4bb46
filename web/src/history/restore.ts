/** Restoring a version: an edit like any other (Undo brings back what was there), and its
 *  autosave becomes a new version marked as the restore, so nothing is lost. */
import { parseDoc, type GraphStore } from '../document/store';
import type { SimClient } from '../sim/SimClient';
import type { HistoryStore } from './historyStore';

export function restoreVersion(history: HistoryStore, id: number, store: GraphStore, client: SimClient): void {
  const v = history.beginRestore(id);
  if (!v) return;
  const doc = parseDoc(v.json);
  // the same graph: hot-swapped into the running character; another one opens fresh
  if (v.graph === client.getSnapshot().graphName) store.apply(() => doc);
  else {
    store.open(doc, { undoable: true });
    client.loadGraph(v.json, v.graph);
  }
}
