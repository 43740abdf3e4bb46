/** Opening a graph into the editor and the simulation: a file, or a gallery example. */
import { checkGraphFile, type FileRead } from '../document/checkShare';
import type { EditorEnv } from '../document/context';
import { parseDoc } from '../document/store';
import type { GraphFile } from '../graphs';
import { baseName } from './readGraph';
import { openSkeletonFile } from '../characterFrom/openSkeleton';

/** Opens a graph file read and checked by the core (see checkGraphFile): a bad file keeps
 *  what was open; a valid one runs fresh. */
export function openRead(env: EditorEnv, r: FileRead, fileName: string): void {
  if ('error' in r) {
    env.session.notify({ kind: 'error', text: r.error });
    return;
  }
  env.store.open(r.doc, { undoable: true });
  if (r.report.ok) env.client.openGraph(r.json, baseName(fileName));
  env.session.notify({ ...r.notice, text: `${r.notice.text} Undo (Ctrl+Z) brings back the previous graph.` });
}

/** Open… and a dropped file: read and checked off the UI thread, within the size limit. */
export async function openGraphFile(env: EditorEnv, file: File): Promise<void> {
  env.session.notify({ kind: 'info', text: `Opening ${file.name}…` });
  openRead(env, await checkGraphFile(file), file.name);
}

/** Open… and a drop: a skeleton (.bvh, .glb, .gltf) opens the "New character from"
 *  dialog, anything else is read as a graph. */
export async function openAnyFile(env: EditorEnv, file: File): Promise<void> {
  if (!(await openSkeletonFile(env, file))) await openGraphFile(env, file);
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
