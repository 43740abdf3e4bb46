import { useEffect } from 'react';
import type { SimClient } from './sim/SimClient';
import { Alerts } from './ui/Alerts';
import { ErrorBoundary } from './ui/ErrorBoundary';
import { shortcutFor } from './ui/keyboard';
import { SidePanel } from './ui/SidePanel';
import { Toolbar } from './ui/Toolbar';
import { Viewport } from './viewport/Viewport';

export function App({ client }: { client: SimClient }) {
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
    <div className="app">
      <ErrorBoundary what="the toolbar">
        <Toolbar client={client} />
      </ErrorBoundary>
      <main className="workspace">
        <section className="panel viewport-panel" aria-label="Viewport">
          <ErrorBoundary what="the viewport">
            <Viewport client={client} />
          </ErrorBoundary>
          <Alerts client={client} />
        </section>
        <ErrorBoundary what="the side panel">
          <SidePanel client={client} />
        </ErrorBoundary>
      </main>
    </div>
  );
}
