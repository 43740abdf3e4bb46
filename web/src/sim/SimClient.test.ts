/**
 * The UI side of the worker protocol: flow control (one tick in flight), loop state
 * following the worker's frames, errors. The worker here is a scripted stand-in for the
 * message channel only; the real worker and core are covered by the e2e tests.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import type { FrameMsg, FromWorker, ToWorker } from './protocol';
import { SimClient } from './SimClient';
import { Recorder } from '../export/recorder';

class FakeWorker {
  sent: ToWorker[] = [];
  onmessage: ((e: MessageEvent<FromWorker>) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  onmessageerror: (() => void) | null = null;
  postMessage(m: ToWorker) {
    this.sent.push(m);
  }
  terminate() {}
  emit(m: FromWorker) {
    this.onmessage?.({ data: m } as MessageEvent<FromWorker>);
  }
  ticks() {
    return this.sent.filter((m) => m.type === 'tick') as { type: 'tick'; id: number }[];
  }
}

let rafQueue: FrameRequestCallback[] = [];
const runRaf = (n = 1) => {
  for (let i = 0; i < n; i++) {
    const q = rafQueue;
    rafQueue = [];
    q.forEach((cb) => cb(0));
  }
};

beforeEach(() => {
  rafQueue = [];
  vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => rafQueue.push(cb));
  vi.stubGlobal('cancelAnimationFrame', () => {
    rafQueue = [];
  });
});
afterEach(() => vi.unstubAllGlobals());

const bodies = [{ name: 'pelvis', size: [0.3, 0.2, 0.2] as [number, number, number], side: 'center' as const }];
/** Frames at `times`: body 0 at x = t, watched port k.out = t. */
const batch = (times: number[]) => ({
  times: Float64Array.from(times),
  poses: new Float32Array(times.flatMap((t) => [t, 1, 0, 0, 0, 0, 1])),
  values: new Float32Array(times),
  clocks: new Float32Array(0),
});
/** A frame message; by default one frame, the current one, at `time`. */
const frame = (p: Partial<FrameMsg> = {}): FrameMsg => ({
  type: 'frame',
  seq: 1,
  reply: null,
  time: 0,
  sensors: null,
  controller: null,
  fell: false,
  playing: false,
  dropped: 0,
  frames: batch([p.time ?? 0]),
  ...p,
});

function started() {
  const w = new FakeWorker();
  const c = new SimClient('{"graph":1}', 'stand', () => w as unknown as Worker);
  c.start();
  w.emit({ type: 'ready', bodies, animHz: 60, layout: { watch: [{ node: 'k', port: 'out', type: 'scalar' }], clocks: [] }, character: '{}' });
  w.emit(frame());
  return { w, c };
}

