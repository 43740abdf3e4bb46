/** A dropped or opened skeleton file: read (within the size limit) and handed to the
 *  "New character from" dialog. */
import type { EditorEnv } from '../document/context';
import { skeletonKind } from './fromCore';
import { pendingSkeleton, SKELETON_FILE_LIMIT } from './pending';

/** True when the file is a skeleton (by its extension) and was taken. */
export async function openSkeletonFile(env: EditorEnv, file: File): Promise<boolean> {
  const kind = skeletonKind(file.name);
  if (!kind) return false;
  if (file.size > SKELETON_FILE_LIMIT) {
    env.session.notify({ kind: 'error', text: `${file.name} is ${(file.size / 2 ** 20).toFixed(1)} MiB, over the ${SKELETON_FILE_LIMIT >> 20} MiB a skeleton file may be. Your graph is kept.` });
    return true;
  }
  const bytes = new Uint8Array(await file.arrayBuffer());
  pendingSkeleton.setState({ file: { name: file.name, kind, bytes } });
  return true;
}
