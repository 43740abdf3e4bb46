/** Autosave of the open graph in localStorage, so a reload or a crash loses nothing. */
const KEY = 'mnet.editor.autosave.v1';

export interface Saved {
  json: string;
  /** The gallery name the graph came from (or "shared"). */
  name: string;
  at: number;
}

export function loadSaved(storage: Storage | null = safeStorage()): Saved | null {
  try {
    const raw = storage?.getItem(KEY);
    if (!raw) return null;
    const s = JSON.parse(raw) as Saved;
    return typeof s.json === 'string' && typeof s.name === 'string' ? s : null;
  } catch {
    return null;
  }
}

export function save(json: string, name: string, storage: Storage | null = safeStorage()): boolean {
  try {
    storage?.setItem(KEY, JSON.stringify({ json, name, at: Date.now() } satisfies Saved));
    return !!storage;
  } catch {
    return false; // full or disabled: the editor keeps working
  }
}

function safeStorage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}
