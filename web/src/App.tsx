import { useEffect, useState } from 'react';
import type { Boot } from './document/boot';
import type { EditorSession } from './document/session';
import { EditorPanel } from './editor/EditorPanel';
import type { OverlayStore } from './document/overlay';
import { parseDoc, type GraphStore } from './document/store';
import type { ArchiveStore } from './sampler/archiveStore';
import { ScopePanel } from './scope/ScopePanel';
import type { ScopeStore } from './scope/ScopeStore';
import { TimelineBar } from './timeline/TimelineBar';
import type { GraphFile } from './graphs';
import type { SimClient } from './sim/SimClient';
import { Alerts } from './ui/Alerts';
import { ErrorBoundary } from './ui/ErrorBoundary';
import { shortcutFor } from './ui/keyboard';
import { SidePanel } from './ui/SidePanel';
import { Splitter } from './ui/Splitter';
import { Toolbar } from './ui/Toolbar';
import { Viewport } from './viewport/Viewport';
import type { HistoryStore } from './history/historyStore';
import { PhoneTabs, type PhoneTab } from './phone/PhoneTabs';
import { TouchBar } from './phone/TouchBar';
import { useNarrow } from './phone/useNarrow';
import { createWorldPanel } from './worldEdit/panelState';
import { createCharacterPanel } from './characterEdit/panelState';

const EDITOR_HEIGHT_KEY = 'mnet.editor.height';

function initialHeight(): number {
  const h = Number(localStorage.getItem(EDITOR_HEIGHT_KEY));
  return Number.isFinite(h) && h >= 140 ? h : 380;
}

export function App(props: { client: SimClient; store: GraphStore; boot: Boot; scopes: ScopeStore; archives: ArchiveStore; overlays: OverlayStore; history: HistoryStore }) {
  const { client, store, boot, scopes, archives, overlays, history } = props;
  const [editorHeight, setEditorHeight] = useState(initialHeight);
  const [worldPanel] = useState(createWorldPanel);
  const [characterPanel] = useState(createCharacterPanel);
  // the editor's session, once the core has loaded: the side panel shows its report too
  const [session, setSession] = useState<EditorSession | null>(null);
  // both open in the inspector's place: one at a time
  const editWorld = () => (characterPanel.setState({ open: false }), worldPanel.setState({ open: true }));
  const editCharacter = () => (worldPanel.setState({ open: false }), characterPanel.setState({ open: true }));
  // below the threshold: the viewer layout, one pane at a time behind tabs (same tree, so
  // nothing is mounted again when a window is resized across it)
  const narrow = useNarrow();
  const [tab, setTab] = useState<PhoneTab>('view');
  const pane = (t: PhoneTab) => (narrow ? { role: 'tabpanel', 'aria-labelledby': `tab-${t}`, hidden: tab !== t } : {});
  useEffect(() => localStorage.setItem(EDITOR_HEIGHT_KEY, String(Math.round(editorHeight))), [editorHeight]);
  /** A gallery graph replaces the document (undo brings back the previous one); the sim
   *  starts it fresh from its own initial pose, running. */
  const openGraph = (g: GraphFile) => {
    try {
      store.open(parseDoc(g.json), { undoable: true });
    } catch {
      /* the core reports a broken file when the sim loads it */
    }
    client.openGraph(g.json, g.name);
  };
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      const action = shortcutFor(e);
      if (!action) return;
      e.preventDefault();
      if (action === 'toggle-play') client.togglePlay();
      else if (action === 'reset') client.reset();
      else client.step(1);
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [client]);

  return (
    <div className={`app${narrow ? ' phone' : ''}`} data-tab={narrow ? tab : undefined}>
      <ErrorBoundary what="the toolbar">
        <Toolbar client={client} onOpenGraph={openGraph} store={store} onEditWorld={editWorld} onEditCharacter={editCharacter} />
      </ErrorBoundary>
      <main className="workspace" style={narrow ? undefined : { gridTemplateRows: `minmax(160px, 1fr) 5px ${editorHeight}px` }}>
        <section id="pane-view" className="panel viewport-panel" aria-label="Viewport" {...pane('view')}>
          <div className="viewport-stage">
            <ErrorBoundary what="the viewport">
              <Viewport client={client} worldPanel={worldPanel} store={store} />
            </ErrorBoundary>
            <Alerts client={client} />
            {narrow && <TouchBar client={client} />}
          </div>
          <ErrorBoundary what="the scope">
            <ScopePanel client={client} scopes={scopes} />
          </ErrorBoundary>
          <ErrorBoundary what="the timeline">
            <TimelineBar client={client} />
          </ErrorBoundary>
        </section>
        <Splitter height={editorHeight} onChange={setEditorHeight} label="Resize the graph editor" />
        <section id="pane-graph" className="panel editor-panel" aria-label="Graph editor" {...pane('graph')}>
          <ErrorBoundary what="the graph editor">
            <EditorPanel store={store} client={client} boot={boot} scopes={scopes} archives={archives} overlays={overlays} history={history} worldPanel={worldPanel} characterPanel={characterPanel} onSession={setSession} />
          </ErrorBoundary>
        </section>
        <div id="pane-panels" className="side-slot" {...pane('panels')}>
          <ErrorBoundary what="the side panel">
            <SidePanel client={client} store={store} session={session} archives={archives} overlays={overlays} history={history} />
          </ErrorBoundary>
        </div>
      </main>
      {narrow && <PhoneTabs tab={tab} onTab={setTab} />}
    </div>
  );
}
