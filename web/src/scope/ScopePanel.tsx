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
import type uPlot from 'uplot';
import { makeLanePlot, toAligned, type LaneView } from './lanePlot';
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
  const plotEl = useRef<HTMLDivElement>(null);
  const valueEl = useRef<HTMLSpanElement>(null);
  useEffect(() => {
    const el = plotEl.current;
    if (!el) return;
    let raf = 0;
    let drawn = '';
    let plot: uPlot | null = null;
    let plotKind = '';
    let view: LaneView | null = null;
    const loop = () => {
      raf = requestAnimationFrame(loop);
      const tl = client.timeline;
      const { scrub } = client.getSnapshot();
      const width = el.clientWidth;
      const height = el.clientHeight;
      const key = `${tl.version}|${scrub}|${width}|${height}|${windowS}`;
      if (key === drawn || !width || !height) return;
      drawn = key;
      const span = scopeWindow(tl.first?.time ?? 0, tl.last?.time ?? 0, scrub, windowS);
      const data = laneData(tl, entry.ref, span[0], span[1]);
      const shown = client.shownFrame();
      view = { data, span, cursor: shown?.time ?? span[1] };
      // the series (how many, their colours, steps) follow the port's kind: a new plot when it changes
      if (!plot || plotKind !== data.kind) {
        plot?.destroy();
        plotKind = data.kind;
        plot = makeLanePlot(el, data.kind, last, () => view!, { width, height });
      } else {
        if (plot.width !== width || plot.height !== height) plot.setSize({ width, height });
        plot.setData(toAligned(data, plot.series.length - 1));
      }
      const v = shown ? portValue(shown, entry.ref) : undefined;
      if (valueEl.current) {
        valueEl.current.textContent = v === undefined ? 'not in the running graph' : formatValue(v);
        valueEl.current.dataset.value = v === undefined ? '' : JSON.stringify(v);
      }
      el.dataset.points = String(data.times.length);
      el.dataset.kind = data.kind;
    };
    raf = requestAnimationFrame(loop);
    return () => {
      cancelAnimationFrame(raf);
      plot?.destroy();
    };
  }, [client, entry.ref, windowS, last]);

  const scrubAt = (e: PointerEvent<HTMLDivElement>) => {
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
      <div className="scope-plot" ref={plotEl} role="img" aria-label={`Plot of ${entry.label}`}
        onPointerDown={(e) => {
          e.currentTarget.setPointerCapture(e.pointerId);
          scrubAt(e);
        }}
        onPointerMove={(e) => e.currentTarget.hasPointerCapture(e.pointerId) && scrubAt(e)} />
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
