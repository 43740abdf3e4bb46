/**
 * Which ports the scope plots ("node.port", outputs as the core watches them), kept in
 * localStorage so a reload keeps the scope. A zustand vanilla store (React reads it with
 * `useStore(scopes.state)`).
 */
import { createStore } from 'zustand/vanilla';

const KEY = 'mnet.scope.v1';
const MAX = 8;

export interface ScopeEntry {
  /** The output plotted, "node.port". */
  ref: string;
  /** What the designer picked it as (an input shows as "node.in ← source.port"). */
  label: string;
}

export class ScopeStore {
  /** The entries, newest last. */
  readonly state;

  constructor(private storage: Storage | null = safeStorage()) {
    this.state = createStore<ScopeEntry[]>()(() => load(storage));
  }

  getEntries = (): ScopeEntry[] => this.state.getState();
  has(ref: string): boolean {
    return this.getEntries().some((e) => e.ref === ref);
  }

  /** Adds a port (the oldest goes when the scope is full); false when already there. */
  add(ref: string, label = ref): boolean {
    if (this.has(ref)) return false;
    this.set([...this.getEntries(), { ref, label }].slice(-MAX));
    return true;
  }
  remove(ref: string): void {
    this.set(this.getEntries().filter((e) => e.ref !== ref));
  }
  clear(): void {
    this.set([]);
  }

  private set(entries: ScopeEntry[]): void {
    try {
      this.storage?.setItem(KEY, JSON.stringify(entries));
    } catch {
      /* storage full or off: the scope still works for this session */
    }
    this.state.setState(entries, true);
  }
}

function load(storage: Storage | null): ScopeEntry[] {
  try {
    const v = JSON.parse(storage?.getItem(KEY) ?? '[]') as unknown;
    if (!Array.isArray(v)) return [];
    return v
      .filter((e): e is ScopeEntry => !!e && typeof e.ref === 'string' && typeof e.label === 'string')
      .slice(0, MAX);
  } catch {
    return [];
  }
}

function safeStorage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}
