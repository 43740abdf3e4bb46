/**
 * The glTF files behind embedded characters, kept in this browser's IndexedDB (a share
 * link cannot carry a mesh, so it shows boxes). Keyed by the embedded character's name and
 * a hash of its text: an edited character (another hash) no longer matches the mesh it was
 * placed for. A copy in memory serves this page even where IndexedDB is unavailable.
 */
import type { BodyBind, Placement } from '../../characterFrom/fromCore';

export interface SkinRecord {
  /** The file's name, for messages. */
  file: string;
  glb: ArrayBuffer;
  placement: Placement;
  boneBodies: { bone: string; body: string }[];
  /** The core's `body_bind` (absent in a record kept before it existed: the rig refuses it). */
  bodyBind?: BodyBind[];
}

const DB = 'mnet-skins';
const STORE = 'skins';
const memory = new Map<string, SkinRecord>();

/** FNV-1a, 32 bits: a short, stable name for a text. */
export function textHash(text: string): string {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return (h >>> 0).toString(16).padStart(8, '0');
}

/** The key of an embedded character (the document's `character` object). */
export function skinKey(character: unknown): string | null {
  if (!character || typeof character !== 'object') return null;
  const name = (character as { name?: unknown }).name;
  return `${typeof name === 'string' ? name : ''}#${textHash(JSON.stringify(character))}`;
}

function open(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    if (typeof indexedDB === 'undefined') return reject(new Error('no IndexedDB'));
    const req = indexedDB.open(DB, 1);
    req.onupgradeneeded = () => req.result.createObjectStore(STORE);
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error ?? new Error('IndexedDB did not open'));
  });
}

function request<T>(mode: IDBTransactionMode, run: (s: IDBObjectStore) => IDBRequest<T>): Promise<T> {
  return open().then(
    (db) =>
      new Promise<T>((resolve, reject) => {
        const tx = db.transaction(STORE, mode);
        const req = run(tx.objectStore(STORE));
        tx.oncomplete = () => {
          db.close();
          resolve(req.result);
        };
        tx.onerror = tx.onabort = () => {
          db.close();
          reject(tx.error ?? new Error('IndexedDB transaction failed'));
        };
      }),
  );
}

/** Keeps the skin; resolves once it is stored (or, without IndexedDB, in memory only). */
export async function saveSkin(key: string, skin: SkinRecord): Promise<void> {
  memory.set(key, skin);
  await request('readwrite', (s) => s.put(skin, key)).catch(() => undefined);
}

export async function loadSkin(key: string): Promise<SkinRecord | null> {
  const here = memory.get(key);
  if (here) return here;
  const stored = await request<SkinRecord | undefined>('readonly', (s) => s.get(key) as IDBRequest<SkinRecord | undefined>).catch(() => undefined);
  if (stored) memory.set(key, stored);
  return stored ?? null;
}
