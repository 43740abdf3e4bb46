/** Opening a graph into the editor and the simulation: a file, or a gallery example. */
import type { EditorEnv } from '../document/context';
import { parseDoc } from '../document/store';
import type { GraphFile } from '../graphs';
import { baseName, readGraphFile } from './readGraph';

/** Opens a graph file's text: a bad file keeps what was open; a valid one runs fresh. */
export function openGraphText(env: EditorEnv, text: string, fileName: string): void {
  const r = readGraphFile(env.core, text, fileName);
  if ('error' in r) {
    env.session.notify({ kind: 'error', text: r.error });
    return;
  }
  env.store.open(r.doc, { undoable: true });
  if (r.report.ok) env.client.openGraph(r.json, baseName(fileName));
  env.session.notify({ ...r.notice, text: `${r.notice.text} Undo (Ctrl+Z) brings back the previous graph.` });
}

export async function openGraphFile(env: EditorEnv, file: File): Promise<void> {
  let text: string;
  try {
    text = await file.text();
  } catch (err) {
    env.session.notify({ kind: 'error', text: `Could not read ${file.name}: ${String(err)}. Your graph is kept.` });
    return;
  }
  openGraphText(env, text, file.name);
}

/** A gallery example: it replaces the document (undo brings back the previous one), and
 *  the simulation starts it fresh, from its own initial pose, running. */
export function openExample(env: EditorEnv, g: GraphFile): void {
  try {
    env.store.open(parseDoc(g.json), { undoable: true });
  } catch (err) {
    env.session.notify({ kind: 'error', text: `The example ${g.name} could not be opened: ${(err as Error).message}` });
    return;
  }
  env.client.openGraph(g.json, g.name);
  env.session.notify(null);
}
