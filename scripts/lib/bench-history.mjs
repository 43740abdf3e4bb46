// The bench's history: bench/history.jsonl, one JSON line per `npm run bench` with the
// commit, the machine and the headline figures; scripts/bench-history.mjs prints it.
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, capture } from './util.mjs';

export const HISTORY = path.join(ROOT, 'bench', 'history.jsonl');

/** The commit and whether the tree differs from it (the history file itself aside). */
export function gitState() {
  const commit = capture('git', ['rev-parse', 'HEAD']);
  const status = capture('git', ['status', '--porcelain']);
  const rel = path.relative(ROOT, HISTORY);
  const dirty = status === null ? null : status.split('\n').filter((l) => l.trim() && !l.endsWith(rel)).length > 0;
  return { commit, dirty };
}

const num = (x, d = 0) => (typeof x === 'number' && Number.isFinite(x) ? +x.toFixed(d) : null);

/** Numbers of an object, one level of nesting flattened ("wasm.gzip_bytes"). */
function numbersOf(obj) {
  const out = {};
  if (!obj || typeof obj !== 'object' || obj.skipped || obj.error) return out;
  for (const [k, v] of Object.entries(obj)) {
    if (typeof v === 'number') out[k] = v;
    else if (v && typeof v === 'object' && !Array.isArray(v)) {
      for (const [k2, v2] of Object.entries(v)) if (typeof v2 === 'number') out[`${k}.${k2}`] = v2;
    }
  }
  return out;
}

/** The warm rates per worker count and the scaling of one sampler platform. */
function samplerLine(rows, scaling) {
  if (!Array.isArray(rows)) return null;
  const line = {};
  for (const r of rows) line[`w${r.workers}`] = r.warm?.rollouts_per_second ?? null;
  line.scaling = scaling?.warm ?? null;
  return line;
}

/** One history line from a bench report. */
export function historyRecord(report) {
  const sps = {};
  // per graph; a benchmark that failed as a whole is { error } (no graphs)
  const graphs = (o) => Object.keys(o ?? {}).filter((k) => o[k] && typeof o[k] === 'object');
  for (const g of new Set([...graphs(report.native), ...graphs(report.wasm)])) {
    sps[g] = { native: num(report.native?.[g]?.steps_per_second), wasm: num(report.wasm?.[g]?.steps_per_second) };
  }
  const s = report.sampler ?? {};
  return {
    date: report.date,
    commit: report.commit,
    dirty: report.dirty,
    machine: report.machine,
    settings: report.settings,
    steps_per_second: { ...sps, mujoco: num(report.mujoco?.steps_per_second) },
    ratios: report.ratios,
    sizes: numbersOf(report.size),
    crowd: report.crowd?.native || report.crowd?.wasm
      ? { native: report.crowd.native?.largest_real_time_characters ?? null, wasm: report.crowd.wasm?.largest_real_time_characters ?? null }
      : null,
    sampler: s.native || s.wasm
      ? {
          graph: s.graph,
          native: samplerLine(s.native, s.scaling?.native),
          wasm: samplerLine(s.wasm, s.scaling?.wasm),
          page: samplerLine(s.page?.runs, s.scaling?.page),
        }
      : null,
  };
}

export function appendHistory(record) {
  fs.mkdirSync(path.dirname(HISTORY), { recursive: true });
  fs.appendFileSync(HISTORY, JSON.stringify(record) + '\n');
}

/** The history's lines (a broken line is reported with its number, then skipped). */
export function readHistory(file = HISTORY) {
  if (!fs.existsSync(file)) return [];
  const out = [];
  fs.readFileSync(file, 'utf8')
    .split('\n')
    .forEach((l, i) => {
      if (!l.trim()) return;
      try {
        out.push(JSON.parse(l));
      } catch (e) {
        process.stderr.write(`${path.relative(ROOT, file)}:${i + 1}: not JSON (${e.message}), skipped\n`);
      }
    });
  return out;
}
