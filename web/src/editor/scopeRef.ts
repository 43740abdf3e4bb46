/** Which output the scope plots for a socket: an output itself, an input the output that
 *  feeds it (the value it reads), or nothing for an unconnected input. Pure. */
import type { GraphDoc } from '../document/types';

export interface ScopeTarget {
  ref: string;
  label: string;
}

export function scopeTarget(doc: GraphDoc, ref: string, side: 'source' | 'target'): ScopeTarget | { error: string } {
  if (side === 'source') return { ref, label: ref };
  const feeds = doc.edges.filter((e) => e.to === ref);
  if (!feeds.length) return { error: `${ref} is not connected: it reads its default value` };
  if (feeds.length > 1) return { error: `${ref} takes ${feeds.length} wires: scope one of them at its source` };
  return { ref: feeds[0].from, label: `${ref} ← ${feeds[0].from}` };
}
