// The wasm build (web/src/wasm, what the worker runs) timed in Node.
import fs from 'node:fs';
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';
import { fail, info } from './util.mjs';
import { WASM_BG, WASM_JS } from './steps.mjs';

let wasmModule = null;

/** Load web/src/wasm once (wasm-bindgen --target web output; initSync works in Node). */
export async function loadWasm() {
  if (wasmModule) return wasmModule;
  if (!fs.existsSync(WASM_JS) || !fs.existsSync(WASM_BG)) fail('web/src/wasm is missing: the wasm build did not run?');
  const mod = await import(pathToFileURL(WASM_JS).href);
  if (typeof mod.initSync !== 'function') fail('web/src/wasm/sim_core.js has no initSync: was it built with wasm-bindgen --target web?');
  mod.initSync({ module: fs.readFileSync(WASM_BG) });
  wasmModule = mod;
  return mod;
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

/**
 * Physics steps per second of `Sim.step_frames` on one graph.
 * Each run is a fresh Sim, warmed up for `warmupSeconds` of sim time, then timed for about
 * `runSeconds` of wall time; the result is the median of `runs` runs.
 */
export async function benchWasmSteps({ graphJson, physicsHz, animHz, warmupSeconds = 2, runSeconds = 1, runs = 5 }) {
  const { Sim } = await loadWasm();
  if (typeof Sim !== 'function') fail('web/src/wasm/sim_core.js does not export a Sim class');
  const stepsPerFrame = physicsHz / animHz;
  const warmupFrames = Math.round(warmupSeconds * animHz);

  const fresh = () => {
    let sim;
    try {
      sim = new Sim(graphJson);
    } catch (e) {
      fail(`new Sim(graph) threw: ${e?.message ?? e}`);
    }
    if (typeof sim.step_frames !== 'function') fail('Sim has no step_frames(n) method');
    sim.step_frames(warmupFrames);
    return sim;
  };

  // Calibrate: how many frames take about runSeconds of wall time?
  const cal = fresh();
  let frames = 0;
  const c0 = performance.now();
  while (performance.now() - c0 < 300) {
    cal.step_frames(5);
    frames += 5;
  }
  const framesPerSecond = frames / ((performance.now() - c0) / 1000);
  cal.free?.();
  const framesPerRun = Math.max(10, Math.round(framesPerSecond * runSeconds));
  info(`wasm: ${runs} runs of ${framesPerRun} frames (${(framesPerRun / animHz).toFixed(1)} s of sim each) after ${warmupSeconds} s warm-up`);

  const rates = [];
  for (let i = 0; i < runs; i++) {
    const sim = fresh();
    const t0 = performance.now();
    sim.step_frames(framesPerRun);
    const wall = (performance.now() - t0) / 1000;
    sim.free?.();
    rates.push((framesPerRun * stepsPerFrame) / wall);
  }
  const sps = median(rates);
  return {
    steps_per_second: Math.round(sps),
    realtime_factor: +(sps / physicsHz).toFixed(2),
    runs: rates.map(Math.round),
    frames_per_run: framesPerRun,
    warmup_frames: warmupFrames,
  };
}
