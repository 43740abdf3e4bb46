#!/usr/bin/env node
// graphs/walk-steer.json: the simulated walk (graphs/walk.json) steered by two graph inputs.
// `speed` (m/s) sets the desired forward COM velocity (the `com_velocity/z` channel, times
// CV_GAIN) and scales the swing foot's forward goal (swing_z) by 1 + STEP_SLOPE (s0 - speed),
// s0 the walk's own desired speed: shorter steps walk faster at the walk's fixed cadence
// (measured: with the velocity goal alone the walk saturates near 1.16 m/s). `turn_rate`
// (rad/s, left +) is integrated into a desired heading, and the root's yaw goal
// (`root/rotation/y`, in the heading frame) becomes that heading minus the measured one,
// where the walk holds heading 0. Rebuild after changing walk.json:
//   node scripts/build-walk-steer.mjs && node scripts/arrange-graphs.mjs graphs/walk-steer.json
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, fail, log, main } from './lib/util.mjs';

const WALK = path.join(ROOT, 'graphs', 'walk.json');
const OUT = path.join(ROOT, 'graphs', 'walk-steer.json');
/** The desired speed's range (m/s). */
const SPEED = { min: 0.3, max: 1.5 };
/** Turn rates (rad/s): a quarter turn in 3 s is 0.52 rad/s. */
const TURN = { min: -0.8, max: 0.8 };
/** Desired COM velocity per unit of desired speed, and how much shorter the swing foot's
 *  forward goal gets per m/s above the walk's speed: a hand search over 20 s runs
 *  (scripts/walk-steer-table.mjs measures the result). */
const CV_GAIN = 1.08;
const STEP_SLOPE = 2.5;

await main(() => {
  const walk = JSON.parse(fs.readFileSync(WALK, 'utf8'));
  const g = structuredClone(walk);
  const node = (id) => g.nodes.find((n) => n.id === id) ?? fail(`walk.json has no node "${id}"`);
  g.name = 'Walk, steered by speed and turn-rate inputs';
  g.description =
    `The simulated walk of walk.json with two inputs: speed, the desired walking speed (m/s, ` +
    `${SPEED.min} to ${SPEED.max}; it sets the desired COM velocity and shortens the steps as it rises), and turn_rate (rad/s, left +), integrated into the desired heading that the ` +
    `root's yaw goal tracks. Built by scripts/build-walk-steer.mjs.`;
  const fwd = node('forward_velocity');
  const speed = fwd.params.value;
  fwd.type = 'input';
  fwd.label = 'Desired speed (m/s)';
  fwd.params = { name: 'speed', min: SPEED.min, max: SPEED.max, default: speed };
  const err = node('heading_error');
  const [x, y] = err.position;
  // wrapped: past half a turn the desired heading and the pelvis's (-pi..pi) part ways,
  // and a plain difference would turn the walker back the long way round
  err.type = 'angle_difference';
  err.label = 'desired heading - heading (wrapped)';
  delete err.params;
  g.nodes.push(
    { id: 'turn_rate', type: 'input', position: [x - 560, y + 120], label: 'Turn rate (rad/s, left +)', params: { name: 'turn_rate', min: TURN.min, max: TURN.max, default: 0 } },
    { id: 'desired_heading', type: 'integrate', position: [x - 280, y + 120], label: 'Desired heading (rad, wraps round)', params: { min: -Math.PI, max: Math.PI, wrap: true } },
  );
  const swing = node('swing_z');
  const [sx, sy] = swing.position;
  g.nodes.push(
    { id: 'speed_to_velocity', type: 'gain', position: [fwd.position[0] + 260, fwd.position[1]], label: 'desired COM velocity (m/s)', params: { gain: CV_GAIN } },
    { id: 'step_scale', type: 'gain', position: [sx - 280, sy + 120], label: 'step length scale', params: { gain: -STEP_SLOPE, offset: 1 + STEP_SLOPE * speed } },
    { id: 'swing_z_scaled', type: 'multiply', position: [sx + 200, sy + 60], label: 'swing forward goal, scaled' },
  );
  for (const e of g.edges) {
    if (e.from === 'swing_z.out') e.from = 'swing_z_scaled.out';
    if (e.from === 'forward_velocity.out' && e.to === 'forward_velocity_out.in') e.from = 'speed_to_velocity.out';
  }
  g.edges.push(
    { from: 'forward_velocity.out', to: 'speed_to_velocity.in' },
    { from: 'forward_velocity.out', to: 'step_scale.in' },
    { from: 'step_scale.out', to: 'swing_z_scaled.in' },
    { from: 'swing_z.out', to: 'swing_z_scaled.in' },
  );
  g.editor?.frames?.find((f) => f.nodes.includes('swing_z'))?.nodes.push('step_scale', 'swing_z_scaled');
  g.editor?.frames?.find((f) => f.nodes.includes('forward_velocity'))?.nodes.push('speed_to_velocity');
  g.edges = g.edges.filter((e) => e.to !== 'heading_error.in');
  g.edges.push(
    { from: 'turn_rate.out', to: 'desired_heading.in' },
    { from: 'desired_heading.out', to: 'heading_error.a' },
    { from: 'root.heading', to: 'heading_error.b' },
  );
  g.editor?.frames?.find((f) => f.nodes.includes('heading_error'))?.nodes.push('turn_rate', 'desired_heading');
  fs.writeFileSync(OUT, `${JSON.stringify(g, null, 1)}\n`);
  log(`wrote ${path.relative(ROOT, OUT)}: speed ${SPEED.min}..${SPEED.max} m/s (default ${speed}), turn_rate ${TURN.min}..${TURN.max} rad/s`);
});
