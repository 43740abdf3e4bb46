#!/usr/bin/env node
// The bench history (bench/history.jsonl, written by `npm run bench`) as a table, oldest
// first. A figure more than 10% worse than the line before it on the same machine (cpu and
// cores) is marked with "!" (rates lower, sizes larger), so a regression stands out. The
// load column is the 1-minute load average when the line was measured: a loaded machine
// explains a drop as well as a change does.
//   node scripts/bench-history.mjs [history.jsonl] [--last N]
import path from 'node:path';
import { ROOT, main } from './lib/util.mjs';
import { HISTORY, readHistory } from './lib/bench-history.mjs';

const args = process.argv.slice(2);
const lastAt = args.indexOf('--last');
const last = lastAt >= 0 ? Number(args.splice(lastAt, 2)[1]) : Infinity;
const file = args[0] ? path.resolve(args[0]) : HISTORY;

const get = (o, keys) => keys.reduce((v, k) => (v == null ? v : v[k]), o);
const fmt = (v) => {
  if (typeof v !== 'number') return '—';
  if (Math.abs(v) >= 1e6) return `${(v / 1e6).toFixed(2)}M`;
  if (Math.abs(v) >= 1e4) return `${(v / 1e3).toFixed(1)}k`;
  return Number.isInteger(v) ? String(v) : v.toFixed(2);
};

/** Columns: a header, the path in a line, and which way is better ('up', 'down', none). */
function columns(lines) {
  const cols = [
    { head: 'date', value: (l) => l.date?.slice(0, 16).replace('T', ' ') },
    { head: 'commit', value: (l) => (l.commit ? `${l.commit.slice(0, 8)}${l.dirty ? '+' : ''}` : '—') },
    { head: 'load', value: (l) => l.machine?.load_average_1m },
  ];
  const graphs = [...new Set(lines.flatMap((l) => Object.keys(l.steps_per_second ?? {}).filter((k) => k !== 'mujoco')))];
  for (const g of graphs) {
    cols.push({ head: `${g} n`, path: ['steps_per_second', g, 'native'], better: 'up' });
    cols.push({ head: `${g} w`, path: ['steps_per_second', g, 'wasm'], better: 'up' });
  }
  cols.push({ head: 'mujoco', path: ['steps_per_second', 'mujoco'] });
  for (const g of graphs) {
    cols.push({ head: `${g} n/mj`, path: ['ratios', g, 'native_over_mujoco'], better: 'up' });
    cols.push({ head: `${g} w/mj`, path: ['ratios', g, 'wasm_over_mujoco'], better: 'up' });
    cols.push({ head: `${g} w/n`, path: ['ratios', g, 'wasm_over_native'], better: 'up' });
  }
  for (const [where, short] of [['native', 'n'], ['wasm', 'w'], ['page', 'p']]) {
    if (!lines.some((l) => l.sampler?.[where])) continue;
    for (const w of ['w1', 'w2']) cols.push({ head: `smp ${short}${w.slice(1)}`, path: ['sampler', where, w], better: 'up' });
    cols.push({ head: `smp ${short} scale`, path: ['sampler', where, 'scaling'], better: 'up' });
  }
  for (const k of [...new Set(lines.flatMap((l) => Object.keys(l.sizes ?? {})))]) cols.push({ head: k, path: ['sizes', k], better: 'down' });
  return cols;
}

await main(() => {
  const all = readHistory(file);
  if (!all.length) {
    console.log(`${path.relative(ROOT, file)}: no lines yet (npm run bench adds one per run)`);
    return 0;
  }
  const lines = all.slice(-Math.min(last, all.length));
  const cols = columns(lines);
  const machine = (l) => `${l.machine?.cpu} x${l.machine?.cores}`;
  const skipped = all.length - lines.length;
  const rows = lines.map((l, i) => {
    const prev = all.slice(0, skipped + i).reverse().find((p) => machine(p) === machine(l));
    return cols.map((c) => {
      if (c.value) return String(c.value(l) ?? '—');
      const v = get(l, c.path);
      const p = prev ? get(prev, c.path) : undefined;
      const worse = typeof v === 'number' && typeof p === 'number' && p !== 0 && (c.better === 'up' ? v < 0.9 * p : c.better === 'down' ? v > 1.1 * p : false);
      return `${fmt(v)}${worse ? '!' : ''}`;
    });
  });
  const widths = cols.map((c, i) => Math.max(c.head.length, ...rows.map((r) => r[i].length)));
  const line = (cells) => cells.map((s, i) => (i < 2 ? s.padEnd(widths[i]) : s.padStart(widths[i]))).join('  ');
  console.log(line(cols.map((c) => c.head)));
  for (const r of rows) console.log(line(r));
  const machines = [...new Set(lines.map(machine))];
  console.log(`\nmachines: ${machines.join('; ')}`);
  console.log('n native, w wasm (Node), p the page; "stand n" etc. physics steps/s; "n/mj" ours / MuJoCo; "smp n1" sampler rollouts/s');
  console.log('on 1 worker (warm batches), "scale" = rate on 2 / (2 x rate on 1); "+" dirty tree; "!" >10% worse than the line before on that machine');
  return 0;
});
