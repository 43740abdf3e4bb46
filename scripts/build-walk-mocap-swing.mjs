#!/usr/bin/env node
// graphs/walk-mocap-swing.json: the simulated walk (graphs/walk.json) with the step-height
// network of Figure 10 on its swing foot. The swing height is a dense trajectory cut from the
// mocap (one left swing of graphs/step-height.json, the CMU clip imported with
// `mnet import-bvh --feet-ik`), stretched over each swing by the stance-state modulation,
// plus an editable swing-offset spline. Rebuild after changing either source graph, then
// arrange it (node scripts/arrange-graphs.mjs graphs/walk-mocap-swing.json):
//   node scripts/build-walk-mocap-swing.mjs [--from 4.2 --to 4.7167]
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, fail, log, main } from './lib/util.mjs';

const WALK = path.join(ROOT, 'graphs', 'walk.json');
const MOCAP = path.join(ROOT, 'graphs', 'step-height.json');
const OUT = path.join(ROOT, 'graphs', 'walk-mocap-swing.json');
/** The clip's first left swing of its walking part (s), from its `left_swing` steps. */
const DEFAULT_SWING = { from: 4.2, to: 4.7167 };
/** Swing-offset middle point (m): the one value a designer edits. */
const OFFSET_PEAK = 0.05;
/** Like walk.json's swing_y: the goal ends 2 cm below the ground so the foot lands firmly. */
const LANDING = -0.02;

const round = (v) => Math.round(v * 1e4) / 1e4;

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  if (i < 0) return fallback;
  const v = Number(process.argv[i + 1]);
  if (!Number.isFinite(v)) fail(`--${name} needs a number of seconds, got "${process.argv[i + 1]}"`);
  return v;
}

/** The mocap's left-foot height over [from, to], with the line between its ends taken off so
 *  that it starts and ends on the ground. */
function swingProfile(mocap, from, to) {
  const node = mocap.nodes.find((n) => n.id === 'left_foot_y') ?? fail('step-height.json has no node "left_foot_y"');
  const { values, duration } = node.params;
  const dt = duration / (values.length - 1);
  const seg = values.slice(Math.round(from / dt), Math.round(to / dt) + 1);
  if (seg.length < 4) fail(`the swing ${from}-${to} s holds ${seg.length} samples; pick a longer one`);
  const last = seg.length - 1;
  return seg.map((y, k) => round(y - seg[0] * (1 - k / last) - seg[last] * (k / last)));
}

await main(() => {
  const walk = JSON.parse(fs.readFileSync(WALK, 'utf8'));
  const mocap = JSON.parse(fs.readFileSync(MOCAP, 'utf8'));
  const from = option('from', DEFAULT_SWING.from);
  const to = option('to', DEFAULT_SWING.to);
  const profile = swingProfile(mocap, from, to);
  const g = structuredClone(walk);
  g.name = 'Walk with the mocap swing height';
  g.description =
    `The simulated walk of walk.json with the step-height network of the paper's Figure 10 on its swing foot: ` +
    `the swing height is the mocap's (the left foot of the CMU clip, ${from}-${to} s, a dense trajectory), ` +
    `stretched over each swing by the stance state, plus the swing-offset spline; edit the v of swing_offset's ` +
    `middle point to raise every step. Built by scripts/build-walk-mocap-swing.mjs.`;
  const swing = g.nodes.find((n) => n.id === 'swing_y') ?? fail('walk.json has no node "swing_y"');
  swing.type = 'samples';
  swing.label = `mocap swing height (left foot, ${from}-${to} s)`;
  swing.params = { duration: 1, mode: 'hold', values: profile };
  // The sum takes swing_y's place (clear of the nodes above it); its two inputs sit to its left.
  const [x, y] = swing.position;
  swing.position = [x - 300, y - 40];
  g.nodes.push(
    {
      id: 'swing_offset',
      type: 'spline',
      position: [x - 300, y + 40],
      label: 'Swing offset (m) over one swing',
      params: {
        duration: 1,
        mode: 'hold',
        points: [
          { t: 0, v: 0, in: 0, out: 0 },
          { t: 0.5, v: OFFSET_PEAK, in: 0, out: 0 },
          { t: 1, v: LANDING, in: 0, out: 0 },
        ],
      },
    },
    { id: 'swing_height', type: 'add', position: [x - 40, y + 10], label: 'mocap swing + offset' },
  );
  for (const e of g.edges) if (e.from === 'swing_y.out') e.from = 'swing_height.out';
  g.edges.push({ from: 'swing_y.out', to: 'swing_height.in' }, { from: 'swing_offset.out', to: 'swing_height.in' });
  // the new nodes join the frame of the swing trajectory they feed (editor data)
  g.editor?.frames?.find((f) => f.nodes.includes('swing_y'))?.nodes.push('swing_offset', 'swing_height');
  fs.writeFileSync(OUT, `${JSON.stringify(g, null, 1)}\n`);
  log(`wrote ${path.relative(ROOT, OUT)}: ${profile.length} mocap samples, peak ${Math.max(...profile)} m`);
});
