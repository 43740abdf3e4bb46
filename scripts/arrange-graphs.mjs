#!/usr/bin/env node
/**
 * Re-arranges the shipped graphs (graphs/*.json, not the archives) with the editor's own
 * Arrange (web/src/editor/arrange.ts, box sizes from its estimate) and rewrites only the
 * `position` of each node: every other value stays as it was (positions are editor-only,
 * so the simulation does not change). Prints how many pairs of boxes overlapped before
 * and after. Usage: node scripts/arrange-graphs.mjs [--check] [graphs/x.json ...]
 *   --check: write nothing, exit 1 when a file is not arranged as Arrange would.
 */
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer } from 'vite';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const check = args.includes('--check');
const named = args.filter((a) => !a.startsWith('--'));
const files = named.length
  ? named
  : readdirSync(join(root, 'graphs'))
      .filter((f) => f.endsWith('.json') && !f.endsWith('.archive.json'))
      .sort()
      .map((f) => join(root, 'graphs', f));

// the TypeScript modules run through Vite, as in the app (one server, so one copy of each)
const vite = await createServer({ configFile: false, root: join(root, 'web'), logLevel: 'error', server: { middlewareMode: true, hmr: false }, appType: 'custom' });
const load = (p) => vite.ssrLoadModule(join(root, 'web/src', p));
const { arrangePositions, withPositions } = await load('editor/arrange.ts');
const { nodeData } = await load('editor/flowModel.ts');
const { estimateNodeSize } = await load('editor/nodeSize.ts');
const { coreFrom } = await load('document/core.ts');
const wasm = await load('wasm/sim_core.js');
wasm.initSync({ module: readFileSync(join(root, 'web/src/wasm/sim_core_bg.wasm')) });
const core = coreFrom(wasm);

function overlaps(doc) {
  const b = doc.nodes.map((n, i) => {
    const p = n.position ?? [40 + (i % 4) * 220, 40 + Math.floor(i / 4) * 120]; // the editor's fallback
    return { x: p[0], y: p[1], ...estimateNodeSize(nodeData(core.catalog, doc, n)) };
  });
  let k = 0;
  for (let i = 0; i < b.length; i++)
    for (let j = i + 1; j < b.length; j++)
      if (b[i].x < b[j].x + b[j].width && b[j].x < b[i].x + b[i].width && b[i].y < b[j].y + b[j].height && b[j].y < b[i].y + b[i].height) k++;
  return k;
}

/**
 * The file's text with only the numbers of each node's "position" replaced, in the file's
 * own spacing (the shipped files are written in several styles). Checked: the result must
 * parse to exactly the arranged document.
 */
function rewritePositions(text, doc, laid) {
  const re = /("position"\s*:\s*\[\s*)(-?[0-9.eE+-]+)(\s*,\s*)(-?[0-9.eE+-]+)(\s*\])/g;
  if (doc.nodes.some((n) => !n.position)) throw new Error('a node has no position: open it in the editor, Arrange, Save');
  let i = 0;
  const out = text.replace(re, (_m, a, _x, b, _y, c) => {
    const p = laid.nodes[i++]?.position;
    if (!p) throw new Error('more "position" fields than nodes');
    return `${a}${p[0]}${b}${p[1]}${c}`;
  });
  if (i !== laid.nodes.length || JSON.stringify(JSON.parse(out)) !== JSON.stringify(laid)) {
    throw new Error('the positions could not be rewritten in place (a "position" outside the node list?)');
  }
  return out;
}

let stale = 0;
for (const file of files) {
  const text = readFileSync(file, 'utf8');
  const doc = JSON.parse(text);
  const at = await arrangePositions(core.catalog, { ...doc, edges: doc.edges ?? [] });
  const laid = withPositions(doc, at);
  const out = rewritePositions(text, doc, laid);
  const name = relative(root, file);
  if (out === text) console.log(`${name}: already arranged (${overlaps(doc)} overlaps)`);
  else if (check) {
    stale++;
    console.log(`${name}: not arranged (${overlaps(doc)} overlapping pairs)`);
  } else {
    writeFileSync(file, out);
    console.log(`${name}: ${doc.nodes.length} nodes, overlapping pairs ${overlaps(doc)} -> ${overlaps(laid)}`);
  }
}
await vite.close();
process.exit(stale ? 1 : 0);
