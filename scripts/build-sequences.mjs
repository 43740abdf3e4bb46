#!/usr/bin/env node
// Controllers in sequence (docs/graph-format.md, "Sequences of controllers").
// graphs/stand-walk-jump.json: The stand (graphs/stand.json), the
// walk (graphs/walk.json) and the jump (graphs/jump.json) become templates of one document,
// each with the boolean that ends it added (stand: balanced for READY_S; walk: WALK_M
// walked; jump: JUMP_S since it started), and a `sequence` runs them: stand, walk, stop
// (the stand again), jump, rest (the stand).
// graphs/jump-on-key.json: the stand and the jump, switched by a key: the `jump` input
// (Space in the editor's Drive mode, a slider, `setInput`) while the stand is ready, and
// back to the stand after the jump. Rebuild after changing those graphs:
//   node scripts/build-sequences.mjs
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, fail, log, main } from './lib/util.mjs';

const OUT = path.join(ROOT, 'graphs', 'stand-walk-jump.json');
const KEY_OUT = path.join(ROOT, 'graphs', 'jump-on-key.json');
/** Seconds a stand controller holds before it may hand over (and only while balanced). */
const READY_S = 2;
/** Time constant of the smoothed "balanced" (0 or 1): above 0.95 after about 3 of them
 *  balanced without a break (or from the start, where the smoother starts at its input). */
const SETTLE_S = 0.5;
/** Metres the walk covers before it stops. */
const WALK_M = 5;
/** Seconds over which the walk hands over to the stop: a hand search, measured with the
 *  stop at 3.5 to 7 m (docs/graph-format.md, "Sequences of controllers"); from 2 to 3 s the
 *  5 m stop ends balanced, at 1.5 s it falls. */
const STOP_BLEND_S = 2.5;
/** Seconds of the jump controller: its landing is near 1.45 s; it then settles. */
const JUMP_S = 3;

const read = (name) => JSON.parse(fs.readFileSync(path.join(ROOT, 'graphs', `${name}.json`), 'utf8'));

/** `graph` as template `id`: its nodes and edges, its own templates renamed `<id>_<t>`. */
function asTemplate(graph, id, extra) {
  const nested = (graph.templates ?? []).map((t) => ({ ...t, id: `${id}_${t.id}` }));
  const rename = (nodes) =>
    nodes.map((n) => (n.type === 'template' ? { ...n, params: { ...n.params, template: `${id}_${n.params.template}` } } : n));
  for (const t of nested) t.nodes = rename(t.nodes);
  const below = Math.max(...graph.nodes.map((n) => n.position?.[1] ?? 0)) + 160;
  const nodes = [...rename(graph.nodes), ...extra.nodes.map((n, i) => ({ ...n, position: [i * 260, below] }))];
  for (const n of nodes) if (graph.nodes.some((o) => o.id === n.id) && extra.nodes.some((o) => o.id === n.id)) fail(`${id}: node "${n.id}" twice`);
  return [
    { id, description: graph.description, nodes, edges: [...graph.edges, ...extra.edges] },
    ...nested,
  ];
}

