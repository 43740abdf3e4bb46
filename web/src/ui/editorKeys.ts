/**
 * The editor's shortcuts (Blender / UX.md conventions). They apply only while the editor
 * canvas has the focus, so Backspace there deletes and does not reset the simulation; in
 * a text field nothing here fires. Pure, tested without a DOM.
 */
import { isTypingTarget, type KeyLike } from './keyboard';

export type EditorAction = 'delete' | 'fit' | 'palette' | 'undo' | 'redo' | 'copy' | 'paste' | 'duplicate' | 'select-all' | 'group' | 'arrange' | 'find';

export function editorActionFor(e: KeyLike & { shiftKey?: boolean }): EditorAction | null {
  if (isTypingTarget(e.target) || e.altKey) return null;
  const mod = e.ctrlKey || e.metaKey;
  const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
  if (mod) {
    if (k === 'z') return e.shiftKey ? 'redo' : 'undo';
    if (k === 'y') return 'redo';
    if (k === 'c') return 'copy';
    if (k === 'v') return 'paste';
    if (k === 'd') return 'duplicate';
    if (k === 'a') return 'select-all';
    if (k === 'g') return 'group';
    if (k === 'f') return 'find';
    return null;
  }
  if (k === 'Delete' || k === 'Backspace') return e.repeat ? null : 'delete';
  if (k === 'a' && e.shiftKey) return 'palette';
  if (k === 'l' && e.shiftKey) return 'arrange'; // L for layout
  if ((k === 'f' || k === '.') && !e.shiftKey) return 'fit';
  return null;
}
