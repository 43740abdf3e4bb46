/**
 * Feeds the running simulation from the document: every change is checked by the core in
 * the simulation worker and, when valid, hot-swapped there without resetting the
 * character (one compile); when invalid, the report says why and the sim keeps the last
 * good graph.
 * Also autosaves, and holds the editor's notices (a damaged share link, a shared graph
 * waiting to be opened, the archive a link brought) in a zustand vanilla store.
 */
import { createStore } from 'zustand/vanilla';
import type { ArchiveStore } from '../sampler/archiveStore';
import type { SimClient } from '../sim/SimClient';
import { save } from './autosave';
import { parseReport, type Core, type Report } from './core';
import type { SharedGraph } from './readShare';
import type { SharedArchive } from './share';
import { applyOverlay, OverlayStore, withoutEdited, type Overlay } from './overlay';
import { serializeDoc, type GraphStore } from './store';
import type { GraphDoc } from './types';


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
  pendingShare: SharedGraph | null;
  /** The sampler's values laid over the document, or null. */
  overlay: Overlay | null;
  /** What runs: the document with the overlay on top (the document itself without one). */
  shown: GraphDoc;
}

/** Whatever keeps the autosave points as versions (the history panel's store). */
export interface SaveLog {
  record(json: string, graph: string): void;
}

export class EditorSession {
  readonly state;
  private checkQueued = false;
  private swapNext = false;
  private checkSeq = 0;
  private disposed = false;
  private unsubscribe: () => void;
  /** The core's last report on what runs, before the simulation's word on it. */
  private checked: Report | null = null;

  constructor(
    private store: GraphStore,
    private core: Core,
    private client: SimClient,
    private archives: ArchiveStore,
    readonly overlays: OverlayStore = new OverlayStore(),
    private saves: SaveLog | null = null,
  ) {
    this.state = createStore<SessionState>()(() => ({
      status: 'synced',
      report: null,
      notice: null,
      pendingShare: null,
      overlay: null,
      shown: store.getDoc(),
    }));
    let before = store.getDoc();
    const offStore = store.subscribe((origin) => {
      const after = store.getDoc();
      const o = overlays.get();
      // another graph: the overlay belonged to the old one; an edit of an overlaid value wins
      if (o) overlays.set(origin === 'open' ? null : withoutEdited(o, before, after));
      before = after;
      // an opened graph is loaded by whoever opened it; edits, undo and redo are swapped in
      this.schedule(origin !== 'open');
    });
    const offOverlay = overlays.subscribe(() => this.schedule(true));
    // the simulation may refuse a graph the check accepted: that is the graph's state too
    const offSim = client.state.subscribe((now, before) => {
      if (now.refused !== before.refused && this.checked) this.publish(this.checked);
    });
    this.unsubscribe = () => {
      offStore();
      offOverlay();
      offSim();
    };
    this.check(false);
  }

  subscribe = (fn: () => void): (() => void) => this.state.subscribe(() => fn());
  getState = (): SessionState => this.state.getState();
  private set(patch: Partial<SessionState>): void {
    this.state.setState(patch);
  }

  // Changes are checked right after the event that made them (a microtask), so an edit
  // reaches the worker before the next frame is stepped; the edits of one event (a paste,
  // a group) are coalesced into one check. The browser already delivers drag moves at most
  // once a displayed frame. The last change decides whether it swaps.
  private schedule(swap: boolean): void {
    this.swapNext = swap;
    if (this.checkQueued) return;
    this.checkQueued = true;
    this.set({ status: 'pending' });
    queueMicrotask(() => {
      if (!this.checkQueued) return; // disposed meanwhile
      this.checkQueued = false;
      this.check(this.swapNext);
    });
  }

