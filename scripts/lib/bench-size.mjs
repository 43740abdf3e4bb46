// Download size of the app: the wasm core (web/src/wasm) and a production build of the web
// app made for the measurement (vite build into a temporary folder, so a stale dist/ is
// never measured). Sizes raw, gzipped (node:zlib at level 9, what a server that compresses
// ahead of time sends) and brotli (quality 11).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { ROOT, fail, firstExisting, info, nodeBin, runOrFail } from './util.mjs';
import { VITE_CONFIGS, WASM_BG, WASM_JS } from './steps.mjs';

const gzip = (buf) => zlib.gzipSync(buf, { level: 9 }).length;
const brotli = (buf) =>
  zlib.brotliCompressSync(buf, {
    params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 11, [zlib.constants.BROTLI_PARAM_SIZE_HINT]: buf.length },
  }).length;

/** Raw, gzip and brotli bytes of one file. */
export function fileSizes(file) {
  const buf = fs.readFileSync(file);
  return { bytes: buf.length, gzip_bytes: gzip(buf), brotli_bytes: brotli(buf) };
}

function sum(rows) {
  return rows.reduce((a, r) => ({ bytes: a.bytes + r.bytes, gzip_bytes: a.gzip_bytes + r.gzip_bytes, brotli_bytes: a.brotli_bytes + r.brotli_bytes }), {
    bytes: 0,
    gzip_bytes: 0,
    brotli_bytes: 0,
  });
}

/** The scripts index.html loads itself (its module script and modulepreload links). */
function entryScripts(html) {
  const refs = [...html.matchAll(/<(?:script|link)\b[^>]*?(?:src|href)="([^"]+\.js)"[^>]*>/g)].map((m) => m[1]);
  return [...new Set(refs.map((r) => path.basename(r)))];
}

/**
 * `{ wasm_bytes, wasm_gzip_bytes, wasm_brotli_bytes, js_bytes, ..., entry_js_*, files }`:
 * the wasm the workers fetch; every script of the build (js_*); the scripts index.html
 * loads before the app starts (entry_js_*); the sim worker's own script (sim_worker_js_*);
 * and each file of the build.
 */
export async function benchSize() {
  if (!fs.existsSync(WASM_BG) || !fs.existsSync(WASM_JS)) fail('web/src/wasm is missing: the wasm build did not run?');
  const config = firstExisting(VITE_CONFIGS);
  if (!config) fail(`no Vite config found (looked for ${VITE_CONFIGS.join(', ')})`);
  const out = fs.mkdtempSync(path.join(os.tmpdir(), 'mnet-size-'));
  try {
    info(`vite build into ${out} (for its sizes)`);
    runOrFail('vite build', nodeBin('vite'), ['build', '--config', path.relative(ROOT, config), '--outDir', out, '--emptyOutDir', '--logLevel', 'warn']);
    const assets = path.join(out, 'assets');
    if (!fs.existsSync(assets)) fail(`vite build wrote no ${assets}`);
    const files = fs
      .readdirSync(assets)
      .sort()
      .map((name) => ({ name, ...fileSizes(path.join(assets, name)) }));
    // The game demo's own scripts (play.html: its page, the runtime package's worker and the
    // package's embedded wasm, once for the page and once for the worker) are not the editor's.
    const playOnly = (f) => /^(play|worker|wasm-inline)-/.test(f.name);
    const play = sum(files.filter((f) => f.name.endsWith('.js') && playOnly(f)));
    const js = files.filter((f) => f.name.endsWith('.js') && !playOnly(f));
    const wasmBuilt = files.filter((f) => f.name.endsWith('.wasm'));
    if (wasmBuilt.length !== 1) fail(`the build has ${wasmBuilt.length} .wasm files, expected 1 (the core)`);
    const entry = entryScripts(fs.readFileSync(path.join(out, 'index.html'), 'utf8'));
    const entryJs = js.filter((f) => entry.includes(f.name));
    if (!entryJs.length) fail('index.html of the build loads no script from assets/');
    const worker = js.filter((f) => /^sim\.worker-/.test(f.name));
    const wasm = fileSizes(WASM_BG);
    const glue = fileSizes(WASM_JS);
    const t = sum(js);
    const e = sum(entryJs);
    const w = sum(worker);
    return {
      compression: 'gzip: node:zlib level 9; brotli: node:zlib quality 11',
      wasm_bytes: wasm.bytes,
      wasm_gzip_bytes: wasm.gzip_bytes,
      wasm_brotli_bytes: wasm.brotli_bytes,
      wasm_glue_js_bytes: glue.bytes,
      wasm_glue_js_gzip_bytes: glue.gzip_bytes,
      js_bytes: t.bytes,
      js_gzip_bytes: t.gzip_bytes,
      js_brotli_bytes: t.brotli_bytes,
      entry_js_bytes: e.bytes,
      entry_js_gzip_bytes: e.gzip_bytes,
      entry_js_brotli_bytes: e.brotli_bytes,
      sim_worker_js_bytes: w.bytes,
      sim_worker_js_gzip_bytes: w.gzip_bytes,
      play_only_js_bytes: play.bytes,
      play_only_js_gzip_bytes: play.gzip_bytes,
      files,
    };
  } finally {
    fs.rmSync(out, { recursive: true, force: true });
  }
}
