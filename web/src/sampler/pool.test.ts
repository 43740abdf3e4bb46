/**
 * The warm rollout pool with workers that run the real wasm core in this thread (the
 * RolloutHost that rollout.worker.ts runs, answering on a later task in a random order).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { testCore } from '../document/testCore';
import { Rollouts } from '../wasm/sim_core.js';
import { WorkerPool } from './pool';
import { RolloutHost } from './rolloutHost';
import type { FromRolloutWorker, ToRolloutWorker } from './protocol';

testCore();
const fixture = JSON.parse(
  readFileSync(fileURLToPath(new URL('../../../sim-core/tests/fixtures/crouch-sampling.json', import.meta.url)), 'utf8'),
);
fixture.sampling.rollout.seconds = 0.3;
const GRAPH = JSON.stringify(fixture);

class ThreadWorker {
  static made = 0;
  onmessage: ((e: MessageEvent<FromRolloutWorker>) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  graphs = 0;
  terminated = false;
  private host = new RolloutHost();
  constructor() {
    ThreadWorker.made++;
  }
  postMessage(msg: ToRolloutWorker): void {
    if (msg.type === 'graph') this.graphs++;
    const reply = this.host.handle(msg);
    if (reply) setTimeout(() => !this.terminated && this.onmessage?.({ data: reply } as MessageEvent<FromRolloutWorker>), Math.random() * 3);
  }
  terminate(): void {
    this.terminated = true;
  }
}

function pool(size: number): { pool: WorkerPool; workers: ThreadWorker[] } {
  const workers: ThreadWorker[] = [];
  const p = new WorkerPool(size, () => {
    const w = new ThreadWorker();
    workers.push(w);
    return w as unknown as Worker;
  });
  return { pool: p, workers };
}

const params = (i: number) => fixture.sampling.points.map((_: unknown, k: number) => 0.01 * ((i + k) % 5));

describe('WorkerPool', () => {
  it('keeps its workers from one run to the next and gives what the core gives', async () => {
    const { pool: p, workers } = pool(2);
    p.load(GRAPH);
    const direct = new Rollouts(GRAPH);
    for (let run = 0; run < 2; run++) {
      const lease = p.lease();
      const got = await Promise.all([0, 1, 2, 3, 4].map((i) => lease.run(params(i))));
      expect(got).toEqual([0, 1, 2, 3, 4].map((i) => direct.run_json(JSON.stringify(params(i)))));
      lease.dispose();
    }
    direct.free();
    expect(workers.length).toBe(2);
    // the same graph twice is built once per worker
    p.load(GRAPH);
    expect(workers.map((w) => w.graphs)).toEqual([1, 1]);
    p.dispose();
    expect(workers.every((w) => w.terminated)).toBe(true);
  });

  it('cancels a closed run, and the next run gets every worker back', async () => {
    const { pool: p, workers } = pool(2);
    p.load(GRAPH);
    const first = p.lease();
    const pending = [0, 1, 2, 3, 4, 5].map((i) => first.run(params(i)).then(() => 'done', (e: Error) => e.message));
    first.dispose();
    expect(new Set(await Promise.all(pending))).toEqual(new Set(['the sampler run was closed']));
    const second = p.lease();
    const got = await Promise.all([0, 1, 2, 3].map((i) => second.run(params(i))));
    expect(got.every((j) => JSON.parse(j) && true)).toBe(true);
    expect(workers.length).toBe(2);
    p.dispose();
  });

  it('says why a graph was refused, and takes a good one after it', async () => {
    const { pool: p } = pool(1);
    const bad = structuredClone(fixture);
    bad.nodes[0].type = 'no_such_node';
    p.load(JSON.stringify(bad));
    const err = await p.lease().run([0]).then(() => null, (e: Error) => e.message);
    expect(err).toContain('no_such_node');
    p.load(GRAPH);
    await expect(p.lease().run(params(0))).resolves.toContain('{');
    p.dispose();
  });

  it('grows and shrinks to the asked size, within its limit', () => {
    const { pool: p, workers } = pool(1);
    p.resize(3);
    expect(p.size).toBe(3);
    p.resize(1);
    expect(p.size).toBe(1);
    expect(workers.filter((w) => w.terminated).length).toBe(2);
    p.resize(1e9);
    expect(p.size).toBe(64);
    p.resize(Number.NaN);
    expect(p.size).toBe(1);
    p.dispose();
  });

  it('replaces a worker that failed and fails only the rollout it ran', async () => {
    const { pool: p, workers } = pool(1);
    p.load(GRAPH);
    const lease = p.lease();
    const lost = lease.run(params(0)).then(() => null, (e: Error) => e.message);
    workers[0].terminated = true; // its answer never comes
    workers[0].onerror?.({ message: 'out of memory' } as ErrorEvent);
    expect(await lost).toBe('out of memory');
    expect(p.size).toBe(1);
    expect(workers.length).toBe(2);
    await expect(lease.run(params(1))).resolves.toContain('{');
    p.dispose();
  });
});