  /**
   * Has the core check what runs (the document, the overlay on top) and, with `swap`,
   * hot-swap it when valid: both in the worker, one compile (the page does not compile
   * edits). Once the core has answered, the report is shown and the document (without
   * the overlay) autosaved. Without a worker the page's core checks it.
   */
  private check(swap: boolean): void {
    const doc = this.store.getDoc();
    const overlay = this.overlays.get();
    const shown = applyOverlay(doc, overlay);
    const json = serializeDoc(shown);
    const seq = ++this.checkSeq;
    void this.client.checkGraph(json, swap).then((reply) => {
      if (seq !== this.checkSeq || this.disposed) return; // a newer check is on its way
      if (reply && 'restarted' in reply) return this.schedule(true); // ask the new worker
      const report = reply ? parseReport(reply.report) : this.core.validate(json);
      // saved once the core has checked it (an invalid edit is work too: it is kept)
      const saved = shown === doc ? json : serializeDoc(doc);
      const graph = this.client.getSnapshot().graphName;
      save(saved, graph);
      this.saves?.record(saved, graph);
      this.checked = report;
      this.set({ overlay, shown });
      this.publish(report);
    });
  }

  /** Shows the core's report; a graph it accepts that the simulation refused to run is
   *  shown as refused (the sim keeps the last good graph, as for an invalid one). */
  private publish(checked: Report): void {
    const refused = this.client.getSnapshot().refused;
    const report: Report =
      checked.ok && refused ? { ...checked, ok: false, errors: [{ message: `the simulation refused this graph: ${refused}` }] } : checked;
    this.set({ report, status: report.ok ? 'synced' : 'invalid' });
  }

  /** The overlay's values become the document's: one undoable edit. */
  commitOverlay(): void {
    const o = this.overlays.get();
    if (!o) return;
    this.store.apply((d) => applyOverlay(d, o));
    this.overlays.set(null);
  }

  /** The document runs as it is again. */
  dropOverlay(): void {
    this.overlays.set(null);
  }

  notify(notice: Notice | null): void {
    this.set({ notice });
  }

  offerShare(share: SharedGraph): void {
    this.set({ pendingShare: share });
  }

  /** Opens the offered shared graph (the replaced one stays reachable with undo), and its archive. */
  acceptShare(): void {
    const p = this.getState().pendingShare;
    if (!p) return;
    this.set({ pendingShare: null });
    this.store.open(p.doc, { undoable: true });
    this.client.loadGraph(p.json, 'shared');
    // a link without an archive: an older link's archive must not stay with this graph
    if (!p.archive) this.archives.keepOnly(null);
    this.takeArchive(p.archive, 'shared', p.json, 'Opened the shared graph. Undo (Ctrl+Z) brings back yours.');
  }

  /**
   * A link's archive, for graph `graph` (text `json`) just opened: into the sampler when
   * the core says it fits that graph. The notice says what opened (`opened`) and how the
   * archive went; a bad archive never stops the graph.
   */
  takeArchive(archive: SharedArchive, graph: string, json: string, opened: string): void {
    const say = (kind: Notice['kind'], more: string) => this.set({ notice: { kind, text: `${opened} ${more}`.trim() } });
    if (!archive) {
      if (opened) say('info', '');
      return;
    }
    const notLoaded = 'The sampler archive in the link was not loaded:';
    if ('error' in archive) return say('error', `${notLoaded} ${archive.error}.`);
    const problem = this.core.checkArchive(json, archive.text);
    if (problem) return say('error', `${notLoaded} it does not fit this graph (${problem}).`);
    try {
      this.archives.load(graph, archive.text);
    } catch (err) {
      return say('error', `${notLoaded} it is not JSON (${(err as Error).message}).`);
    }
    say('info', 'The sampler has the archive from the link: its sliders drive the character.');
  }

  declineShare(): void {
    this.set({ pendingShare: null, notice: { kind: 'info', text: 'Kept your graph; the shared one was not opened.' } });
  }

  dispose(): void {
    this.disposed = true;
    this.checkQueued = false;
    this.unsubscribe();
  }
}
