/** The node-graph editor panel: a header (sync state, undo/redo, share), the canvas and
 *  the inspector. It waits for the core's catalog; it never knows a node type itself. */
import { ReactFlowProvider } from '@xyflow/react';
import '@xyflow/react/dist/style.css';
import { useCallback, useEffect, useState } from 'react';
import type { ArchiveStore } from '../sampler/archiveStore';
import type { ScopeStore } from '../scope/ScopeStore';
import type { SimClient } from '../sim/SimClient';
import { isLocalWork, type Boot } from '../document/boot';
import { checkShare } from '../document/checkShare';
import { EditorContext, useEditor, type EditorEnv } from '../document/context';
import { loadCore, problemsByNode } from '../document/core';
import { upgradeOpenDoc } from '../document/upgrade';
import './editor.css';
import { GraphCanvas } from './GraphCanvas';
import { useDoc, useOverlay, useSession, useShownDoc } from '../document/hooks';
import { Inspector } from './Inspector';
import { CurvePanel } from '../curves/CurvePanel';
import { curveSpec } from '../curves/curveKind';
import { PORT_COLORS } from './ports';
import type { OverlayStore } from '../document/overlay';
import { EditorSession } from '../document/session';
import { isShareHash } from '../document/share';
import { ShareButton } from './ShareButton';
import { UseInGameButton } from './UseInGameButton';
import { NewMenu } from './NewMenu';
import { useArrange } from './useArrange';
import { FileButtons } from '../files/FileButtons';
import { FileDrop } from '../files/FileDrop';
import { CharacterFromDialog } from '../characterFrom/CharacterFromDialog';
import { TrackPanel } from '../track/TrackPanel';
import { Gallery } from '../files/Gallery';
import '../files/files.css';
import type { GraphStore } from '../document/store';
import { DiffView } from '../history/DiffView';
import type { HistoryStore } from '../history/historyStore';
import { useStore } from 'zustand';
import { createWorldPanel, type WorldPanelStore } from '../worldEdit/panelState';
import { WorldPanel } from '../worldEdit/WorldPanel';
import { CharacterPanel } from '../characterEdit/CharacterPanel';
import { createCharacterPanel, type CharacterPanelStore } from '../characterEdit/panelState';

function Header() {
  const { store, session, client } = useEditor();
  const doc = useDoc(store);
  const s = useSession(session);
  const arrange = useArrange();
  const general = problemsByNode(s.report).general;
  const errors = s.report?.errors.length ?? 0;
  const label = s.status === 'pending' ? 'Applying…' : s.status === 'invalid' ? `${errors} error${errors === 1 ? '' : 's'} — sim keeps the last good graph` : 'Live';
  return (
    <header className="editor-head">
      <span className="editor-title">Graph</span>
      <span className="editor-name">{doc.name ?? client.getSnapshot().graphName}</span>
      <span className={`sync-chip ${s.status}`} data-sync={s.status} role="status" aria-label="Graph status"
        title={[...general, ...(s.report?.errors ?? [])].map((p) => p.message).join('\n')}>
        <span className="dot" />
        {label}
      </span>
      <span className="spacer" />
      <span className="port-legend" aria-label="Socket types">
        {(['scalar', 'bool', 'vec3'] as const).map((t) => (
          <span key={t}><i className={`port-chip port-${t}`} style={{ background: PORT_COLORS[t] }} />{t === 'bool' ? 'bool/step' : t}</span>
        ))}
      </span>
      <NewMenu />
      <FileButtons />
      <Gallery />
      <button type="button" className="ed-btn" disabled={!doc.nodes.length} onClick={() => void arrange()}
        title="Arrange the nodes in columns, wires left to right, outputs last (Shift+L in the canvas; one undo step)">Arrange</button>
      <button type="button" className="ed-btn" disabled={!store.canUndo} onClick={() => store.undo()} title="Undo (Ctrl+Z)">Undo</button>
      <button type="button" className="ed-btn" disabled={!store.canRedo} onClick={() => store.redo()} title="Redo (Ctrl+Shift+Z)">Redo</button>
      <ShareButton />
      <UseInGameButton />
    </header>
  );
}

