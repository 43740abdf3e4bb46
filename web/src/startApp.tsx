/**
 * The app: reads what to open (a share link, the autosave, the default graph), adopts the
 * simulation worker main.tsx started, and renders. Loaded by main.tsx.
 */
import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { installDebugHook } from './debug';
import { boot } from './document/boot';
import { checkShare } from './document/checkShare';
import { isShareHash } from './document/share';
import { OverlayStore } from './document/overlay';
import { GraphStore, parseDoc } from './document/store';
import { ArchiveStore } from './sampler/archiveStore';
import { GRAPH_FORMAT, type GraphDoc } from './document/types';
import { ScopeStore } from './scope/ScopeStore';
import { HistoryStore } from './history/historyStore';
import { WorkerMeasurer } from './history/jobs';
import { defaultStorage } from './history/storage';
import { newSimWorker, SimClient } from './sim/SimClient';
import { takeSimWorker } from './startup/early';
import { ErrorBoundary } from './ui/ErrorBoundary';
import { markOnce, STARTUP_MARKS } from './startup/marks';

markOnce(STARTUP_MARKS.appStart);

// a shared link (#g=...), checked in a worker before any of it is used; else the autosave,
// else the default graph. The hash is then cleared.
const hash = location.hash;
if (hash) history.replaceState(null, '', location.pathname + location.search);
let shared = null;
if (isShareHash(hash)) {
  document.getElementById('root')!.textContent = 'Checking the shared link…';
  shared = await checkShare(hash);
}
const start = boot(shared);
let doc: GraphDoc;
try {
  doc = parseDoc(start.json);
} catch {
  doc = { format: GRAPH_FORMAT, nodes: [], edges: [] };
}
const store = new GraphStore(doc);
// the first worker is the one index.html started early (startup/early.ts)
const client = new SimClient(start.json || null, start.name, () => takeSimWorker() ?? newSimWorker());
const scopes = new ScopeStore();
const archives = new ArchiveStore();
const overlays = new OverlayStore();
// ?push-test={...}: another push-test config for the history (a PushTestConfig; the core checks it)
const versionHistory = new HistoryStore(defaultStorage(), new WorkerMeasurer(), { pushConfig: new URLSearchParams(location.search).get('push-test') ?? undefined });
installDebugHook(client);
client.start();
// the first render (the editor, WebGL shaders) is one long task: let the worker start first
await Promise.race([client.started, new Promise((r) => setTimeout(r, 1000))]);

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <ErrorBoundary what="the app">
      <App client={client} store={store} boot={start} scopes={scopes} archives={archives} overlays={overlays} history={versionHistory} />
    </ErrorBoundary>
  </StrictMode>,
);
