// Native steps per second of one graph: what `mnet bench <graph> --json` prints.
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { ROOT, fail, info } from './util.mjs';
import { MNET } from './steps.mjs';

/** The last JSON object printed on stdout (the CLI may log lines before it). */
export function parseJsonOutput(text) {
  try {
    return JSON.parse(text);
  } catch {
    for (const l of text.trim().split('\n').reverse()) {
      if (!l.trim().startsWith('{')) continue;
      try {
        return JSON.parse(l);
      } catch {
        /* keep looking */
      }
    }
  }
  return null;
}

/** `mnet bench <graph> --json`: steps per second (median of `runs`), as the core reports it; `bin`: another mnet build. */
export function benchNativeSteps({ graph, simSeconds, runs, bin = MNET }) {
  const args = ['bench', graph, '--json', '--seconds', String(simSeconds), '--runs', String(runs)];
  info(`$ ${path.relative(ROOT, bin)} ${args.join(' ')}`);
  const r = spawnSync(bin, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  if (r.error) fail(`could not run mnet: ${r.error.message}`);
  const out = parseJsonOutput(r.stdout);
  if (r.status !== 0) fail(`mnet bench ${graph} exited with ${r.status}: ${out?.error ?? r.stdout.slice(0, 300)}`);
  if (!out || typeof out.steps_per_second !== 'number') fail(`mnet bench ${graph} --json printed no JSON with steps_per_second:\n${r.stdout.slice(0, 500)}`);
  info(`native ${out.benchmark}: ${Math.round(out.steps_per_second)} steps/s (median of ${out.runs})`);
  return out;
}
