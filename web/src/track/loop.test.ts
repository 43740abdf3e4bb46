/**
 * The tracking pool's loop against the real wasm core in Node: each replica is the
 * TrackHost that track.worker.ts runs (the real `Tracker`), answering on a later task after
 * a random delay, so the ranges come back out of order. Two workers' split must give the
 * same progress and the same graph as one.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { testCore } from '../document/testCore';
import { ChannelReplica, type Port } from './channel';
import { joinCosts, splitRanges, track, type Clip } from './loop';
import type { FromTrackWorker, Step, ToTrackWorker } from './protocol';
import { TrackRun } from './run';
import { TrackHost } from './trackHost';

const CMU = fileURLToPath(new URL('../../../public/mocap/cmu-131_01-start-walk-stop.bvh', import.meta.url));

/** The shipped clip's first `frames` frames (its hierarchy as it is). */
function shortClip(text: string, frames: number): string {
  const lines = text.split(/\r?\n/);
  const at = lines.findIndex((l) => /^\s*Frames:/.test(l));
  return [...lines.slice(0, at), `Frames: ${frames}`, lines[at + 1], ...lines.slice(at + 2, at + 2 + frames)].join('\n') + '\n';
}

const BVH = shortClip(readFileSync(CMU, 'utf8'), 30);
const CLIP: Clip = { bvh: BVH, name: 'walk-start', options: JSON.stringify({ samples: 8, keep: 2, seed: 3 }) };

/** A worker in this thread: the real host, its answers a few ms later. */
class ThreadPort implements Port {
  onmessage: ((e: MessageEvent<FromTrackWorker>) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  terminated = false;
  private host = new TrackHost();
  postMessage(msg: ToTrackWorker): void {
    const reply = this.host.handle(msg);
    setTimeout(() => !this.terminated && this.onmessage?.({ data: reply } as MessageEvent<FromTrackWorker>), Math.random() * 3);
  }
  terminate(): void {
    this.terminated = true;
    this.host.free();
  }
}

async function trackWith(workers: number): Promise<{ steps: Step[]; graph: string; poses: Float32Array; animHz: number }> {
  const replicas = Array.from({ length: workers }, () => new ChannelReplica(new ThreadPort()));
  const steps: Step[] = [];
  await track(replicas, CLIP, (s) => steps.push(s));
  const r = await replicas[workers - 1].result();
  replicas.forEach((x) => x.end());
  return { steps, graph: r.graph, poses: r.poses, animHz: r.animHz };
}

describe('splitRanges', () => {
  it('covers 0..n in order, one range per part, as even as can be', () => {
    expect(splitRanges(10, 3)).toEqual([[0, 4], [4, 7], [7, 10]]);
    expect(splitRanges(8, 1)).toEqual([[0, 8]]);
    expect(splitRanges(2, 4)).toEqual([[0, 1], [1, 2]]);
    expect(Array.from(joinCosts([new Float64Array([1, 2]), new Float64Array([3])]))).toEqual([1, 2, 3]);
  });
});

describe('track (real wasm Tracker)', () => {
  it('two workers give the same progress and graph as one; the ghost fits the bodies', { timeout: 120_000 }, async () => {
    testCore();
    const one = await trackWith(1);
    const two = await trackWith(2);
    const last = one.steps[one.steps.length - 1].progress;
    expect(last.done).toBe(true);
    expect(last.windows).toBeGreaterThan(1);
    expect(one.steps.length).toBe(last.window + 1); // the start and one step per window
    expect(last.rollouts).toBeGreaterThan(8 * last.window - 1);
    expect(JSON.stringify(two.steps)).toBe(JSON.stringify(one.steps));
    expect(two.graph).toBe(one.graph);
    expect(JSON.parse(one.graph).format).toBe('mnet-graph/2');
    // frames x bodies x 7; the humanoid's bodies, the clip's frames at its rate
    expect(one.animHz).toBeGreaterThan(0);
    expect(one.poses.length % 7).toBe(0);
    expect(Array.from(two.poses)).toEqual(Array.from(one.poses));
  });

  it('a clip the core refuses fails with its message; a cancel ends the workers and keeps nothing', { timeout: 60_000 }, async () => {
    testCore();
    const ports: ThreadPort[] = [];
    const run = new TrackRun(() => {
      const p = new ThreadPort();
      ports.push(p);
      return p;
    });
    await run.start({ ...CLIP, options: JSON.stringify({ samples: 4 }) }, 2);
    expect(run.state.getState().status).toBe('failed');
    expect(run.state.getState().error).toMatch(/samples/);
    expect(ports.every((p) => p.terminated)).toBe(true);

    await run.start({ ...CLIP, bvh: 'HIERARCHY\nnot a clip' }, 1);
    expect(run.state.getState().status).toBe('failed');
    expect(run.state.getState().error).toBeTruthy();

    const going = run.start(CLIP, 2);
    await new Promise<void>((resolve) => {
      const off = run.state.subscribe((s) => {
        if ((s.progress?.window ?? 0) >= 1) {
          off();
          resolve();
        }
      });
    });
    run.cancel();
    await going;
    const s = run.state.getState();
    expect(s.status).toBe('cancelled');
    expect(s.result).toBeNull();
    expect(ports.every((p) => p.terminated)).toBe(true);
  });
});
