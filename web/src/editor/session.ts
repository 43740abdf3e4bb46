/**
 * Feeds the running simulation from the document: every change (debounced) is validated
 * by the core and, when valid, hot-swapped into the worker without resetting the
 * character; when invalid, the report says why and the sim keeps the last good graph.
 * Also autosaves, and holds the editor's notices (a damaged share link, a shared graph
 * waiting to be opened). Framework-free.
 */
import type { SimClient } from '../sim/SimClient';
import { save } from './autosave';
import type { Core, Report } from './core';
import { serializeDoc, type GraphStore } from './store';
import type { GraphDoc } from './types';

export const SWAP_DEBOUNCE_MS = 150;

export type SyncStatus = 'synced' | 'pending' | 'invalid';

export interface Notice {
  kind: 'error' | 'info';
  text: string;
}

export interface SessionState {
  status: SyncStatus;
  report: Report | null;
  notice: Notice | null;
  /** A shared graph that would replace local work: waiting for the designer's answer. */
  pendingShare: { doc: GraphDoc; json: string } | null;
}

type Listener = () => void;

export class EditorSession {
  private state: SessionState = { status: 'synced', report: null, notice: null, pendingShare: null };
  private listeners = new Set<Listener>();
  private timer: ReturnType<typeof setTimeout> | null = null;
  private unsubscribe: () => void;

  constructor(
    private store: GraphStore,
    private core: Core,
    private client: SimClient,
  ) {
    this.unsubscribe = store.subscribe((origin) => {
      // an opened graph is loaded by whoever opened it; edits, undo and redo are swapped in
      this.schedule(origin !== 'open');
    });
    this.check(false);
  }

  subscribe = (fn: Listener): (() => void) => {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  };
  getState = (): SessionState => this.state;
  private set(patch: Partial<SessionState>): void {
    this.state = { ...this.state, ...patch };
    this.listeners.forEach((l) => l());
  }

  private schedule(swap: boolean): void {
    if (this.timer) clearTimeout(this.timer);
    this.set({ status: 'pending' });
    this.timer = setTimeout(() => {
      this.timer = null;
      this.check(swap);
    }, SWAP_DEBOUNCE_MS);
  }

  /** Validates the current document now; swaps it into the sim when valid. */
  private check(swap: boolean): void {
    const json = serializeDoc(this.store.getDoc());
    save(json, this.client.getSnapshot().graphName);
    const report = this.core.validate(json);
    if (report.ok && swap) this.client.swapGraph(json);
    this.set({ report, status: report.ok ? 'synced' : 'invalid' });
  }

  notify(notice: Notice | null): void {
    this.set({ notice });
  }

  offerShare(doc: GraphDoc, json: string): void {
    this.set({ pendingShare: { doc, json } });
  }

  /** Opens the offered shared graph (the replaced one stays reachable with undo). */
  acceptShare(): void {
    const p = this.state.pendingShare;
    if (!p) return;
    this.set({ pendingShare: null, notice: { kind: 'info', text: 'Opened the shared graph. Undo (Ctrl+Z) brings back yours.' } });
    this.store.open(p.doc, { undoable: true });
    this.client.loadGraph(p.json, 'shared');
  }

  declineShare(): void {
    this.set({ pendingShare: null, notice: { kind: 'info', text: 'Kept your graph; the shared one was not opened.' } });
  }

  dispose(): void {
    if (this.timer) clearTimeout(this.timer);
    this.unsubscribe();
    this.listeners.clear();
  }
}
