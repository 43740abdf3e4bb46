import { createContext, useContext } from 'react';
import type { ArchiveStore } from '../sampler/archiveStore';
import type { ScopeStore } from '../scope/ScopeStore';
import type { SimClient } from '../sim/SimClient';
import type { Core } from './core';
import type { EditorSession } from './session';
import type { GraphStore } from './store';

export interface EditorEnv {
  store: GraphStore;
  core: Core;
  client: SimClient;
  session: EditorSession;
  scopes: ScopeStore;
  archives: ArchiveStore;
}

export const EditorContext = createContext<EditorEnv | null>(null);

export function useEditor(): EditorEnv {
  const env = useContext(EditorContext);
  if (!env) throw new Error('useEditor outside the editor');
  return env;
}
