/**
 * A document in an older format (an autosave from an earlier build): read again through
 * the core, whose migrations (sim-core/src/graph/migrate.rs) know the versions, before the
 * editor draws it, so frames and notes are read from the current format only. Part of
 * opening it, not an undo step. A document the core cannot read is left as it is: the
 * session's check reports why.
 */
import type { Core } from './core';
import { parseDoc, type GraphStore } from './store';

export function upgradeOpenDoc(store: GraphStore, core: Core): void {
  if (store.getDoc().format === core.catalog.format) return;
  const read = core.readGraph(store.serialize());
  if ('error' in read) return;
  try {
    store.amendOpen(parseDoc(read.json));
  } catch {
    /* kept as it was */
  }
}
