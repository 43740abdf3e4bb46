/**
 * Where the versions are kept: IndexedDB in the browser (the graph texts are too many for
 * localStorage's few megabytes), in memory where there is none. Failures are reported to
 * the caller, who keeps the versions in memory and says so.
 */
import type { Version } from './versions';

export interface VersionStorage {
  load(): Promise<Version[]>;
  put(versions: Version[]): Promise<void>;
  remove(ids: number[]): Promise<void>;
}

export class MemoryStorage implements VersionStorage {
  readonly kept = new Map<number, Version>();
  async load(): Promise<Version[]> {
    return [...this.kept.values()].sort((a, b) => a.id - b.id);
  }
  async put(versions: Version[]): Promise<void> {
    for (const v of versions) this.kept.set(v.id, v);
  }
  async remove(ids: number[]): Promise<void> {
    for (const id of ids) this.kept.delete(id);
  }
}

const DB = 'mnet-history';
const STORE = 'versions';

function request<T>(r: IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error ?? new Error('IndexedDB request failed'));
  });
}

export class IdbStorage implements VersionStorage {
  private db: Promise<IDBDatabase> | null = null;

  private open(): Promise<IDBDatabase> {
    this.db ??= new Promise((resolve, reject) => {
      const r = indexedDB.open(DB, 1);
      r.onupgradeneeded = () => r.result.createObjectStore(STORE, { keyPath: 'id' });
      r.onsuccess = () => resolve(r.result);
      r.onerror = () => reject(r.error ?? new Error('IndexedDB could not be opened'));
    });
    return this.db;
  }

  private async tx(mode: IDBTransactionMode, work: (s: IDBObjectStore) => void): Promise<void> {
    const db = await this.open();
    await new Promise<void>((resolve, reject) => {
      const t = db.transaction(STORE, mode);
      work(t.objectStore(STORE));
      t.oncomplete = () => resolve();
      t.onerror = () => reject(t.error ?? new Error('IndexedDB write failed'));
      t.onabort = () => reject(t.error ?? new Error('IndexedDB write aborted (full?)'));
    });
  }

  async load(): Promise<Version[]> {
    const db = await this.open();
    const all = await request(db.transaction(STORE).objectStore(STORE).getAll() as IDBRequest<Version[]>);
    return all.sort((a, b) => a.id - b.id);
  }

  put(versions: Version[]): Promise<void> {
    return this.tx('readwrite', (s) => versions.forEach((v) => s.put(v)));
  }

  remove(ids: number[]): Promise<void> {
    return this.tx('readwrite', (s) => ids.forEach((id) => s.delete(id)));
  }
}

export function defaultStorage(): VersionStorage {
  return typeof indexedDB === 'undefined' ? new MemoryStorage() : new IdbStorage();
}
