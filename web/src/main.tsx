import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { installDebugHook } from './debug';
import { boot } from './document/boot';
import { GraphStore, parseDoc } from './document/store';
import { ArchiveStore } from './sampler/archiveStore';
import type { GraphDoc } from './document/types';
import { ScopeStore } from './scope/ScopeStore';
import { SimClient } from './sim/SimClient';
import { ErrorBoundary } from './ui/ErrorBoundary';
import './styles.css';

// a shared link (#g=...), else the autosave, else the default graph; the hash is then cleared
const start = boot(location.hash);
if (location.hash) history.replaceState(null, '', location.pathname + location.search);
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
installDebugHook(client);
client.start();

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <ErrorBoundary what="the app">
      <App client={client} store={store} boot={start} scopes={scopes} archives={archives} />
    </ErrorBoundary>
  </StrictMode>,
);
