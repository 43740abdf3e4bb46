/**
 * Which graph the app opens: a shared link (#g=...), else the autosave, else the default
 * gallery graph. A shared link never silently replaces local work: when there is some,
 * the local graph opens and the shared one waits for the designer's answer.
 */
import { DEFAULT_GRAPH, findGraph } from '../graphs';
import { loadSaved } from './autosave';
import { decodeShare, isShareHash } from './share';
import { parseDoc } from './store';
import type { GraphDoc } from './types';
import type { Notice } from './session';

export interface Boot {
  json: string;
  name: string;
  notice: Notice | null;
  share: { doc: GraphDoc; json: string } | null;
}

const same = (a: string, b: string): boolean => {
  try {
    return JSON.stringify(JSON.parse(a)) === JSON.stringify(JSON.parse(b));
  } catch {
    return false;
  }
};

/** True when `json` differs from the gallery graph it came from: there is work to lose. */
export function isLocalWork(json: string, name: string): boolean {
  const g = findGraph(name);
  return !g || !same(g.json, json);
}

/** Reads a share hash: the graph, or the message to show. */
export function readShare(hash: string): { doc: GraphDoc; json: string } | { error: string } {
  try {
    const json = decodeShare(hash);
    return { doc: parseDoc(json), json };
  } catch (err) {
    return { error: `This share link could not be opened: ${(err as Error).message}. Your current graph is kept.` };
  }
}

export function boot(hash: string): Boot {
  const fallback = findGraph(DEFAULT_GRAPH);
  let json = fallback?.json ?? '';
  let name = DEFAULT_GRAPH;
  const saved = loadSaved();
  if (saved) {
    try {
      parseDoc(saved.json);
      json = saved.json;
      name = saved.name;
    } catch {
      /* a broken autosave is ignored */
    }
  }
  if (!isShareHash(hash)) return { json, name, notice: null, share: null };
  const shared = readShare(hash);
  if ('error' in shared) return { json, name, notice: { kind: 'error', text: shared.error }, share: null };
  if (same(shared.json, json)) return { json, name, notice: null, share: null };
  if (saved && isLocalWork(json, name)) return { json, name, notice: null, share: shared };
  return { json: shared.json, name: 'shared', notice: { kind: 'info', text: 'Opened the shared graph.' }, share: null };
}
