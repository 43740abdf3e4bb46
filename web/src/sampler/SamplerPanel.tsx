/**
 * The sampler panel: runs the core's search over the open graph's exposed points on a
 * pool of Web Workers, shows how it goes, and drives the running character with the
 * archive's interpolation at the objective values set on the sliders: an overlay on the
 * document (document/overlay.ts) that the editor shows and can commit or drop.
 */
import { useEffect, useMemo, useState } from 'react';
import { useStore } from 'zustand';
import { loadCore } from '../document/core';
import { useDoc } from '../document/hooks';
import { paramsChanged } from '../document/overlay';
import type { OverlayStore } from '../document/overlay';
import { parseDoc, serializeDoc, type GraphStore } from '../document/store';
import { findArchive } from '../graphs';
import { errorMessage } from '../sim/protocol';
import type { SimClient } from '../sim/SimClient';
import { useSim } from '../ui/useSim';
import { interpolate_graph_json, SamplerSearch } from '../wasm/sim_core.js';
import type { ArchiveStore } from './archiveStore';
import { BestCurve, Scatter } from './Charts';
import { objectiveValues, objectivesOf } from './objectives';
import { WorkerPool } from './pool';
import type { ArchiveView } from './protocol';
import { SamplerRun } from './run';

const fmt = (x: number | null | undefined, digits = 3) => (x === null || x === undefined || !Number.isFinite(x) ? '—' : x.toPrecision(digits));

/** The panel's pool, made when first needed and ended with the panel. */
class PoolHolder {
  private pool: WorkerPool | null = null;
  get(): WorkerPool {
    return (this.pool ??= new WorkerPool());
  }
  dispose(): void {
    this.pool?.dispose();
    this.pool = null;
  }
}

function download(name: string, text: string): void {
  const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  URL.revokeObjectURL(url);
}