describe('SimClient', () => {
  it('sends the graph on start and becomes ready', () => {
    const { w, c } = started();
    expect(w.sent[0]).toEqual({ type: 'init', graph: '{"graph":1}' });
    expect(c.getSnapshot().status).toBe('ready');
    expect(c.getSnapshot().bodies).toEqual(bodies);
    expect(c.latest?.poses[1]).toBe(1);
  });

  it('draws the last frame of a batch and shows its values, read from the one binary message', () => {
    const { w, c } = started();
    c.play();
    w.emit(frame({ seq: 2, time: 3 / 60, playing: true, frames: batch([1 / 60, 2 / 60, 3 / 60]) }));
    expect(Array.from(c.latest!.poses)).toEqual([Math.fround(3 / 60), 1, 0, 0, 0, 0, 1]);
    expect(c.valueOf('k.out')).toBeCloseTo(3 / 60, 6);
    expect(c.valueOf('nothing.out')).toBeUndefined();
  });

  it('keeps one tick in flight while playing', () => {
    const { w, c } = started();
    c.play();
    runRaf(5);
    expect(w.ticks()).toHaveLength(1); // no reply yet: no second tick
    const id = w.ticks()[0].id;
    w.emit(frame({ seq: 2, reply: id, time: 1 / 60, playing: true }));
    runRaf(1);
    expect(w.ticks()).toHaveLength(2);
    expect(c.getSnapshot().time).toBeCloseTo(1 / 60);
  });

  it('stops ticking when the worker reports it is paused, restarts when it plays again', () => {
    const { w, c } = started();
    c.play();
    runRaf(1);
    w.emit(frame({ seq: 2, reply: null, playing: false })); // e.g. the sim blew up
    runRaf(3);
    expect(w.ticks()).toHaveLength(1);
    expect(c.getSnapshot().playing).toBe(false);
    w.emit(frame({ seq: 3, reply: null, playing: true }));
    runRaf(1);
    expect(w.ticks()).toHaveLength(2);
  });

  it('does not drive the sim before it is ready or after a load error', () => {
    const w = new FakeWorker();
    const c = new SimClient('{}', 'stand', () => w as unknown as Worker);
    c.start();
    c.play();
    c.step();
    expect(w.sent.map((m) => m.type)).toEqual(['init']);
    w.emit({ type: 'error', stage: 'load', message: 'wasm failed' });
    expect(c.getSnapshot().status).toBe('error');
    expect(c.getSnapshot().errors[0]).toMatchObject({ stage: 'load', message: 'wasm failed' });
  });

  it('reports a missing graph without starting a worker', () => {
    const make = vi.fn();
    const c = new SimClient(null, 'stand', make);
    c.start();
    expect(make).not.toHaveBeenCalled();
    expect(c.getSnapshot().errors[0].message).toMatch(/graphs\/stand\.json/);
  });

  it('rejects a pose buffer that does not match the bodies', () => {
    const { w, c } = started();
    w.emit(frame({ seq: 2, frames: { ...batch([0]), poses: new Float32Array(3) } }));
    expect(c.latest?.seq).toBe(1);
    expect(c.getSnapshot().errors.at(-1)?.message).toMatch(/3 floats, expected 1 bodies/);
  });

  it('a rejected graph keeps the running character; a blow-up pauses; reset clears it', () => {
    const { w, c } = started();
    c.loadGraph('{"bad":1}', 'broken');
    w.emit({ type: 'error', stage: 'graph', message: 'unknown node type' });
    expect(c.getSnapshot().status).toBe('ready');
    expect(c.getSnapshot().graphName).toBe('stand');
    expect(c.getSnapshot().refused).toBe('unknown node type'); // the session shows it as the graph's error
    w.emit({ type: 'error', stage: 'step', message: 'NaN in torso' });
    expect(c.getSnapshot().playing).toBe(false);
    c.reset();
    expect(c.getSnapshot().errors.map((e) => e.stage)).toEqual(['graph']);
    c.loadGraph('{"good":1}', 'fixed');
    w.emit({ type: 'graph-loaded', bodies, animHz: 60, layout: { watch: [], clocks: [] }, character: '{}' });
    expect(c.getSnapshot().refused).toBeNull();
  });

  it('does not publish a new snapshot for a tick that changed nothing', () => {
    const { w, c } = started();
    c.play();
    w.emit(frame({ seq: 2, time: 0.5, playing: true }));
    const snap = c.getSnapshot();
    w.emit(frame({ seq: 3, time: 0.5, playing: true }));
    expect(c.getSnapshot()).toBe(snap);
    expect(c.latest?.seq).toBe(3);
  });

  it('keeps the frames of every batch, scrubs through them and records them once each', () => {
    const { w, c } = started();
    const rec = new Recorder(c);
    rec.start();
    w.emit(frame({ seq: 2, time: 0.05, playing: true, frames: batch([1 / 60, 2 / 60, 3 / 60]) }));
    // a pause posts the current frame again: kept once, recorded once
    w.emit(frame({ seq: 3, time: 0.05, playing: false, frames: batch([3 / 60]) }));
    // the frame at 0 the worker posted on start, then the three stepped
    expect(c.timeline.length).toBe(4);
    expect(rec.getState()).toMatchObject({ recording: true, frames: 4 });
    c.scrubTo(1 / 60);
    expect(c.getSnapshot().scrub).toBeCloseTo(1 / 60, 9);
    expect(c.shown()!.poses[0]).toBeCloseTo(1 / 60, 6);
    expect(c.valueOf('k.out')).toBeCloseTo(1 / 60, 6);
    c.live();
    expect(c.shown()!.poses).toBe(c.latest!.poses);
    // a reset starts the kept frames over and ends the take
    w.emit(frame({ seq: 4, time: 0, frames: batch([0]) }));
    expect(c.timeline.length).toBe(1);
    expect(rec.getState().recording).toBe(false);
    const clip = rec.clip();
    // the fake worker sent no character file: the clip says so instead of exporting nothing
    expect('error' in clip && clip.error).toMatch(/character/);
  });

  describe('the watchdog', () => {
    beforeEach(() => vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'setInterval', 'clearInterval', 'performance'] }));
    afterEach(() => vi.useRealTimers());

    function twoWorkers() {
      const workers = [new FakeWorker(), new FakeWorker()];
      let made = 0;
      const c = new SimClient('{"graph":1}', 'stand', () => workers[made++] as unknown as Worker);
      c.start();
      workers[0].emit({ type: 'ready', bodies, animHz: 60, layout: { watch: [], clocks: [] }, character: '{}' });
      return { c, workers, made: () => made };
    }
    const pings = (w: FakeWorker) => w.sent.filter((m) => m.type === 'ping') as { type: 'ping'; id: number }[];

    it('a worker that answers its pings is left alone', () => {
      const { c, workers, made } = twoWorkers();
      for (let i = 0; i < 20; i++) {
        c.play();
        vi.advanceTimersByTime(1000);
        for (const p of pings(workers[0])) workers[0].emit({ type: 'pong', id: p.id });
      }
      expect(pings(workers[0]).length).toBeGreaterThan(10);
      expect(made()).toBe(1);
      expect(c.getSnapshot().errors).toEqual([]);
    });

    it('a worker silent for more than 5 s is replaced by a new one running the last accepted graph', async () => {
      const { c, workers, made } = twoWorkers();
      const terminated = vi.spyOn(workers[0], 'terminate');
      void c.checkGraph('{"graph":2}', true);
      workers[0].emit({ type: 'graph-loaded', bodies, animHz: 60, layout: { watch: [], clocks: [] }, character: '{}' });
      const never = c.checkGraph('{"graph":3}', true); // never answered
      c.play();
      vi.advanceTimersByTime(5500);
      expect(made()).toBe(1);
      vi.advanceTimersByTime(1500); // the ping went at 1 s: unanswered at 7 s
      expect(terminated).toHaveBeenCalled();
      expect(made()).toBe(2);
      expect(workers[1].sent[0]).toEqual({ type: 'init', graph: '{"graph":2}' });
      expect(c.getSnapshot().status).toBe('loading');
      await expect(never).resolves.toEqual({ restarted: true }); // the session asks the new worker again
      expect(c.getSnapshot().errors.at(-1)).toMatchObject({ stage: 'crash', message: expect.stringMatching(/did not answer for 6\.0 s\. A new simulation was started/) });
      // the old worker's late words are not listened to
      workers[0].emit({ type: 'error', stage: 'step', message: 'late' });
      expect(c.getSnapshot().errors.some((e) => e.message === 'late')).toBe(false);
      workers[1].emit({ type: 'ready', bodies, animHz: 60, layout: { watch: [], clocks: [] }, character: '{}' });
      expect(c.getSnapshot().status).toBe('ready');
      expect(c.getSnapshot().errors.at(-1)?.stage).toBe('crash'); // still said
    });

    it('a trap in the core restarts the worker at once', () => {
      const { c, workers, made } = twoWorkers();
      workers[0].emit({ type: 'error', stage: 'crash', message: 'RuntimeError: unreachable', fatal: true });
      expect(made()).toBe(2);
      expect(c.getSnapshot().errors.at(-1)?.message).toMatch(/^the simulation core crashed \(RuntimeError: unreachable\)\. A new simulation/);
    });

    it('a check comes back as the core\'s report; a refused swap does not become the graph a restart runs', async () => {
      const { c, workers } = twoWorkers();
      const check = c.checkGraph('{"bad":1}', true);
      const sent = workers[0].sent.at(-1) as { type: 'check'; id: number };
      expect(sent).toMatchObject({ type: 'check', graph: '{"bad":1}', swap: true });
      const report = JSON.stringify({ ok: false, errors: [{ message: 'unknown node type', node: 'x' }] });
      workers[0].emit({ type: 'report', id: sent.id, report });
      await expect(check).resolves.toEqual({ report });
      workers[0].emit({ type: 'error', stage: 'crash', message: 'trap', fatal: true });
      expect(workers[1].sent[0]).toEqual({ type: 'init', graph: '{"graph":1}' });
    });
  });
});
