// Child process of bench-runtime.mjs: the walk through the runtime package's public API
// (createSimulation + step(1/60) a frame, as a game calls it), timed in a fresh Node.
//   node scripts/lib/bench-runtime-steps.mjs <package dist/index.js> <graph.json> <simSeconds> <runs>
// Prints one JSON object.
import fs from 'node:fs';
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';

const [entry, graphFile, simSeconds, runs] = process.argv.slice(2);
const { createSimulation } = await import(pathToFileURL(entry).href);
const graph = fs.readFileSync(graphFile, 'utf8');

const t0 = performance.now();
const first = await createSimulation({ graph });
const startMs = performance.now() - t0; // unpack + compile + instantiate the wasm, build the world

// As bench-wasm.mjs: 3 s of wall time on a throwaway sim so V8 has optimized the wasm.
for (const t = performance.now(); performance.now() - t < 3000; ) first.step(10 / 60);
first.dispose();

const rates = [];
for (let i = 0; i < Number(runs); i++) {
  const sim = await createSimulation({ graph });
  sim.step(1); // the same 1 s warm-up of sim time as every steps/s figure
  const frames = Math.round(Number(simSeconds) * sim.animationHz);
  const t = performance.now();
  for (let f = 0; f < frames; f++) sim.step(1 / sim.animationHz);
  const wall = (performance.now() - t) / 1000;
  rates.push((frames * (sim.physicsHz / sim.animationHz)) / wall);
  if (sim.fell) throw new Error('the walk fell during the benchmark');
  sim.dispose();
}
rates.sort((a, b) => a - b);
const m = rates.length >> 1;
const median = rates.length % 2 ? rates[m] : (rates[m - 1] + rates[m]) / 2;
console.log(JSON.stringify({ first_simulation_ms: Math.round(startMs), steps_per_second: median, steps_per_second_runs: rates, real_time_factor: median / 1200, node: process.version }));