export function SamplerPanel(props: { client: SimClient; store: GraphStore; archives: ArchiveStore; overlays: OverlayStore }) {
  const { client, store, archives, overlays } = props;
  const doc = useDoc(store);
  const sim = useSim(client);
  const run = useMemo(() => new SamplerRun(), []);
  useEffect(() => () => run.close(), [run]);
  // the rollout workers start with the panel and stay warm from one Start to the next
  const [pool] = useState(() => new PoolHolder());
  useEffect(() => () => pool.dispose(), [pool]);
  const state = useStore(run.state);
  const [seed, setSeed] = useState(1);
  // one rollout worker per core by default; fewer leave cores to the page and the sim
  const cores = Math.max(1, navigator.hardwareConcurrency || 1);
  const [workers, setWorkers] = useState(cores);
  // random sampling covers the objective range (for the sliders); CMA-ES homes in on one
  // requested value (the sliders' values when Start is pressed)
  const [strategy, setStrategy] = useState<'random' | 'cmaes'>('random');
  const held = useStore(archives.state);
  const [error, setError] = useState<string | null>(null);
  const [targets, setTargets] = useState<Record<string, number>>({});
  // another graph: the run and the archive belong to the old one
  useEffect(() => {
    run.reset();
    archives.keepOnly(sim.graphName);
    setTargets({});
  }, [run, archives, sim.graphName]);
  // opened from a file, shipped or shared: only ever for the graph it was loaded with
  const loaded = held?.graph === sim.graphName ? held : null;
  const sampling = doc.sampling;
  // a graph with control points: the workers start now (compiling the wasm), not on Start
  const samples = Boolean(sampling);
  useEffect(() => {
    if (samples) pool.get();
    else pool.dispose();
  }, [pool, samples]);
  const objectives = objectivesOf(doc);
  const graphJson = useMemo(() => serializeDoc(doc), [doc]);
  const shipped = findArchive(sim.graphName);
  // the archive the sliders interpolate: this run's, else one opened from a file or shipped
  const ownRun = Boolean(state.archive?.samples.length);
  const archiveText = ownRun ? run.archiveJson() : (loaded?.text ?? null);
  const archive: ArchiveView | null = ownRun ? state.archive : (loaded?.view ?? null);
  // the share button carries what the sliders use
  useEffect(() => archives.setCurrent(sim.graphName, archiveText), [archives, sim.graphName, archiveText]);
  const open = (text: string) => {
    try {
      archives.load(sim.graphName, text);
      setError(null);
    } catch (err) {
      setError(`not an archive: ${errorMessage(err)}`);
    }
  };

  if (!sampling) {
    return (
      <section className="panel-section sampler" aria-label="Sampler">
        <h2>Sampler</h2>
        <p className="muted">This graph exposes no control points: add a "sampling" section (docs/sampler.md).</p>
      </section>
    );
  }

  const start = async (from: string | null) => {
    setError(null);
    try {
      await loadCore();
      const target = strategy === 'cmaes' ? JSON.stringify(objectiveValues(objectives, targets)) : undefined;
      const search = SamplerSearch.with_strategy(graphJson, seed, from ?? undefined, strategy, target);
      const warm = pool.get();
      warm.resize(workers);
      warm.load(graphJson);
      await run.start(search, warm.lease());
    } catch (err) {
      setError(errorMessage(err));
    }
  };
  const openFile = async (file: File | undefined) => {
    if (file) open(await file.text());
  };
  const drive = async (name: string, value: number) => {
    const next = { ...targets, [name]: value };
    setTargets(next);
    if (!archiveText) return;
    try {
      await loadCore();
      // proposed as an overlay on the document; the session runs it and the editor shows it
      const interpolated = parseDoc(interpolate_graph_json(graphJson, archiveText, JSON.stringify(objectiveValues(objectives, next))));
      overlays.set({ source: 'sampler', values: paramsChanged(doc, interpolated) });
      setError(null);
    } catch (err) {
      setError(errorMessage(err));
    }
  };
  const p = state.progress;
  const running = state.status === 'running' || state.status === 'stopping';

  return (
    <section className="panel-section sampler" aria-label="Sampler">
      <h2>Sampler</h2>
      <div className="sampler-controls">
        <label>
          Seed
          <input type="number" min={0} step={1} value={seed} onChange={(e) => setSeed(Math.max(0, Math.floor(Number(e.target.value) || 0)))} />
        </label>
        <label title="rollout workers (Web Workers) for the next Start; the archive does not depend on it">
          Workers
          <input type="number" min={1} max={64} step={1} value={workers} disabled={running}
            onChange={(e) => setWorkers(Math.min(64, Math.max(1, Math.floor(Number(e.target.value) || 1))))} />
        </label>
        <label title="random: cover the objective range (the paper); CMA-ES: reach the values on the sliders">
          Search
          <select value={strategy} disabled={running} onChange={(e) => setStrategy(e.target.value as 'random' | 'cmaes')}>
            <option value="random">random</option>
            <option value="cmaes">CMA-ES</option>
          </select>
        </label>
        <button type="button" disabled={running} onClick={() => void start(null)}>
          Start
        </button>
        <button type="button" disabled={state.status !== 'running'} onClick={() => run.stop()}>
          Stop
        </button>
        <button type="button" disabled={state.status !== 'stopped'} onClick={() => void run.resume()}>
          Resume
        </button>
      </div>
      <div className="sampler-controls">
        <label className="file-button">
          Open archive…
          <input type="file" accept=".json,application/json" aria-label="Open archive" onChange={(e) => void openFile(e.target.files?.[0])} />
        </label>
        {shipped && (
          <button type="button" onClick={() => open(shipped)}>
            Shipped archive
          </button>
        )}
        <button type="button" disabled={running || !loaded} onClick={() => void start(loaded?.text ?? null)}>
          Start from archive
        </button>
        <button type="button" disabled={!archiveText} onClick={() => archiveText && download(`${sim.graphName || 'graph'}.archive.json`, archiveText)}>
          Save archive
        </button>
      </div>
      {(error || state.error) && (
        <p className="bad" role="status">
          {error ?? state.error}
        </p>
      )}
      <dl className="readouts sampler-stats" data-testid="sampler-stats" data-status={state.status} data-tried={p?.tried ?? 0} data-successes={p?.successes ?? 0} data-rate={state.rate ?? ''} data-workers={state.workers}>
        <dt>status</dt>
        <dd>{state.status}</dd>
        <dt>samples tried</dt>
        <dd className="mono">{p?.tried ?? 0}</dd>
        <dt>successes</dt>
        <dd className="mono">{p ? `${p.successes} (${(100 * p.success_rate).toFixed(1)}%)` : '0'}</dd>
        <dt>round · bounds</dt>
        <dd className="mono">{p ? `${p.round} · ${p.level.toFixed(2)}` : '—'}</dd>
        <dt>best / median cost</dt>
        <dd className="mono">{p ? `r1 ${fmt(p.best_cost[0])} / ${fmt(p.median_cost[0])} · r2 ${fmt(p.best_cost[1])} / ${fmt(p.median_cost[1])}` : '—'}</dd>
        <dt>covered</dt>
        <dd className="mono">{p ? `${p.covered_cells} / ${p.cells} cells` : '—'}</dd>
        <dt>rate</dt>
        <dd className="mono">{state.rate ? `${state.rate.toFixed(1)} rollouts/s on ${state.workers} workers` : '—'}</dd>
      </dl>
      {state.archive && <BestCurve curve={state.archive.stats.best_curve} tried={state.archive.stats.tried} />}
      {archive && <Scatter archive={archive} />}
      {archive && (
        <div className="sampler-sliders">
          {objectives.map((o) => {
            const v = targets[o.name] ?? (o.min + o.max) / 2;
            return (
              <label key={o.name}>
                {o.name} <span className="mono">{v.toFixed(3)}</span>
                <input
                  type="range"
                  aria-label={`Objective ${o.name}`}
                  min={o.min}
                  max={o.max}
                  step={o.tolerance / 10}
                  value={v}
                  onChange={(e) => void drive(o.name, Number(e.target.value))}
                />
              </label>
            );
          })}
          <button type="button" onClick={() => client.reset()}>
            Restart at time 0
          </button>
        </div>
      )}
    </section>
  );
}
