#!/usr/bin/env node
// How a graph fares on every shipped world (docs/world-format.md, "Measured"): `mnet run
// <graph> --world worlds/<name>.json --seconds S --record`, then from the recording whether
// and when the COM got across (past the world's `crossAt`, scripts/build-worlds.mjs) before
// any fall, how far it got before falling (the COM's z), the distance at the end and the
// fall. Markdown on stdout, progress on stderr:
//   node scripts/measure-worlds.mjs [graphs/walk.json] [--seconds 20] [--variants]
// --variants runs the worlds like the shipped ones that are not shipped (other slopes,
// risers, treads and rubble; `variants()` in scripts/build-worlds.mjs) instead.
// Needs sim-core/target/release/mnet (cargo build --release in sim-core).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, fail, log, logToStderr, main, step } from './lib/util.mjs';
import { MNET } from './lib/steps.mjs';
import { variants, worlds } from './build-worlds.mjs';

logToStderr();

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  if (i < 0) return fallback;
  const v = Number(process.argv[i + 1]);
  if (!Number.isFinite(v) || v <= 0) fail(`--${name} needs a positive number, got "${process.argv[i + 1]}"`);
  return v;
}

/** One run on one world (a shipped one from its file in worlds/, a variant from a file
 *  written to `dir`): the report and the COM track of the recording. */
function run(graph, world, shipped, seconds, dir) {
  const rec = path.join(dir, `${world.name}.rec.json`);
  const file = path.join(shipped ? path.join(ROOT, 'worlds') : dir, `${world.name}.json`);
  if (!shipped) fs.writeFileSync(file, JSON.stringify(world));
  const args = ['run', graph, '--seconds', String(seconds), '--world', file, '--record', rec, '--json'];
  const r = spawnSync(MNET, args, { cwd: ROOT, encoding: 'utf8', maxBuffer: 64 << 20 });
  if (r.error) fail(`cannot run ${path.relative(ROOT, MNET)}: ${r.error.message} (cargo build --release in sim-core first)`);
  let report;
  try {
    report = JSON.parse(r.stdout);
  } catch {
    fail(`mnet ${args.join(' ')} printed no JSON (exit ${r.status}): ${r.stderr.trim()}`);
  }
  if (r.status !== 0) fail(`mnet ${args.join(' ')} failed: ${report.error ?? r.stderr.trim()}`);
  const recording = JSON.parse(fs.readFileSync(rec, 'utf8'));
  const names = recording.bodies.map((b) => (typeof b === 'string' ? b : b.name));
  const feet = ['left_foot', 'right_foot'].map((n) => names.indexOf(n));
  const frames = recording.frames.map((f) => ({
    time: f.time,
    com: f.com,
    feet: feet.map((i) => f.poses.slice(i * 7, i * 7 + 3)),
  }));
  return { report, frames };
}

const fmt = (v, d = 2) => (v === null || v === undefined ? '–' : Number(v).toFixed(d));

await main(() => {
  const graph = process.argv.slice(2).find((a, i, all) => !a.startsWith('--') && all[i - 1] !== '--seconds') ?? 'graphs/walk.json';
  const seconds = option('seconds', 20);
  if (!fs.existsSync(MNET)) fail(`${path.relative(ROOT, MNET)} is missing: cargo build --release in sim-core first`);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mnet-worlds-'));
  const rows = [];
  try {
    const shipped = !process.argv.includes('--variants');
    const list = shipped ? worlds() : variants();
    for (const { world, crossAt, stayOn } of list) {
      step(`${graph} on ${world.name}`);
      const { report, frames } = run(path.resolve(ROOT, graph), world, shipped, seconds, dir);
      const fall = report.fell ? report.fall_time : null;
      const start = frames[0].com[2];
      // A foot beside the beam (on the ground, between its ends) is off it: not across.
      const off =
        stayOn &&
        frames.find(
          (f) => (fall === null || f.time < fall) && f.feet.some(([, y, z]) => z > stayOn.from && z < stayOn.to && y < stayOn.footAbove),
        );
      const end = off ? off.time : fall;
      const across = frames.find((f) => f.com[2] >= crossAt && (end === null || f.time <= end));
      const before = frames.filter((f) => fall === null || f.time <= fall);
      const farthest = Math.max(...before.map((f) => f.com[2])) - start;
      rows.push(
        `| \`${world.name}\` | ${across ? 'yes' : 'no'} | ${across ? fmt(across.time, 1) : '–'} | ${fmt(crossAt - start, 1)} | ${fmt(farthest)} | ${fmt(report.distance_m)} | ${fall === null ? 'no' : `at ${fmt(fall, 1)} s`}${off ? `; stepped off at ${fmt(off.time, 1)} s` : ''} |`,
      );
    }
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
  const which = process.argv.includes('--variants') ? ['world like the shipped ones', ' --variants'] : ['shipped world', ''];
  console.log(`\`${graph}\`, ${seconds} s on each ${which[0]} (\`node scripts/measure-worlds.mjs ${graph} --seconds ${seconds}${which[1]}\`):\n`);
  console.log('| world | crossed | time to cross (s) | to cross (m) | farthest before a fall (m) | COM distance at the end (m) | fell |');
  console.log('|---|---|---|---|---|---|---|');
  for (const r of rows) console.log(r);
  log('');
});
