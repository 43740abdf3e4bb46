#!/usr/bin/env node
// npm run profile [-- graphs/x.json ...]: where a physics step's time goes, per phase.
//   Builds mnet with rapier's stage timers (`--features profile`, in its own target folder
//   sim-core/target/profile so the ordinary build is left alone), runs `mnet profile` on each
//   graph (default: graphs/stand.json and graphs/walk.json) and prints a table per graph,
//   then the JSON of all of them on stdout.
//   PROFILE_SECONDS=10   sim seconds timed per graph (after 1 s of warm-up)
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { ROOT, SIM_CORE, fail, info, logToStderr, main, runOrFail, step } from './lib/util.mjs';

logToStderr();

const TARGET = path.join(SIM_CORE, 'target', 'profile');
const MNET = path.join(TARGET, 'release', 'mnet');

function table(graph, r) {
  const rows = [...r.phases.filter((p) => p.name !== 'rapier'), ...r.rapier_stages.map((p) => ({ ...p, name: `rapier: ${p.name}` }))];
  if (!r.rapier_stages.length) rows.push(r.phases.find((p) => p.name === 'rapier'));
  const lines = [
    `${graph}: ${r.steps_per_second.toFixed(0)} steps/s (${r.us_per_step.toFixed(1)} us per step; profiler on)`,
    ...rows.map((p) => `  ${p.name.padEnd(34)} ${p.us_per_step.toFixed(2).padStart(8)} us ${p.percent.toFixed(1).padStart(6)} %`),
    `  constraints/step ${r.constraints_per_step.toFixed(1)}, contact points/step ${r.contacts_per_step.toFixed(1)}, allocations/step ${r.allocations_per_step ?? 'not counted'}`,
    `  rapier alone (no gravity, no contacts): ${r.bare_rapier.with_motors_steps_per_second.toFixed(0)} steps/s with the servo motors, ${r.bare_rapier.without_motors_steps_per_second.toFixed(0)} without`,
  ];
  process.stderr.write(lines.join('\n') + '\n');
}

await main(async () => {
  const graphs = process.argv.slice(2).length ? process.argv.slice(2) : ['graphs/stand.json', 'graphs/walk.json'];
  const seconds = String(Number(process.env.PROFILE_SECONDS || 10));
  step('Build mnet with rapier\'s profiler (sim-core/target/profile)');
  runOrFail('cargo build --features profile', 'cargo', ['build', '--release', '--features', 'profile', '--bin', 'mnet', '--target-dir', TARGET], { cwd: SIM_CORE });
  const out = {};
  for (const g of graphs) {
    step(`Profile ${g}`);
    const args = ['profile', g, '--seconds', seconds, '--json'];
    info(`$ ${path.relative(ROOT, MNET)} ${args.join(' ')}`);
    const r = spawnSync(MNET, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
    if (r.status !== 0) fail(`mnet profile ${g} exited with ${r.status}: ${r.stdout.slice(0, 400)}`);
    out[g] = JSON.parse(r.stdout);
    table(g, out[g]);
  }
  process.stdout.write(JSON.stringify(out, null, 2) + '\n');
  return 0;
});
