#!/usr/bin/env node
/**
 * Re-arranges the shipped graphs (graphs/*.json, not the archives) with the editor's own
 * Arrange (web/src/editor/arrange.ts, box sizes from its estimate; frames laid out as
 * compound nodes holding their members) and rewrites only the `position` of each node and
 * of each framed note: every other value stays as it was (positions are editor-only, so
 * the simulation does not change). Prints how many pairs of boxes overlapped before and
 * after (node with node, frame with frame, frame with a node or note outside it).
 * Usage: node scripts/arrange-graphs.mjs [--check] [graphs/x.json ...]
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
const { arrangeLayout, withLayout } = await load('editor/arrange.ts');
const { nodeData } = await load('editor/flowModel.ts');
const { estimateNodeSize } = await load('editor/nodeSize.ts');
const { editorOf, NOTE_SIZE } = await load('document/editorData.ts');
const { frameRect, overlaps: overlap } = await load('editor/frameGeometry.ts');
const { coreFrom } = await load('document/core.ts');
const wasm = await load('wasm/sim_core.js');
wasm.initSync({ module: readFileSync(join(root, 'web/src/wasm/sim_core_bg.wasm')) });
const core = coreFrom(wasm);

/** Overlapping pairs: node boxes, frames with each other, frames with what is not theirs. */
function overlaps(doc) {
  const e = editorOf(doc);
  const shut = new Set(e.collapsed);
  const nodes = doc.nodes.map((n, i) => {
    const p = n.position ?? [40 + (i % 4) * 220, 40 + Math.floor(i / 4) * 120]; // the editor's fallback
    return { id: n.id, x: p[0], y: p[1], ...estimateNodeSize(nodeData(core.catalog, doc, n), shut.has(n.id)) };
  });
  const notes = e.notes.map((n) => ({ id: n.id, x: n.position[0], y: n.position[1], width: (n.size ?? NOTE_SIZE)[0], height: (n.size ?? NOTE_SIZE)[1] }));
  const byId = new Map(nodes.map((b) => [b.id, b]));
  const noteById = new Map(notes.map((b) => [b.id, b]));
  const frames = e.frames
    .map((f) => ({ f, r: frameRect([...f.nodes.map((id) => byId.get(id)), ...(f.notes ?? []).map((id) => noteById.get(id))].filter(Boolean), f.collapsed) }))
    .filter((x) => x.r);
  let k = 0;
  for (let i = 0; i < nodes.length; i++) for (let j = i + 1; j < nodes.length; j++) if (overlap(nodes[i], nodes[j])) k++;
  for (let i = 0; i < frames.length; i++) for (let j = i + 1; j < frames.length; j++) if (overlap(frames[i].r, frames[j].r)) k++;
  for (const { f, r } of frames) {
    for (const b of nodes) if (!f.nodes.includes(b.id) && overlap(r, b)) k++;
    for (const b of notes) if (!(f.notes ?? []).includes(b.id) && overlap(r, b)) k++;
  }
  return k;
}

/**
 * The file's text with only the numbers of each "position" replaced (the nodes', then the
 * notes' of the editor section, in the order the file has them), in the file's own spacing
 * (the shipped files are written in several styles). Checked: the result must parse to
 * exactly the arranged document.
 */
function rewritePositions(text, doc, laid) {
  const re = /("position"\s*:\s*\[\s*)(-?[0-9.eE+-]+)(\s*,\s*)(-?[0-9.eE+-]+)(\s*\])/g;
  if (doc.nodes.some((n) => !n.position)) throw new Error('a node has no position: open it in the editor, Arrange, Save');
  if (editorOf(doc).reroutes.length) throw new Error('Arrange removes reroute points: open it in the editor, Arrange, Save');
  const wanted = [...laid.nodes.map((n) => n.position), ...editorOf(laid).notes.map((n) => n.position)];
  let i = 0;
  const out = text.replace(re, (_m, a, _x, b, _y, c) => {
    const p = wanted[i++];
    if (!p) throw new Error('more "position" fields than nodes and notes');
    return `${a}${p[0]}${b}${p[1]}${c}`;
  });
  if (i !== wanted.length || JSON.stringify(JSON.parse(out)) !== JSON.stringify(laid)) {
    throw new Error('the positions could not be rewritten in place (a "position" outside the node and note lists?)');
  }
  return out;
}

let stale = 0;
for (const file of files) {
  const text = readFileSync(file, 'utf8');
  const doc = JSON.parse(text);
  const layout = await arrangeLayout(core.catalog, { ...doc, edges: doc.edges ?? [] });
  const laid = withLayout(doc, layout);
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
