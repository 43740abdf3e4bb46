// The static mnet (musl, the container image's) against the glibc build: physics steps per
// second (one thread) and sampler rollouts per second on every core, where musl's allocator
// could cost most (threads allocating at once). The two builds alternate run by run, so a
// change in the machine's load falls on both alike.
import os from 'node:os';
import { info } from './util.mjs';
import { MNET, MNET_STATIC } from './steps.mjs';
import { nativeRate, samplerGraph } from './bench-sampler.mjs';
import { benchNativeSteps } from './bench-native.mjs';
import { median } from './bench-wasm.mjs';

/** One run of the built-in stand graph (what `mnet bench` times without a graph). */
const stepsPerSecond = (bin, seconds) => benchNativeSteps({ graph: 'graphs/stand.json', simSeconds: seconds, runs: 1, bin }).steps_per_second;

/** Medians over `runs` alternating runs of each build; `static_over_glibc` > 1: the static one is faster. */
export function benchStatic({ simSeconds, runs, budget }) {
  const graph = samplerGraph();
  const cores = os.availableParallelism?.() ?? os.cpus().length;
  const builds = { glibc: MNET, static: MNET_STATIC };
  const steps = { glibc: [], static: [] };
  const rollouts = { glibc: [], static: [] };
  for (let i = 0; i < runs; i++) {
    for (const [k, bin] of Object.entries(builds)) {
      steps[k].push(stepsPerSecond(bin, simSeconds));
      rollouts[k].push(nativeRate(graph, cores, budget, bin).rollouts_per_second);
    }
  }
  const m = (o) => ({ glibc: median(o.glibc), static: median(o.static), static_over_glibc: +(median(o.static) / median(o.glibc)).toFixed(3) });
  const out = { runs, steps_per_second: m(steps), sampler: { graph, rollouts: budget, workers: cores, rollouts_per_second: m(rollouts) } };
  info(`static/glibc: steps ${out.steps_per_second.static_over_glibc}, rollouts ${out.sampler.rollouts_per_second.static_over_glibc}`);
  return out;
}
