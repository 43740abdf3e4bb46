/**
 * The editor's shortcuts (Blender / UX.md conventions). They apply only while the editor
 * canvas has the focus, so Backspace there deletes and does not reset the simulation; in
 * a text field nothing here fires. Pure, tested without a DOM.
 */
import { isTypingTarget, type KeyLike } from './keyboard';

export type EditorAction =
  | 'delete' | 'fit' | 'palette' | 'undo' | 'redo' | 'copy' | 'paste' | 'duplicate' | 'select-all' | 'group' | 'arrange' | 'find'
  | 'frame' | 'unframe' | 'collapse';

export function editorActionFor(e: KeyLike & { shiftKey?: boolean; code?: string }): EditorAction | null {
  if (isTypingTarget(e.target)) return null;
  const mod = e.ctrlKey || e.metaKey;
  const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
  // Alt+P: out of the frame (Blender's Detach); Alt changes the key on a Mac, the code stays
  if (e.altKey) return !mod && (k === 'p' || e.code === 'KeyP') ? 'unframe' : null;
  if (mod) {
    if (k === 'z') return e.shiftKey ? 'redo' : 'undo';
    if (k === 'y') return 'redo';
    if (k === 'c') return 'copy';
    if (k === 'v') return 'paste';
    if (k === 'd') return 'duplicate';
    if (k === 'a') return 'select-all';
    if (k === 'g') return 'group';
    if (k === 'j') return 'frame'; // Blender: Join in New Frame
    if (k === 'f') return 'find';
    return null;
  }
  if (k === 'Delete' || k === 'Backspace') return e.repeat ? null : 'delete';
  if (k === 'a' && e.shiftKey) return 'palette';
  if (k === 'l' && e.shiftKey) return 'arrange'; // L for layout
  if (k === 'h' && !e.shiftKey) return 'collapse'; // Blender: H hides (collapses) a node
  if ((k === 'f' || k === '.') && !e.shiftKey) return 'fit';
  return null;
}
