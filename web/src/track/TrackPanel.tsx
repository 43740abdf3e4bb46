/**
 * The Tracking panel ("Simulate this clip" on an opened .bvh): the core's mocap tracking
 * run on a pool of Web Workers, window by window, with its progress, a Cancel that ends the
 * workers, the core's error verbatim, and, at the end, "Open the simulated result": the
 * tracked graph as the document (one undo step), playing, with the clip's ghost beside it.
 * Until then the open document is not touched.
 */
import { useEffect, useMemo, useState } from 'react';
import { useStore } from 'zustand';
import type { EditorEnv } from '../document/context';
import { useEditor } from '../document/context';
import { parseDoc } from '../document/store';
import { errorMessage } from '../sim/protocol';
import { showGhost } from './ghost';
import { pendingClip, type PendingClip } from './pending';
import type { TrackResult } from './protocol';
import { TrackRun, trackWorkers } from './run';
import './track.css';

const baseName = (file: string) => file.replace(/^.*[\\/]/, '').replace(/\.[^.]+$/, '') || 'clip';
const fmt = (x: number | null | undefined, digits = 3) => (x === null || x === undefined || !Number.isFinite(x) ? '—' : x.toPrecision(digits));

export function TrackPanel() {
  const env = useEditor();
  const clip = useStore(pendingClip, (s) => s.clip);
  return clip ? <Panel key={`${clip.file}:${clip.bvh.length}`} env={env} clip={clip} /> : null;
}

/** Opens the tracked graph as the document, playing, with the clip's ghost. */
function openResult(env: EditorEnv, name: string, result: TrackResult): string | null {
  let doc;
  try {
    doc = parseDoc(result.graph);
  } catch (err) {
    return `The simulated result could not be opened: ${errorMessage(err)}`;
  }
  const before = env.store.getDoc();
  env.store.open(doc, { undoable: true });
  env.client.openGraph(result.graph, name);
  showGhost({ graphName: name, poses: result.poses, animHz: result.animHz, seen: false }, env.store, before);
  env.session.notify({ kind: 'info', text: `${name} is open: the simulated character follows the clip, its ghost beside it. Undo (Ctrl+Z) brings back the previous graph.` });
  return null;
}

function Panel({ env, clip }: { env: EditorEnv; clip: PendingClip }) {
  const run = useMemo(() => new TrackRun(), []);
  useEffect(() => () => run.reset(), [run]);
  const state = useStore(run.state);
  const [samples, setSamples] = useState('300');
  const [keep, setKeep] = useState('20');
  const [openError, setOpenError] = useState<string | null>(null);
  const workers = trackWorkers(navigator.hardwareConcurrency);
  const name = baseName(clip.file);
  const p = state.progress;
  const running = state.status === 'running';
  const close = () => {
    run.reset();
    pendingClip.setState({ clip: null });
  };
  const start = () => {
    setOpenError(null);
    const options = JSON.stringify({ samples: Number(samples), keep: Number(keep) });
    void run.start({ bvh: clip.bvh, name, options }, workers);
  };
  const open = () => {
    if (!state.result) return;
    const err = openResult(env, `${name}-tracked`, state.result);
    if (err) setOpenError(err);
    else close();
  };
  const clipSeconds = p ? p.clip_seconds : null;

  return (
    <section className="track-panel" role="dialog" aria-label={`Simulate ${clip.file}`} onKeyDown={(e) => e.key === 'Escape' && !running && close()}>
      <header className="track-head">
        <h2>Simulate <code>{clip.file}</code></h2>
        <button type="button" className="ed-btn" aria-label="Close" disabled={running} onClick={close}>×</button>
      </header>
      <p className="track-note">The simulated humanoid is made to follow the clip by sampling corrections window by window (SAMCON); the result is an ordinary graph.</p>
      <div className="track-fields">
        <label>Samples per window <input type="number" min="8" step="1" value={samples} disabled={running} onChange={(e) => setSamples(e.target.value)} /></label>
        <label>Keep <input type="number" min="1" step="1" value={keep} disabled={running} onChange={(e) => setKeep(e.target.value)} /></label>
      </div>
      {state.error && <p className="track-error" role="alert">{state.error}</p>}
      {openError && <p className="track-error" role="alert">{openError}</p>}
      {p && (
        <div className="track-progress" aria-label="Tracking progress">
          <progress max={p.windows} value={p.window} aria-label="Windows tracked" />
          <span data-testid="track-window" data-window={p.window} data-windows={p.windows}>window {p.window} of {p.windows}</span>
          <dl className="readouts">
            <dt>clip tracked</dt>
            <dd className="mono" data-testid="track-seconds">{p.tracked_seconds.toFixed(2)} s</dd>
            <dt>best cost</dt>
            <dd className="mono">{fmt(p.window > 0 ? p.best_cost : null)}</dd>
            <dt>rollouts</dt>
            <dd className="mono" data-testid="track-rollouts">{p.rollouts}</dd>
            <dt title="windows where every sample fell, searched again from a few windows back with twice the samples">dead ends retried</dt>
            <dd className="mono" data-testid="track-backtracks">{p.backtracks}</dd>
            <dt>workers</dt>
            <dd className="mono">{state.workers}</dd>
          </dl>
        </div>
      )}
      {state.status === 'done' && p?.stopped && (
        <p className="track-note" role="status">Stopped early: {p.stopped} Tracked {p.tracked_seconds.toFixed(2)} of {clipSeconds !== null ? clipSeconds.toFixed(2) : '—'} s.</p>
      )}
      {state.status === 'done' && !p?.stopped && <p className="track-note" role="status">Tracked the whole clip ({p?.tracked_seconds.toFixed(2)} s).</p>}
      {state.status === 'cancelled' && <p className="track-note" role="status">Cancelled: the workers were ended and nothing was loaded.</p>}
      <footer className="track-foot">
        {running ? (
          <button type="button" className="ed-btn" onClick={() => run.cancel()}>Cancel</button>
        ) : (
          <button type="button" className="ed-btn" onClick={start}>{state.status === 'idle' ? 'Start' : 'Start again'}</button>
        )}
        {state.status === 'done' && state.result && (
          <button type="button" className="ed-btn primary" onClick={open}>Open the simulated result</button>
        )}
      </footer>
    </section>
  );
}
