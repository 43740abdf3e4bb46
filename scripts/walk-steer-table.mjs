#!/usr/bin/env node
// Measures graphs/walk-steer.json through the native CLI (`mnet run --input / --inputs
// --record`): speed tracking at several desired speeds (mean COM speed from 5 s to the end
// of a 20 s run, so the start from rest is left out) and a quarter turn (turn_rate held
// for the time a 90-degree turn takes at it, then 0), reporting the heading reached and
// when it came within 10 degrees of 90, and a figure of eight (a full circle turning left,
// then one turning right, at the same rate), reporting whether it fell, how far the walk
// ended from where the eight began, and that it crossed its own path. Prints markdown
// tables (docs/physics.md).
//   node scripts/walk-steer-table.mjs   (after cargo build --release in sim-core/)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { MNET } from './lib/steps.mjs';
import { ROOT, log, main } from './lib/util.mjs';

const GRAPH = path.join(ROOT, 'graphs', 'walk-steer.json');
const SPEEDS = [0.3, 0.5, 1.0, 1.5];
const SECONDS = 20;
const FROM = 5;
/** The turn: starts at TURN_AT s, at TURN_RATE rad/s until the desired heading is 90 degrees. */
const TURN_AT = 5;
const TURN_RATE = 0.55;

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mnet-steer-'));

/** `mnet run` of the graph with extra args; the report and the recording. */
function run(name, args, seconds = SECONDS) {
  const rec = path.join(dir, `${name}.json`);
  const report = JSON.parse(execFileSync(MNET, ['run', GRAPH, '--seconds', String(seconds), '--record', rec, '--json', ...args], { encoding: 'utf8', maxBuffer: 64 << 20 }));
  return { report, rec: JSON.parse(fs.readFileSync(rec, 'utf8')) };
}

/** The pelvis heading (rad, left +, 0 faces +z) of a recorded frame. */
function heading(rec, frame) {
  const i = rec.bodies.indexOf('pelvis') * 7;
  const [x, y, z, w] = frame.poses.slice(i + 3, i + 7);
  return Math.atan2(2 * (x * z + w * y), 1 - 2 * (x * x + y * y));
}

/** Mean horizontal COM speed between two times (m/s). */
function meanSpeed(rec, t0, t1) {
  const at = (t) => rec.frames[Math.round(t * rec.anim_hz)].com;
  const [a, b] = [at(t0), at(t1)];
  return Math.hypot(b[0] - a[0], b[2] - a[2]) / (t1 - t0);
}

const deg = (r) => (r * 180) / Math.PI;

await main(() => {
  log(`| desired speed (m/s) | fell | mean COM speed ${FROM}-${SECONDS} s (m/s) | error |`);
  log('|---|---|---|---|');
  for (const v of SPEEDS) {
    const { report, rec } = run(`speed-${v}`, ['--input', `speed=${v}`]);
    const s = report.fell ? null : meanSpeed(rec, FROM, SECONDS);
    log(`| ${v} | ${report.fell ? `yes, at ${report.fall_time.toFixed(1)} s` : 'no'} | ${s === null ? '–' : s.toFixed(3)} | ${s === null ? '–' : `${(((s - v) / v) * 100).toFixed(1)} %`} |`);
  }
  const hold = Math.PI / 2 / TURN_RATE;
  const keys = [
    { t: TURN_AT, name: 'turn_rate', value: TURN_RATE },
    { t: TURN_AT + hold, name: 'turn_rate', value: 0 },
  ];
  const file = path.join(dir, 'turn.json');
  fs.writeFileSync(file, JSON.stringify({ format: 'mnet-inputs/1', keys }));
  const { report, rec } = run('turn', ['--inputs', file]);
  const h0 = heading(rec, rec.frames[Math.round(TURN_AT * rec.anim_hz)]);
  const turned = rec.frames.map((f) => ({ t: f.time, d: deg(heading(rec, f) - h0) }));
  const within = turned.find((f) => f.t >= TURN_AT && Math.abs(f.d - 90) <= 10);
  const end = turned[turned.length - 1];
  log('');
  log(`| turn | fell | heading change at ${(TURN_AT + 3).toFixed(0)} s (deg) | first within 10 deg of 90 | heading change at ${SECONDS} s (deg) |`);
  log('|---|---|---|---|---|');
  const at3 = turned[Math.round((TURN_AT + 3) * rec.anim_hz)];
  log(
    `| turn_rate ${TURN_RATE} rad/s from ${TURN_AT} s for ${hold.toFixed(2)} s | ${report.fell ? `yes, at ${report.fall_time.toFixed(1)} s` : 'no'} | ${at3.d.toFixed(1)} | ${within ? `${(within.t - TURN_AT).toFixed(2)} s after the start` : 'never'} | ${end.d.toFixed(1)} |`,
  );
  eight();
  fs.rmSync(dir, { recursive: true, force: true });
});

/** Do two horizontal segments [a, b] and [c, d] (x, z) cross? */
function crosses(a, b, c, d) {
  const side = (p, q, r) => Math.sign((q[0] - p[0]) * (r[2] - p[2]) - (q[2] - p[2]) * (r[0] - p[0]));
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

/** The figure of eight: a full left circle from TURN_AT, then a full right one, then straight. */
function eight() {
  const circle = (2 * Math.PI) / TURN_RATE;
  const end = TURN_AT + 2 * circle;
  const keys = [
    { t: TURN_AT, name: 'turn_rate', value: TURN_RATE },
    { t: TURN_AT + circle, name: 'turn_rate', value: -TURN_RATE },
    { t: end, name: 'turn_rate', value: 0 },
  ];
  const file = path.join(dir, 'eight.json');
  fs.writeFileSync(file, JSON.stringify({ format: 'mnet-inputs/1', keys }));
  const { report, rec } = run('eight', ['--inputs', file], Math.ceil(end + 2));
  const at = (t) => rec.frames[Math.min(rec.frames.length - 1, Math.round(t * rec.anim_hz))];
  const path2d = rec.frames.filter((f) => f.time >= TURN_AT && f.time <= end).map((f) => f.com);
  // the eight crosses itself where the two circles meet: some later stretch of the path
  // crosses an earlier one (segments 0.5 s apart, so neighbours don't count)
  const step = Math.round(rec.anim_hz / 4);
  const pts = path2d.filter((_, i) => i % step === 0);
  let crossing = false;
  for (let i = 0; i + 1 < pts.length && !crossing; i++) {
    for (let j = i + 2; j + 1 < pts.length && !crossing; j++) crossing = crosses(pts[i], pts[i + 1], pts[j], pts[j + 1]);
  }
  const [s, e] = [at(TURN_AT).com, at(end).com];
  const xs = path2d.map((c) => c[0]);
  const zs = path2d.map((c) => c[2]);
  log('');
  log('| figure of eight | fell | crossed its own path | end of the eight from its start (m) | extent x by z (m) |');
  log('|---|---|---|---|---|');
  log(
    `| turn_rate +${TURN_RATE} then -${TURN_RATE} rad/s, ${circle.toFixed(1)} s each, from ${TURN_AT} s | ${report.fell ? `yes, at ${report.fall_time.toFixed(1)} s` : 'no'} | ${crossing ? 'yes' : 'no'} | ${Math.hypot(e[0] - s[0], e[2] - s[2]).toFixed(2)} | ${(Math.max(...xs) - Math.min(...xs)).toFixed(1)} x ${(Math.max(...zs) - Math.min(...zs)).toFixed(1)} |`,
  );
}