await main(() => {
  const ready = {
    nodes: [
      { id: 'ready_clock', type: 'clock', label: 'time in this controller' },
      { id: 'ready_time', type: 'threshold', label: `held ${READY_S} s`, params: { level: READY_S } },
      { id: 'ready_balanced', type: 'balanced', label: 'balanced' },
      { id: 'ready_settling', type: 'smooth', label: 'balanced, smoothed', params: { time_constant: SETTLE_S } },
      { id: 'ready_settled', type: 'threshold', label: 'balanced a while', params: { level: 0.95 } },
      { id: 'ready', type: 'and', label: 'ready: hand over' },
    ],
    edges: [
      { from: 'ready_clock.time', to: 'ready_time.in' },
      { from: 'ready_balanced.out', to: 'ready_settling.in' },
      { from: 'ready_settling.out', to: 'ready_settled.in' },
      { from: 'ready_time.out', to: 'ready.in' },
      { from: 'ready_settled.out', to: 'ready.in' },
    ],
  };
  const walked = {
    nodes: [
      { id: 'walk_travel', type: 'travel', label: 'travel since the walk started' },
      { id: 'walked', type: 'threshold', label: `walked ${WALK_M} m`, params: { level: WALK_M } },
    ],
    edges: [{ from: 'walk_travel.distance', to: 'walked.in' }],
  };
  const jumped = {
    nodes: [
      { id: 'jump_clock', type: 'clock', label: 'time in the jump' },
      { id: 'jumped', type: 'threshold', label: `${JUMP_S} s: landed and settled`, params: { level: JUMP_S } },
    ],
    edges: [{ from: 'jump_clock.time', to: 'jumped.in' }],
  };
  // the stand that hands over to the jump on the key: ready and the key down
  const readyAndKey = {
    nodes: [
      ...ready.nodes,
      { id: 'jump_key', type: 'input', label: 'jump key (Space in Drive mode)', params: { name: 'jump', min: 0, max: 1, default: 0 } },
      { id: 'key_down', type: 'threshold', label: 'key down', params: { level: 0.5 } },
      { id: 'go', type: 'and', label: 'ready and the key down' },
    ],
    edges: [
      ...ready.edges,
      { from: 'jump_key.out', to: 'key_down.in' },
      { from: 'ready.out', to: 'go.in' },
      { from: 'key_down.out', to: 'go.in' },
    ],
  };
  // The top-level graph runs under every controller: here, what the whole sequence did
  // (live values in the editor; the sampler could read them as descriptors).
  const dashboard = [
    { id: 'whole_travel', type: 'travel', label: 'travel since time 0', position: [0, 0] },
    { id: 'whole_jump', type: 'jump', label: 'the jump', position: [320, 0] },
    { id: 'whole_balanced', type: 'balanced', label: 'balanced now', position: [640, 0] },
    { id: 'whole_state', type: 'root_state', label: 'fallen?', position: [960, 0] },
  ];
  const note = (text) => ({ notes: [{ id: 'about', text, position: [0, 220], size: [560, 120] }] });
  const stand = read('stand');
  const walk = read('walk');
  const jump = read('jump');
  const doc = {
    format: 'mnet-graph/2',
    name: 'Stand, walk 5 m, stop, jump',
    description:
      `Controllers in sequence: the stand of stand.json until it has been balanced for ${READY_S} s, the walk of walk.json for ${WALK_M} m, ` +
      `the stand again (a stop) until balanced for ${READY_S} s, the jump of jump.json for ${JUMP_S} s, then the stand. ` +
      'Each controller is a template run with its own clock from 0; each transition blends the targets. Built by scripts/build-sequences.mjs.',
    settings: stand.settings,
    nodes: dashboard,
    edges: [],
    editor: note(
      'This document runs controllers in sequence (the Controllers panel on the right marks the one running): ' +
        'stand, walk, stop, jump, rest. Each is a template (the stand, walk and jump graphs) with its own clock; ' +
        'the nodes here run under all of them and measure the whole sequence.',
    ),
    templates: [...asTemplate(stand, 'stand', ready), ...asTemplate(walk, 'walk', walked), ...asTemplate(jump, 'jump', jumped)],
    sequence: {
      start: 'stand',
      controllers: [
        { name: 'stand', template: 'stand' },
        { name: 'walk', template: 'walk' },
        { name: 'stop', template: 'stand' },
        { name: 'jump', template: 'jump' },
        { name: 'rest', template: 'stand' },
      ],
      transitions: [
        { from: 'stand', to: 'walk', when: 'ready', blend: 0.3 },
        { from: 'walk', to: 'stop', when: 'walked', blend: STOP_BLEND_S },
        { from: 'stop', to: 'jump', when: 'ready', blend: 0.5 },
        { from: 'jump', to: 'rest', when: 'jumped', blend: 0.5 },
      ],
    },
  };
  const onKey = {
    format: 'mnet-graph/2',
    name: 'Jump on a key',
    description:
      `Controllers in sequence switched by a key: the stand of stand.json until it has been balanced for ${READY_S} s and the jump input is 1 ` +
      `(Space held in the editor's Drive mode, the slider, setInput in a game), then the jump of jump.json for ${JUMP_S} s, then the stand again, ` +
      'ready for the next. Built by scripts/build-sequences.mjs.',
    settings: stand.settings,
    nodes: dashboard,
    edges: [],
    editor: note(
      'Press G (Drive) and hold Space: once the stand is balanced it jumps, and stands again. ' +
        'The two controllers are templates (the stand and jump graphs); the jump key is an input node in the stand\'s template.',
    ),
    templates: [...asTemplate(stand, 'stand', readyAndKey), ...asTemplate(jump, 'jump', jumped)],
    sequence: {
      start: 'stand',
      controllers: [
        { name: 'stand', template: 'stand' },
        { name: 'jump', template: 'jump' },
      ],
      transitions: [
        { from: 'stand', to: 'jump', when: 'go', blend: 0.5 },
        { from: 'jump', to: 'stand', when: 'jumped', blend: 0.5 },
      ],
    },
  };
  for (const [file, d] of [[OUT, doc], [KEY_OUT, onKey]]) {
    fs.writeFileSync(file, `${JSON.stringify(d, null, 1)}\n`);
    log(`wrote ${path.relative(ROOT, file)}`);
  }
});
