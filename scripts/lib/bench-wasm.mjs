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

/** The median of numbers (the mean of the middle two for an even count). */
export const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

/**
 * Physics steps per second of `Sim.step_frames` on one graph, measured like `mnet bench`:
 * each run is a fresh Sim, warmed up for `warmupSeconds` of sim time, then `simSeconds` of
 * sim time are timed; the result is the median of `runs` runs. `name` labels it ("walk").
 * Before the runs, `jitWarmupSeconds` of wall time stepping a throwaway Sim (see below).
 */
export async function benchWasmSteps({ name, graphJson, physicsHz, animHz, warmupSeconds = 1, jitWarmupSeconds = 3, simSeconds = 10, runs = 5 }) {
  const { Sim } = await loadWasm();
  if (typeof Sim !== 'function') fail('web/src/wasm/sim_core.js does not export a Sim class');

  const fresh = () => {
    let sim;
    try {
      sim = new Sim(graphJson);
    } catch (e) {
      fail(`new Sim(graph) threw: ${e?.message ?? e}`);
    }
    if (typeof sim.step_frames !== 'function') fail('Sim has no step_frames(n) method');
    // The core's own rates when it reports them (they come from the graph's settings).
    if (typeof sim.physics_hz === 'function') physicsHz = sim.physics_hz();
    if (typeof sim.anim_hz === 'function') animHz = sim.anim_hz();
    sim.step_frames(Math.round(warmupSeconds * animHz));
    return sim;
  };

  // V8 runs new wasm code on its baseline compiler first and optimizes the hot functions
  // after a while (seconds of stepping): a throwaway sim steps that long first, so the
  // runs time the optimized code the editor's long-running worker uses
  const jit = fresh();
  for (const t0 = performance.now(); performance.now() - t0 < jitWarmupSeconds * 1000; ) jit.step_frames(10);
  jit.free?.();

  const rates = [];
  for (let i = 0; i < runs; i++) {
    const sim = fresh();
    const frames = Math.round(simSeconds * animHz);
    const t0 = performance.now();
    try {
      sim.step_frames(frames);
    } catch (e) {
      fail(`sim.step_frames(${frames}) threw: ${e?.message ?? e}`);
    }
    const wall = (performance.now() - t0) / 1000;
    sim.free?.();
    rates.push((frames * (physicsHz / animHz)) / wall);
    info(`wasm ${name} run ${i + 1}/${runs}: ${Math.round(rates[i])} steps/s`);
  }
  rates.sort((a, b) => a - b);
  const sps = median(rates);
  return {
    benchmark: name,
    anim_hz: animHz,
    physics_hz: physicsHz,
    runs,
    sim_seconds_per_run: simSeconds,
    warmup_seconds: warmupSeconds,
    jit_warmup_wall_seconds: jitWarmupSeconds,
    steps_per_second: sps,
    steps_per_second_runs: rates,
    real_time_factor: sps / physicsHz,
  };
}
