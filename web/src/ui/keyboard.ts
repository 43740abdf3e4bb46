/**
 * Global shortcuts of the simulation view (Blender / Ragdoll conventions). Pure so it is
 * tested without a DOM: it sees only the key and what kind of element has focus.
 */
export type Shortcut = 'toggle-play' | 'reset' | 'step';

export interface KeyLike {
  key: string;
  ctrlKey?: boolean;
  metaKey?: boolean;
  altKey?: boolean;
  repeat?: boolean;
  target?: unknown;
}

interface ElementLike {
  tagName?: string;
  type?: string;
  isContentEditable?: boolean;
}

const NON_TEXT_INPUTS = new Set(['button', 'checkbox', 'radio', 'range', 'color', 'submit', 'reset', 'file', 'image']);

/** True when keys typed now belong to a text field, a select or an editable element. */
export function isTypingTarget(target: unknown): boolean {
  const el = target as ElementLike | null;
  if (!el || typeof el !== 'object') return false;
  if (el.isContentEditable) return true;
  const tag = (el.tagName ?? '').toUpperCase();
  if (tag === 'TEXTAREA' || tag === 'SELECT') return true;
  if (tag === 'INPUT') return !NON_TEXT_INPUTS.has((el.type ?? 'text').toLowerCase());
  return false;
}

/** A focused button or checkbox already reacts to Space itself; don't double it. */
function spaceIsNative(target: unknown): boolean {
  const el = target as ElementLike | null;
  const tag = (el?.tagName ?? '').toUpperCase();
  return tag === 'BUTTON' || tag === 'INPUT' || tag === 'SUMMARY' || tag === 'A';
}

export function shortcutFor(e: KeyLike): Shortcut | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  if (isTypingTarget(e.target)) return null;
  switch (e.key) {
    case ' ':
    case 'Spacebar':
      return e.repeat || spaceIsNative(e.target) ? null : 'toggle-play';
    case 'Backspace':
      return e.repeat ? null : 'reset';
    case 'ArrowRight':
    case '.':
      return 'step';
    default:
      return null;
  }
}
