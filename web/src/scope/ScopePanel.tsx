/**
 * The scope: the ports picked in the editor (right-click a socket, or the inspector's
 * scope buttons), each plotted over the last seconds of sim time in its own lane, aligned
 * with the timeline below it. While the timeline is scrubbed the window follows the frame
 * being viewed; pressing on a lane scrubs too.
 */
import { useEffect, useRef, useState, type PointerEvent } from 'react';
import { useStore } from 'zustand';
import { formatValue } from '../ui/formatValue';
import { portValue } from '../sim/timeline';
import type { SimClient } from '../sim/SimClient';
import { useSim } from '../ui/useSim';
import { drawLane } from './drawLane';
import { laneData, scopeWindow } from './lanes';
import type { ScopeEntry, ScopeStore } from './ScopeStore';
import './scope.css';

const WINDOWS = [2, 5, 10, 30];

function Lane({ entry, client, scopes, windowS, last }: {
  entry: ScopeEntry;
  client: SimClient;
  scopes: ScopeStore;
  windowS: number;
  last: boolean;
}) {
  const canvas = useRef<HTMLCanvasElement>(null);
  const valueEl = useRef<HTMLSpanElement>(null);
  useEffect(() => {
    let raf = 0;
    let drawn = '';
    const loop = () => {
      raf = requestAnimationFrame(loop);
      const c = canvas.current;
      if (!c) return;
      const tl = client.timeline;
      const { scrub } = client.getSnapshot();
      const w = c.clientWidth;
      const h = c.clientHeight;
      const key = `${tl.version}|${scrub}|${w}|${h}|${windowS}`;
      if (key === drawn || !w || !h) return;
      drawn = key;
      const dpr = window.devicePixelRatio || 1;
      if (c.width !== Math.round(w * dpr)) c.width = Math.round(w * dpr);
      if (c.height !== Math.round(h * dpr)) c.height = Math.round(h * dpr);
      const g = c.getContext('2d');
      if (!g) return;
      g.setTransform(dpr, 0, 0, dpr, 0, 0);
      const span = scopeWindow(tl.first?.time ?? 0, tl.last?.time ?? 0, scrub, windowS);
      const d = laneData(tl, entry.ref, span[0], span[1]);
      const shown = client.shownFrame();
      drawLane(g, w, h, d, span, shown?.time ?? span[1], last);
      const v = shown ? portValue(shown, entry.ref) : undefined;
      if (valueEl.current) {
        valueEl.current.textContent = v === undefined ? 'not in the running graph' : formatValue(v);
        valueEl.current.dataset.value = v === undefined ? '' : JSON.stringify(v);
      }
      c.dataset.points = String(d.times.length);
      c.dataset.kind = d.kind;
    };
    raf = requestAnimationFrame(loop);
    return () => cancelAnimationFrame(raf);
  }, [client, entry.ref, windowS, last]);

  const scrubAt = (e: PointerEvent<HTMLCanvasElement>) => {
    const tl = client.timeline;
    const r = e.currentTarget.getBoundingClientRect();
    const [t0, t1] = scopeWindow(tl.first?.time ?? 0, tl.last?.time ?? 0, client.getSnapshot().scrub, windowS);
    client.scrubTo(t0 + ((e.clientX - r.left) / r.width) * (t1 - t0));
  };

  return (
    <div className={`scope-lane${last ? ' with-axis' : ''}`} data-ref={entry.ref}>
      <div className="scope-label">
        <span className="scope-name" title={entry.label}>{entry.label}</span>
        <span className="scope-value mono" ref={valueEl} />
        <button type="button" className="mini-btn" aria-label={`Remove ${entry.label} from the scope`} onClick={() => scopes.remove(entry.ref)}>×</button>
      </div>
      <div className="scope-plot">
        <canvas ref={canvas} className="scope-canvas" aria-label={`Plot of ${entry.label}`}
          onPointerDown={(e) => {
            e.currentTarget.setPointerCapture(e.pointerId);
            scrubAt(e);
          }}
          onPointerMove={(e) => e.currentTarget.hasPointerCapture(e.pointerId) && scrubAt(e)} />
      </div>
    </div>
  );
}

export function ScopePanel({ client, scopes }: { client: SimClient; scopes: ScopeStore }) {
  const entries = useStore(scopes.state);
  const [windowS, setWindowS] = useState(5);
  useSim(client); // re-render when the scrub state changes
  if (!entries.length) return null;
  return (
    <section className="scope" aria-label="Scope">
      <header className="scope-head">
        <span className="editor-title">Scope</span>
        <select aria-label="Scope window" value={windowS} onChange={(e) => setWindowS(Number(e.target.value))}>
          {WINDOWS.map((w) => (
            <option key={w} value={w}>last {w} s</option>
          ))}
        </select>
        <span className="spacer" />
        <button type="button" className="mini-btn" onClick={() => scopes.clear()}>Clear</button>
      </header>
      <div className="scope-lanes">
        {entries.map((e, i) => (
          <Lane key={e.ref} entry={e} client={client} scopes={scopes} windowS={windowS} last={i === entries.length - 1} />
        ))}
      </div>
    </section>
  );
}
