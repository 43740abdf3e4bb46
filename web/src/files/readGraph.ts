/**
 * Opening a graph file: the core reads it (older formats migrated, newer ones refused with
 * its message); the editor opens whatever the core can read, unknown node types included
 * (they show as placeholders), and says what it found. Nothing here knows a node type.
 */
import type { Core, Report } from '../document/core';
import { parseDoc } from '../document/store';
import type { GraphDoc } from '../document/types';

export interface Opened {
  doc: GraphDoc;
  /** The file in the current format, as the core wrote it. */
  json: string;
  report: Report;
  /** What to tell the designer. */
  notice: { kind: 'info' | 'error'; text: string };
}

/** The file's name without folders and `.json`. */
export function baseName(fileName: string): string {
  return fileName.replace(/^.*[\\/]/, '').replace(/\.json$/i, '') || 'graph';
}

export function readGraphFile(core: Core, text: string, fileName: string): Opened | { error: string } {
  const read = core.readGraph(text);
  if ('error' in read) return { error: `Could not open ${fileName}: ${read.error}. Your graph is kept.` };
  let doc: GraphDoc;
  try {
    doc = parseDoc(read.json);
  } catch (err) {
    return { error: `Could not open ${fileName}: ${(err as Error).message}. Your graph is kept.` };
  }
  const report = core.validate(read.json);
  if (report.ok) return { doc, json: read.json, report, notice: { kind: 'info', text: `Opened ${fileName}.` } };
  const unknown = report.errors.filter((e) => /unknown node type/.test(e.message));
  const others = report.errors.length - unknown.length;
  const parts: string[] = [];
  if (unknown.length) {
    const named = unknown.map((e) => `"${e.node ?? '?'}" (${e.message.match(/unknown node type "([^"]*)"/)?.[1] ?? '?'})`);
    parts.push(`${unknown.length === 1 ? 'node' : 'nodes'} ${named.join(', ')} of a type this build does not know ${unknown.length === 1 ? 'shows as a placeholder' : 'show as placeholders'}`);
  }
  if (others) parts.push(`${others} other problem${others === 1 ? '' : 's'} (see the badges)`);
  return {
    doc,
    json: read.json,
    report,
    notice: { kind: 'error', text: `Opened ${fileName}: ${parts.join('; ')}. The simulation keeps running the previous graph until this one is valid.` },
  };
}
