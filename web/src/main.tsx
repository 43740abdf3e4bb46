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
import type { GraphDoc } from './document/types';
import { ScopeStore } from './scope/ScopeStore';
import { HistoryStore } from './history/historyStore';
import { WorkerMeasurer } from './history/jobs';
import { defaultStorage } from './history/storage';
import { SimClient } from './sim/SimClient';
import { ErrorBoundary } from './ui/ErrorBoundary';
import './styles.css';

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
  doc = { format: 'mnet-graph/1', nodes: [], edges: [] };
}
const store = new GraphStore(doc);
const client = new SimClient(start.json || null, start.name);
const scopes = new ScopeStore();
const archives = new ArchiveStore();
const overlays = new OverlayStore();
// ?push-test={...}: another push-test config for the history (a PushTestConfig; the core checks it)
const versionHistory = new HistoryStore(defaultStorage(), new WorkerMeasurer(), { pushConfig: new URLSearchParams(location.search).get('push-test') ?? undefined });
installDebugHook(client);
client.start();

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <ErrorBoundary what="the app">
      <App client={client} store={store} boot={start} scopes={scopes} archives={archives} overlays={overlays} history={versionHistory} />
    </ErrorBoundary>
  </StrictMode>,
);
