import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { installDebugHook } from './debug';
import { DEFAULT_GRAPH, findGraph } from './graphs';
import { SimClient } from './sim/SimClient';
import { ErrorBoundary } from './ui/ErrorBoundary';
import './styles.css';

const graph = findGraph(DEFAULT_GRAPH);
const client = new SimClient(graph?.json ?? null, DEFAULT_GRAPH);
installDebugHook(client);
client.start();

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <ErrorBoundary what="the app">
      <App client={client} />
    </ErrorBoundary>
  </StrictMode>,
);
