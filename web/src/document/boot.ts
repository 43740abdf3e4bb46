/**
 * Which graph the app opens: a shared link (#g=...), else the autosave, else the default
 * gallery graph. A shared link never silently replaces local work: when there is some,
 * the local graph opens and the shared one waits for the designer's answer.
 */
import { DEFAULT_GRAPH, findGraph } from '../graphs';
import { loadSaved } from './autosave';
import type { ShareRead, SharedGraph } from './readShare';
import type { SharedArchive } from './share';
import { parseDoc } from './store';
import type { Notice } from './session';

export interface Boot {
  json: string;
  name: string;
  notice: Notice | null;
  /** A shared graph waiting for the designer's answer (there is local work). */
  share: SharedGraph | null;
  /** The archive of the link whose graph opens now (loaded once the core is there). */
  archive: SharedArchive;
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

/**
 * What opens at start. `shared`: the share link of the page, already read and checked
 * (readShare.ts, in a worker: checkShare.ts), or null when the page has none.
 */
export function boot(shared: ShareRead | null): Boot {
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
  const none = { notice: null, share: null, archive: null };
  if (!shared) return { json, name, ...none };
  if ('error' in shared) return { json, name, ...none, notice: { kind: 'error', text: shared.error } };
  // the same graph is already open: only the archive (if any) is new
  if (same(shared.json, json)) return { json, name, ...none, archive: shared.archive };
  if (saved && isLocalWork(json, name)) return { json, name, ...none, share: shared };
  return { json: shared.json, name: 'shared', notice: { kind: 'info', text: 'Opened the shared graph.' }, share: null, archive: shared.archive };
}
