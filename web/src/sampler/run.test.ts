/**
 * SamplerRun against the real wasm core in Node: the real search and real rollouts (run in
 * this thread instead of Web Workers, finishing in a shuffled order).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { testCore } from '../document/testCore';
import { interpolate_graph_json, Rollouts, SamplerSearch } from '../wasm/sim_core.js';
import type { RolloutRunner } from './pool';
import { SamplerRun } from './run';

const fixture = JSON.parse(
  readFileSync(fileURLToPath(new URL('../../../sim-core/tests/fixtures/crouch-sampling.json', import.meta.url)), 'utf8'),
);
fixture.sampling.rollout.seconds = 0.5;
const GRAPH = JSON.stringify(fixture);

/** Real rollouts in this thread; each resolves after a random delay, so out of order. */
class InThread implements RolloutRunner {
  private r = new Rollouts(GRAPH);
  constructor(readonly size: number) {}
  run(params: number[]): Promise<string> {
    const json = this.r.run_json(JSON.stringify(params));
    return new Promise((resolve) => setTimeout(() => resolve(json), Math.random() * 4));
  }
  dispose(): void {
    this.r.free();
  }
}

/** Runs until at least `tries` rollouts were read, then stops; returns the archive text. */
async function sample(run: SamplerRun, search: SamplerSearch, workers: number, tries: number): Promise<string> {
  const off = run.subscribe(() => {
    if ((run.getState().progress?.tried ?? 0) >= tries) run.stop();
  });
  await run.start(search, new InThread(workers));
  off();
  return run.archiveJson()!;
}

describe('SamplerRun', () => {
  it('gives the same archive whatever the pool size and completion order; stop and resume', { timeout: 60_000 }, async () => {
    testCore();
    const a = new SamplerRun();
    const one = await sample(a, new SamplerSearch(GRAPH, 4), 1, 16);
    expect(a.getState().status).toBe('stopped');
    expect(a.getState().progress?.tried).toBe(16);
    const b = new SamplerRun();
    const three = await sample(b, new SamplerSearch(GRAPH, 4), 3, 16);
    expect(three).toBe(one);
    const archive = JSON.parse(one);
    expect(archive.format).toBe('mnet-archive/1');
    expect(archive.samples.length).toBeGreaterThan(0);
    // resume continues the same search
    const off = b.subscribe(() => {
      if ((b.getState().progress?.tried ?? 0) >= 24) b.stop();
    });
    await b.resume();
    off();
    expect(b.getState().progress?.tried).toBe(24);
    a.close();
    b.close();
  });

  it('interpolates the archive into a graph the sim can run, and reports bad input', { timeout: 60_000 }, async () => {
    testCore();
    const run = new SamplerRun();
    const t0 = performance.now();
    const archive = await sample(run, new SamplerSearch(GRAPH, 2), 2, 16);
    console.log(`16 rollouts of 0.5 s in wasm (one thread): ${((performance.now() - t0) / 1000).toFixed(2)} s`);
    run.close();
    expect(JSON.parse(archive).samples.length).toBeGreaterThan(0);
    const g = JSON.parse(interpolate_graph_json(GRAPH, archive, JSON.stringify({ height: 0.88 })));
    const y = g.nodes.find((n: { id: string }) => n.id === 'crouch').params.value[1];
    expect(y).not.toBe(-0.05);
    expect(Math.abs(y + 0.05)).toBeLessThan(0.3);
    expect(() => interpolate_graph_json(GRAPH, archive, '{"depth": 1}')).toThrow(/no objective "depth"/);
    expect(() => new SamplerSearch('{"format":"mnet-graph/1"}', 1)).toThrow(/no "sampling" section/);
    const empty = JSON.stringify({ ...JSON.parse(archive), samples: [] });
    expect(() => interpolate_graph_json(GRAPH, empty, '{"height": 0.88}')).toThrow(/no successes/);
  });

  it('replays the CLI-made archive of graphs/crouch.json in wasm: the same crouches (1 mm), not the same bits', { timeout: 60_000 }, () => {
    testCore();
    const read = (f: string) => readFileSync(fileURLToPath(new URL(`../../../graphs/${f}`, import.meta.url)), 'utf8');
    const graph = read('crouch.json');
    const archive = JSON.parse(read('crouch.archive.json'));
    const r = new Rollouts(graph);
    let [height, torque] = [0, 0];
    for (const s of archive.samples.slice(0, 6) as { params: number[]; descriptors: number[] }[]) {
      const o = JSON.parse(r.run_json(JSON.stringify(s.params)));
      height = Math.max(height, Math.abs(o.descriptors[0] - s.descriptors[0]));
      torque = Math.max(torque, Math.abs(o.descriptors[1] - s.descriptors[1]) / s.descriptors[1]);
    }
    r.free();
    console.log(`wasm vs native: pelvis height within ${height} m, mean torque within ${(100 * torque).toFixed(3)} %`);
    // measured on main of 15 Dec: heights to 4e-4 m, the mean torque (a sum over every
    // step, contacts included) to 5-7 %; a millimetre is a tenth of the objective's tolerance
    expect(height).toBeLessThan(1e-3);
    expect(torque).toBeLessThan(0.1);
  });
});
