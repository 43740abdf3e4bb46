/**
 * Reading a share link, which is hostile input: the codec unpacks it within its limits
 * (share.ts), then the core reads the graph (older formats migrated) and validates it.
 * Only a graph the core accepts comes back; nothing else reaches the editor, the
 * simulation or the autosave. Runs in a worker in the page (shareCheck.worker.ts) so a
 * pathological graph cannot block the page; here it takes the core as an argument.
 */
import type { Core } from './core';
import { decodeShareLink, type SharedArchive } from './share';
import { parseDoc } from './store';
import type { GraphDoc } from './types';

/** What a share link holds, checked: the graph (read and valid) and its archive part (text). */
export interface SharedGraph {
  doc: GraphDoc;
  /** The graph as the core wrote it (current format). */
  json: string;
  archive: SharedArchive;
}

export type ShareRead = SharedGraph | { error: string };

const refused = (why: string): { error: string } => ({
  error: `This share link could not be opened: ${why}. Your current graph is kept.`,
});

export function readShare(core: Core, hash: string): ShareRead {
  let text: string;
  let archive: SharedArchive;
  try {
    ({ json: text, archive } = decodeShareLink(hash));
  } catch (err) {
    return refused((err as Error).message);
  }
  const read = core.readGraph(text);
  if ('error' in read) return refused(`the core cannot read its graph (${read.error})`);
  let doc: GraphDoc;
  try {
    doc = parseDoc(read.json);
  } catch (err) {
    return refused(`its graph is ${(err as Error).message}`);
  }
  const report = core.validate(read.json);
  if (!report.ok) {
    const first = report.errors[0];
    const where = first?.place ?? first?.node;
    const more = report.errors.length > 1 ? ` and ${report.errors.length - 1} more` : '';
    return refused(`the core refuses its graph (${where ? `${where}: ` : ''}${first?.message ?? 'invalid'}${more})`);
  }
  return { doc, json: read.json, archive };
}