/** The sampler overlay, said out loud: what runs is not quite the document. */
function OverlayBanner() {
  const { session } = useEditor();
  const overlay = useOverlay(session.overlays);
  if (!overlay) return null;
  const n = overlay.values.length;
  const nodes = new Set(overlay.values.map((v) => v.node)).size;
  return (
    <div className="editor-notice overlay" role="status" aria-label="Sampler overlay" data-overlay-values={n}>
      <span>
        <strong>Sampler overlay: {n} value{n === 1 ? '' : 's'}</strong> on {nodes} node{nodes === 1 ? '' : 's'} run on top of the graph (the sliders' controller).
      </span>
      <button type="button" className="ed-btn primary" onClick={() => session.commitOverlay()}>Commit into the graph</button>
      <button type="button" className="ed-btn" onClick={() => session.dropOverlay()}>Drop</button>
    </div>
  );
}

function Notices() {
  const { session } = useEditor();
  const s = useSession(session);
  return (
    <>
      <OverlayBanner />
      {s.pendingShare && (
        <div className="editor-notice ask" role="alertdialog" aria-label="Open shared graph">
          <span>
            This link holds a shared graph{s.pendingShare.doc.name ? ` "${s.pendingShare.doc.name}"` : ''}. Open it instead of your current graph?
          </span>
          <button type="button" className="ed-btn primary" onClick={() => session.acceptShare()}>Open shared graph</button>
          <button type="button" className="ed-btn" onClick={() => session.declineShare()}>Keep mine</button>
        </div>
      )}
      {s.notice && (
        <div className={`editor-notice ${s.notice.kind}`} role={s.notice.kind === 'error' ? 'alert' : 'status'} data-notice={s.notice.kind}>
          <span>{s.notice.text}</span>
          <button type="button" className="mini-btn" aria-label="Dismiss" onClick={() => session.notify(null)}>×</button>
        </div>
      )}
    </>
  );
}

/** Opening a share link in a tab that is already open: the same rules as at start, and
 *  the same check (in a worker) before anything of it reaches the document. */
function useHashShares(env: EditorEnv) {
  useEffect(() => {
    let live = true;
    const onHash = () => {
      if (!isShareHash(location.hash)) return;
      const hash = location.hash;
      history.replaceState(null, '', location.pathname + location.search);
      env.session.notify({ kind: 'info', text: 'Checking the shared link…' });
      void checkShare(hash).then((r) => {
        if (!live) return;
        if ('error' in r) env.session.notify({ kind: 'error', text: r.error });
        else if (isLocalWork(env.store.serialize(), env.client.getSnapshot().graphName)) {
          env.session.notify(null);
          env.session.offerShare(r);
        } else {
          env.session.offerShare(r);
          env.session.acceptShare();
        }
      });
    };
    window.addEventListener('hashchange', onHash);
    onHash(); // a link opened while the catalog was loading
    return () => {
      live = false;
      window.removeEventListener('hashchange', onHash);
    };
  }, [env]);
}

/** The curve editor for the one selected trajectory node (closed with × until another is picked). */
function useCurveNode(selected: string[]) {
  const { store, core, session } = useEditor();
  const doc = useShownDoc(store, session.overlays);
  const [closedFor, setClosedFor] = useState<string | null>(null);
  const node = selected.length === 1 ? doc.nodes.find((n) => n.id === selected[0]) : undefined;
  const spec = curveSpec(core.catalog, node);
  const open = !!node && !!spec && closedFor !== node.id;
  return { node, spec, open, close: () => setClosedFor(node?.id ?? null) };
}

interface Panels {
  worldPanel: WorldPanelStore;
  characterPanel: CharacterPanelStore;
}

function EditorBody({ selected, onSelection, worldPanel, characterPanel }: { selected: string[]; onSelection: (ids: string[]) => void } & Panels) {
  const curve = useCurveNode(selected);
  const worldOpen = useStore(worldPanel, (s) => s.open);
  const characterOpen = useStore(characterPanel, (s) => s.open) && !worldOpen;
  return (
    <div className={`editor-body${curve.open ? ' with-curve' : ''}${characterOpen ? ' with-character' : ''}`}>
      <GraphCanvas onSelection={onSelection} />
      {curve.open && <CurvePanel node={curve.node!} spec={curve.spec!} onClose={curve.close} />}
      {worldOpen ? <WorldPanel panel={worldPanel} /> : characterOpen ? <CharacterPanel panel={characterPanel} /> : <Inspector selected={selected} />}
    </div>
  );
}

function Editor({ env, history, ...panels }: { env: EditorEnv; history: HistoryStore } & Panels) {
  const [selected, setSelected] = useState<string[]>([]);
  const onSelection = useCallback((ids: string[]) => setSelected((old) => (old.join() === ids.join() ? old : ids)), []);
  useHashShares(env);
  return (
    <EditorContext.Provider value={env}>
      <ReactFlowProvider>
        <div className="editor">
          <FileDrop />
          <CharacterFromDialog />
          <TrackPanel />
          <Header />
          <Notices />
          <EditorBody selected={selected} onSelection={onSelection} {...panels} />
          <DiffView history={history} />
        </div>
      </ReactFlowProvider>
    </EditorContext.Provider>
  );
}

const NO_WORLD_PANEL = createWorldPanel();
const NO_CHARACTER_PANEL = createCharacterPanel();

export function EditorPanel(props: { store: GraphStore; client: SimClient; boot: Boot; scopes: ScopeStore; archives: ArchiveStore; overlays: OverlayStore; history: HistoryStore; worldPanel?: WorldPanelStore; characterPanel?: CharacterPanelStore; onSession?: (s: EditorSession | null) => void }) {
  const { store, client, boot, scopes, archives, overlays, history, worldPanel = NO_WORLD_PANEL, characterPanel = NO_CHARACTER_PANEL, onSession } = props;
  const [env, setEnv] = useState<EditorEnv | null>(null);
  const [failed, setFailed] = useState<string | null>(null);
  useEffect(() => {
    let session: EditorSession | null = null;
    let live = true;
    loadCore().then(
      (core) => {
        if (!live) return;
        upgradeOpenDoc(store, core);
        session = new EditorSession(store, core, client, archives, overlays, history);
        if (boot.notice) session.notify(boot.notice);
        if (boot.archive) session.takeArchive(boot.archive, boot.name, boot.json, boot.notice?.text ?? '');
        if (boot.share) session.offerShare(boot.share);
        setEnv({ store, core, client, session, scopes, archives });
        onSession?.(session);
      },
      (err) => live && setFailed(String(err)),
    );
    return () => {
      live = false;
      onSession?.(null);
      session?.dispose();
    };
  }, [store, client, boot, scopes, archives, overlays, history, onSession]);
  if (failed) return <div className="editor-loading" role="status">The editor could not load the node catalog from the core: {failed}</div>;
  if (!env) return <div className="editor-loading">Loading the node catalog…</div>;
  return <Editor env={env} history={history} worldPanel={worldPanel} characterPanel={characterPanel} />;
}
