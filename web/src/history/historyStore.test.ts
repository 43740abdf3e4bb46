/** The history store on the real wasm core (its run and push test called in-process). */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import * as wasm from '../wasm/sim_core.js';
import { graphFile } from '../document/testCore';
import { HistoryStore } from './historyStore';
import { Cancelled, type Job, type JobKind, type Measurer } from './jobs';
import { MemoryStorage } from './storage';

/** Runs each job on the real core on a later task, so a job cancelled before then never runs. */
class InProcessMeasurer implements Measurer {
  ran: JobKind[] = [];
  submit(kind: JobKind, graph: string, arg: number | string): Job {
    let cancelled = false;
    let reject!: (e: Error) => void;
    const result = new Promise<string>((resolve, rej) => {
      reject = rej;
      setTimeout(() => {
        if (cancelled) return;
        this.ran.push(kind);
        try {
          resolve(kind === 'run' ? wasm.run_summary_json(graph, Number(arg)) : wasm.push_test_json(graph, String(arg)));
        } catch (e) {
          rej(e instanceof Error ? e : new Error(String(e)));
        }
      }, 0);
    });
    return { result, cancel: () => ((cancelled = true), reject(new Cancelled())) };
  }
  dispose(): void {}
}

const stand = graphFile('stand');
const moved = (json: string, dx: number) => {
  const d = JSON.parse(json);
  d.nodes[0].position = [d.nodes[0].position[0] + dx, d.nodes[0].position[1]];
  return `${JSON.stringify(d, null, 2)}\n`;
};
const edited = (json: string) => {
  const d = JSON.parse(json);
  d.description = `${d.description ?? ''} (edited)`;
  return `${JSON.stringify(d, null, 2)}\n`;
};

function make(limits = { count: 100, chars: 8_000_000 }, storage = new MemoryStorage(), step = 5000) {
  let t = 0;
  const measurer = new InProcessMeasurer();
  // 1 s runs: the same core call as the app's 10 s, in a tenth of the time
  const history = new HistoryStore(storage, measurer, { now: () => (t += step), limits, runSeconds: 1, runDelayMs: 0 });
  return { history, measurer, storage };
}

const settled = async (h: HistoryStore) => {
  for (let i = 0; i < 400 && (h.getState().running.length || h.getState().pushing.length); i++) await new Promise((r) => setTimeout(r, 25));
};

beforeAll(() => {
  wasm.initSync({ module: readFileSync(fileURLToPath(new URL('../wasm/sim_core_bg.wasm', import.meta.url))) });
});

describe('HistoryStore', () => {
  it('keeps the opened graph apart from an edit saved right after it, and merges a burst of edits', async () => {
    const { history } = make(undefined, undefined, 100);
    await history.record(stand, 'stand');
    await history.record(edited(stand), 'stand');
    await history.record(edited(edited(stand)), 'stand');
    expect(history.versions.map((v) => v.json)).toEqual([stand, edited(edited(stand))]);
    // another graph opened: its first save is kept apart too
    await history.record(graphFile('walk'), 'walk');
    await history.record(edited(graphFile('walk')), 'walk');
    expect(history.versions.length).toBe(4);
    await settled(history);
  });

  it('measures the newest version and cancels the run of the one it replaced', async () => {
    const { history, measurer } = make();
    void history.record(stand, 'stand');
    await history.record(edited(stand), 'stand');
    await settled(history);
    const [a, b] = history.versions;
    expect(measurer.ran).toEqual(['run']);
    expect(a.run).toBeUndefined();
    expect(b.run?.ok).toBe(true);
    if (!b.run?.ok) return;
    expect(b.run.value.seconds).toBeCloseTo(1, 3);
    expect(b.run.value.fell).toBe(false);
    expect(b.run.value.distance_m).toBeLessThan(0.5);
  }, 60_000);

  it('gives a moved-only version the measurement it shares, without running again', async () => {
    const { history, measurer } = make();
    await history.record(stand, 'stand');
    await settled(history);
    await history.record(moved(stand, 40), 'stand');
    await settled(history);
    expect(history.versions).toHaveLength(2);
    expect(measurer.ran).toEqual(['run']);
    expect(history.versions[1].run).toEqual(history.versions[0].run);
  }, 60_000);

  it('records the core\'s reason when a version cannot run', async () => {
    const { history } = make();
    const broken = JSON.stringify({ format: 'mnet-graph/1', nodes: [{ id: 'x', type: 'no_such_node' }], edges: [] });
    await history.record(broken, 'mine');
    await settled(history);
    const run = history.versions[0].run;
    expect(run?.ok).toBe(false);
    if (run && !run.ok) expect(run.error).toContain('no_such_node');
  });

  it('keeps its bound, named versions last, and reads back what it kept', async () => {
    const storage = new MemoryStorage();
    const { history } = make({ count: 3, chars: 1e9 }, storage);
    const texts = [0, 1, 2, 3, 4].map((i) => JSON.stringify({ format: 'mnet-graph/1', nodes: [], edges: [], description: `v${i}` }));
    await history.record(texts[0], 'mine');
    await history.rename(history.versions[0].id, 'first');
    for (const t of texts.slice(1)) await history.record(t, 'mine');
    await settled(history);
    expect(history.versions.map((v) => v.label ?? JSON.parse(v.json).description)).toEqual(['first', 'v3', 'v4']);
    const again = new HistoryStore(storage, new InProcessMeasurer());
    await again.ready;
    expect(again.versions.map((v) => v.id)).toEqual(history.versions.map((v) => v.id));
    expect(again.versions[0].label).toBe('first');
  }, 60_000);

  it('marks the save after a restore as the restore of that version', async () => {
    const { history } = make();
    await history.record(stand, 'stand');
    await history.record(edited(stand), 'stand');
    const first = history.versions[0];
    expect(history.beginRestore(first.id)?.json).toBe(stand);
    await history.record(stand, 'stand');
    expect(history.versions).toHaveLength(3);
    expect(history.versions[2].restoredFrom).toBe(first.id);
    await settled(history);
  }, 60_000);

  it('diffs two picked versions older to newer, or one against the newest', async () => {
    const { history } = make();
    for (let i = 0; i < 3; i++) await history.record(JSON.stringify({ format: 'mnet-graph/1', nodes: [], edges: [], description: `v${i}` }), 'mine');
    await settled(history);
    const [a, b, c] = history.versions.map((v) => v.id);
    history.togglePick(c);
    history.togglePick(a);
    history.showDiff();
    expect(history.getState().diff).toEqual({ from: a, to: c });
    history.togglePick(c);
    history.togglePick(b);
    history.togglePick(a); // unpicks a: b alone, against the newest
    history.showDiff();
    expect(history.getState().diff).toEqual({ from: b, to: c });
    history.exitDiff();
    expect(history.getState().diff).toBeNull();
  }, 60_000);
});
