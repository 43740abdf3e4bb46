#!/usr/bin/env node
// graphs/walk-terrain.json: the simulated walk (graphs/walk.json) with feedback from the
// terrain sensors (docs/world-format.md, "Terrain sensors"), one network for every world.
// Each swing foot's height goal gets the rise of the ground it is over or about to reach
// (the higher of `ground_under_foot.rise` and `ground_ahead.rise`), a clearance when the
// ground ahead is higher and a share of the drop when it is lower; an incline made of the
// slope under the pelvis (`ground_slope.along`) and the smoothed rise ahead tilts the torso,
// shifts the swing hip, sets the speed and the step length and bends the knees downhill; a
// drop ahead (a step down) leans the torso back, shortens the steps and bends the knees.
// On the flat ground every terrain term is exactly 0 and it moves as walk.json, bit for bit
// (tests/it/walk_terrain.rs). Rebuild after changing walk.json:
//   node scripts/build-walk-terrain.mjs && node scripts/arrange-graphs.mjs graphs/walk-terrain.json
// WALK_TERRAIN_VALUES='{"lean": 0.3}' node scripts/build-walk-terrain.mjs /tmp/x.json writes a
// variant with some values replaced (for tuning).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { ROOT, fail, log, main } from './lib/util.mjs';

const WALK = path.join(ROOT, 'graphs', 'walk.json');
const OUT = path.join(ROOT, 'graphs', 'walk-terrain.json');

/** The feedback's values: a random search with local refinement (hand-run, as the walk's own
 *  tuning, docs/physics.md): first broad samples on the 15 cm stairs down, then runs of 9 to
 *  15 s on every shipped world but the beam and the ice and on ten worlds like them
 *  (`variants()` in scripts/build-worlds.mjs: other risers and treads down, the 12 cm stairs
 *  up and 12 degree slope down, two other rubbles), a candidate kept only while every
 *  shipped world stays crossed without a fall; checked with 20 s runs on every shipped world
 *  and every variant (scripts/measure-worlds.mjs, docs/world-format.md). */
export const VALUES = {
  /** extra swing lift per metre that the ground ahead of the swing foot rises above the
   *  ground under it (m/m): the toe clears a riser it would otherwise catch */
  clearance: 2.0368,
  /** most extra lift (m) */
  clearanceMax: 0.0579,
  /** the share of a drop ahead (the ground ahead below the ground under the swing foot)
   *  the swing goal reaches down before the foot is over it (below 0: it lifts that share
   *  more, clearing the edge it steps off) */
  downAhead: -0.1325,
  /** the incline (rad, uphill +) is alongIncline x the slope under the pelvis plus
   *  riseIncline x the smoothed rise ahead (rad per m): stairs have flat treads, so the
   *  slope alone misses them */
  alongIncline: 0.2229,
  riseIncline: 1.2496,
  /** time constant (s) of the smoothing of the rise ahead, which jumps at every riser */
  riseSmooth: 0.595,
  /** torso lean per radian of incline (rad/rad; above 0 leans forward uphill, below 0 back) */
  lean: -0.1115,
  /** swing hip sagittal target per radian of incline (rad/rad; uphill reaches further up) */
  hipSlope: 0.6669,
  /** desired forward velocity per radian of incline (m/s per rad): slower downhill */
  velocity: 0.5955,
  /** swing foot forward goal scale per radian of incline (1/rad): longer steps downhill,
   *  shorter uphill */
  stepIncline: -0.2475,
  /** more knee bend per radian of downhill (rad/rad), so the stance leg lowers the body; its
   *  incline weighs the slope by kneeAlong and the rise ahead as above */
  kneeDown: 1.3402,
  kneeAlong: 0.0783,
  /** a drop ahead: ground_ahead.rise less dropSlope x the slope under the pelvis (m per
   *  rad; a slope down reads a drop too, stairs have flat treads), at most 0, smoothed over
   *  dropSmooth s; 0 on the flat ground */
  dropSlope: -0.0059,
  dropSmooth: 0.11,
  /** per metre of drop: torso lean back (rad/m), slower (m/s per m), more knee bend (rad/m),
   *  swing hip target (rad/m), shorter steps (step scale per m) and sagittal velocity
   *  feedback (gain per m), searched on the stairs down and the 10 degree slope down */
  dropLean: 1.1115,
  dropVelocity: 0.3312,
  dropKnee: 0.5533,
  dropHip: 1.1986,
  dropStep: 6.1219,
  dropCv: -2.2147,
};

/** walk.json with the terrain feedback of `values`. */
export function build(values = VALUES) {
  const walk = JSON.parse(fs.readFileSync(WALK, 'utf8'));
  const g = structuredClone(walk);
  const node = (id) => g.nodes.find((n) => n.id === id) ?? fail(`walk.json has no node "${id}"`);
  const frame = (id) => g.editor?.frames?.find((f) => f.nodes.includes(id))?.nodes ?? [];
  g.name = 'Walk over terrain';
  g.description =
    `The simulated walk of walk.json reading the terrain, the same network on every world (terrain sensors, docs/world-format.md). ` +
    `Swing height: each swing foot's height goal is raised by the higher of the ground's rise under that foot (ground_under_foot.rise) and 0.3 m ahead of it ` +
    `(ground_ahead.rise), so it lifts over a step or slab and lands at the height of the ground under it; plus ${values.clearance} m per metre that the ground ahead rises above ` +
    `the ground under the foot (at most ${values.clearanceMax} m), so the toe clears a riser; and ${values.downAhead} x a drop ahead (` +
    (values.downAhead < 0 ? `below 0: the foot lifts that share more, clearing the edge it steps off). ` : `so it reaches down a step before it is over it). `) +
    `Incline: ${values.alongIncline} x the slope along the heading under the pelvis (ground_slope.along) plus ${values.riseIncline} rad per metre of the rise ahead smoothed over ` +
    `${values.riseSmooth} s (stairs have flat treads, so the slope alone misses them). The incline leans the torso (${values.lean} rad/rad), moves the swing hip's sagittal target ` +
    `(${values.hipSlope} rad/rad), sets the desired velocity (${values.velocity} m/s per rad: slower downhill) and the step length (x 1 ${values.stepIncline < 0 ? '-' : '+'} ${Math.abs(values.stepIncline)} x incline), ` +
    `and downhill bends the knees (${values.kneeDown} rad/rad, the slope weighed ${values.kneeAlong}) so the stance leg lowers the body. ` +
    `Drop ahead (m, at most 0): the rise ahead less ${values.dropSlope} x the slope along the heading, smoothed over ${values.dropSmooth} s; per metre of it the torso leans back ` +
    `${values.dropLean} rad, the desired velocity changes by ${values.dropVelocity} m/s, the knees bend ${values.dropKnee} rad more, the swing hip target moves ${values.dropHip} rad, ` +
    `the step length scale changes by ${values.dropStep} and ${values.dropCv} x the drop x the sagittal COM velocity joins the balance feedback. ` +
    `On the flat ground every terrain reading is 0 and it moves exactly as walk.json (same push limits). Built by scripts/build-walk-terrain.mjs.`;

  // Swing height: swing_y + max(rise under the foot, rise ahead) + clearance.
  const sy = node('swing_y').position;
  const add = (...nodes) => {
    g.nodes.push(...nodes);
    frame('swing_y').push(...nodes.map((n) => n.id));
  };
  const edges = [];
  // The sensors and the incline made of them share a frame that takes no input from another
  // (every wire between frames then runs one way, as Arrange lays them out).
  const terrain = { id: 'terrain', label: 'Terrain: sensors and the incline', nodes: [] };
  g.editor?.frames?.push(terrain);
  const sense = (...nodes) => {
    g.nodes.push(...nodes);
    terrain.nodes.push(...nodes.map((n) => n.id));
  };
  sense({ id: 'ahead', type: 'ground_ahead', position: [sy[0] - 560, sy[1] + 500], label: 'ground ahead of the swing foot' });
  for (const side of ['left', 'right']) {
    const p = (id) => `${side}_${id}`;
    sense({ id: p('under'), type: 'ground_under_foot', position: [sy[0] - 560, sy[1] + (side === 'left' ? 300 : 400)], params: { foot: `${side}_foot` }, label: `ground under the ${side} foot` });
    add(
      { id: p('ground_lift'), type: 'max', position: [sy[0] - 280, sy[1] + 300], label: `${side} swing: rise of the ground under or ahead` },
      { id: p('step_up'), type: 'subtract', position: [sy[0] - 280, sy[1] + 400], label: `${side} swing: rise ahead above the ground under it` },
      { id: p('clearance'), type: 'gain', position: [sy[0] - 80, sy[1] + 400], params: { gain: values.clearance }, label: `${side} swing: clearance` },
      { id: p('clearance_limit'), type: 'clamp', position: [sy[0] + 80, sy[1] + 400], params: { min: 0, max: values.clearanceMax } },
      { id: p('drop'), type: 'clamp', position: [sy[0] - 80, sy[1] + 480], params: { min: -1, max: 0 }, label: `${side} swing: drop ahead` },
      { id: p('drop_reach'), type: 'gain', position: [sy[0] + 80, sy[1] + 480], params: { gain: values.downAhead }, label: `${side} swing: reach down` },
      { id: p('swing_y_terrain'), type: 'add', position: [sy[0] + 200, sy[1] + (side === 'left' ? 200 : 300)], label: `${side} swing height over the terrain` },
    );
    edges.push(
      { from: `${p('under')}.rise`, to: `${p('ground_lift')}.in` },
      { from: 'ahead.rise', to: `${p('ground_lift')}.in` },
      { from: 'ahead.rise', to: `${p('step_up')}.a` },
      { from: `${p('under')}.rise`, to: `${p('step_up')}.b` },
      { from: `${p('step_up')}.out`, to: `${p('clearance')}.in` },
      { from: `${p('clearance')}.out`, to: `${p('clearance_limit')}.in` },
      { from: 'swing_y.out', to: `${p('swing_y_terrain')}.in` },
      { from: `${p('ground_lift')}.out`, to: `${p('swing_y_terrain')}.in` },
      { from: `${p('clearance_limit')}.out`, to: `${p('swing_y_terrain')}.in` },
      { from: `${p('step_up')}.out`, to: `${p('drop')}.in` },
      { from: `${p('drop')}.out`, to: `${p('drop_reach')}.in` },
      { from: `${p('drop_reach')}.out`, to: `${p('swing_y_terrain')}.in` },
    );
    const e = g.edges.find((x) => x.from === 'swing_y.out' && x.to === `${side}_foot_y.low`) ?? fail(`walk.json: no swing_y -> ${side}_foot_y.low`);
    e.from = `${p('swing_y_terrain')}.out`;
  }

  // The incline: ground_slope.along + riseIncline * smooth(ground_ahead.rise).
  const st = node('sagittal_torso').position;
  g.nodes.push(
    { id: 'slope', type: 'ground_slope', position: [st[0], st[1] + 250], label: 'slope under the pelvis' },
    { id: 'slope_incline', type: 'gain', position: [st[0] + 150, st[1] + 250], params: { gain: values.alongIncline }, label: 'slope as an incline' },
    { id: 'rise_smooth', type: 'smooth', position: [st[0], st[1] + 350], params: { time_constant: values.riseSmooth }, label: 'rise ahead, smoothed' },
    { id: 'rise_incline', type: 'gain', position: [st[0] + 150, st[1] + 350], params: { gain: values.riseIncline }, label: 'rise ahead as an incline' },
    { id: 'incline', type: 'add', position: [st[0] + 250, st[1] + 300], label: 'incline (rad, uphill +)' },
    { id: 'slope_lean', type: 'gain', position: [st[0] + 350, st[1] + 250], params: { gain: values.lean }, label: 'lean into the incline' },
    { id: 'torso_pitch', type: 'add', position: [st[0] + 300, st[1]], label: 'torso pitch with the incline' },
  );
  frame('sagittal_torso').push('slope_lean', 'torso_pitch');
  terrain.nodes.push('slope', 'slope_incline', 'rise_smooth', 'rise_incline', 'incline');
  const te = g.edges.find((x) => x.from === 'sagittal_torso.out' && x.to === 'sagittal_torso_out.in') ?? fail('walk.json: no sagittal_torso -> out');
  te.from = 'torso_pitch.out';
  edges.push(
    { from: 'ahead.rise', to: 'rise_smooth.in' },
    { from: 'rise_smooth.out', to: 'rise_incline.in' },
    { from: 'slope.along', to: 'slope_incline.in' },
    { from: 'slope_incline.out', to: 'incline.in' },
    { from: 'rise_incline.out', to: 'incline.in' },
    { from: 'incline.out', to: 'slope_lean.in' },
    { from: 'sagittal_torso.out', to: 'torso_pitch.in' },
    { from: 'slope_lean.out', to: 'torso_pitch.in' },
  );

  if (values.velocity) {
    const fv = node('forward_velocity').position;
    g.nodes.push(
      { id: 'incline_velocity', type: 'gain', position: [fv[0], fv[1] - 100], params: { gain: values.velocity }, label: 'velocity with the incline' },
      { id: 'desired_velocity', type: 'add', position: [fv[0] + 130, fv[1] - 50], label: 'desired velocity on the incline' },
    );
    frame('forward_velocity').push('incline_velocity', 'desired_velocity');
    const ve = g.edges.find((x) => x.from === 'forward_velocity.out' && x.to === 'forward_velocity_out.in') ?? fail('walk.json: no forward_velocity -> out');
    ve.from = 'desired_velocity.out';
    edges.push(
      { from: 'incline.out', to: 'incline_velocity.in' },
      { from: 'forward_velocity.out', to: 'desired_velocity.in' },
      { from: 'incline_velocity.out', to: 'desired_velocity.in' },
    );
  }

  if (values.kneeDown) {
    const sk = node('stance_knee').position;
    g.nodes.push(
      { id: 'knee_slope', type: 'gain', position: [sk[0] - 500, sk[1] + 60], params: { gain: values.kneeAlong }, label: 'slope for the knee' },
      { id: 'knee_incline', type: 'add', position: [sk[0] - 380, sk[1] + 60], label: 'incline for the knee' },
      { id: 'downhill', type: 'clamp', position: [sk[0] - 250, sk[1] + 60], params: { min: -2, max: 0 }, label: 'downhill incline (rad, <= 0)' },
      { id: 'knee_down', type: 'gain', position: [sk[0] - 120, sk[1] + 60], params: { gain: -values.kneeDown }, label: 'knee bend going down' },
      { id: 'knee_terrain', type: 'add', position: [sk[0] + 100, sk[1] + 30], label: 'knee angle on the incline' },
    );
    frame('stance_knee').push('knee_slope', 'knee_incline', 'downhill', 'knee_down', 'knee_terrain');
    const ke = g.edges.find((x) => x.from === 'stance_knee.out' && x.to === 'knees_out.in') ?? fail('walk.json: no stance_knee -> knees_out');
    ke.from = 'knee_terrain.out';
    edges.push(
      { from: 'slope.along', to: 'knee_slope.in' },
      { from: 'knee_slope.out', to: 'knee_incline.in' },
      { from: 'rise_incline.out', to: 'knee_incline.in' },
      { from: 'knee_incline.out', to: 'downhill.in' },
      { from: 'downhill.out', to: 'knee_down.in' },
      { from: 'stance_knee.out', to: 'knee_terrain.in' },
      { from: 'knee_down.out', to: 'knee_terrain.in' },
    );
  }
  if (values.stepIncline) {
    const sz = node('swing_z').position;
    g.nodes.push(
      { id: 'step_scale', type: 'gain', position: [sz[0] - 250, sz[1] + 120], params: { gain: values.stepIncline, offset: 1 }, label: 'step length scale on the incline' },
      { id: 'swing_z_terrain', type: 'multiply', position: [sz[0] + 150, sz[1] + 60], label: 'swing forward goal on the incline' },
    );
    frame('swing_z').push('step_scale', 'swing_z_terrain');
    for (const e of g.edges) if (e.from === 'swing_z.out') e.from = 'swing_z_terrain.out';
    edges.push(
      { from: 'incline.out', to: 'step_scale.in' },
      { from: 'step_scale.out', to: 'swing_z_terrain.in' },
      { from: 'swing_z.out', to: 'swing_z_terrain.in' },
    );
  }
  if (values.hipSlope) {
    const sf = node('sagittal_feedback').position;
    g.nodes.push(
      { id: 'slope_hip', type: 'gain', position: [sf[0], sf[1] - 150], params: { gain: values.hipSlope }, label: 'swing hip with the slope' },
      { id: 'sagittal_with_slope', type: 'add', position: [sf[0] + 130, sf[1] - 150], label: 'swing hip target with the slope' },
    );
    frame('sagittal_feedback').push('slope_hip', 'sagittal_with_slope');
    for (const e of g.edges) if (e.from === 'sagittal_feedback.out' && e.to.startsWith('sagittal_to_')) e.from = 'sagittal_with_slope.out';
    edges.push(
      { from: 'incline.out', to: 'slope_hip.in' },
      { from: 'sagittal_feedback.out', to: 'sagittal_with_slope.in' },
      { from: 'slope_hip.out', to: 'sagittal_with_slope.in' },
    );
  }
  if (values.dropSmooth) {
    // A drop ahead (ground_ahead.rise below 0, smoothed): stairs down need shorter steps, a
    // slower, more upright body, bent knees and a stronger velocity feedback (Yin et al. 2007,
    // SIMBICON on steps). On the flat ground the drop is 0 and so is every term below.
    const sy2 = node('sagittal_torso').position;
    g.nodes.push(
      { id: 'drop_ahead', type: 'clamp', position: [sy2[0] - 150, sy2[1] + 450], params: { min: -1, max: 0 }, label: 'drop ahead (m, <= 0)' },
      { id: 'drop_smooth', type: 'smooth', position: [sy2[0], sy2[1] + 450], params: { time_constant: values.dropSmooth }, label: 'drop ahead, smoothed' },
    );
    // A slope down also reads a drop ahead; the pelvis is on a flat tread on stairs, so
    // taking out dropSlope x the slope under it leaves the steps.
    g.nodes.push(
      { id: 'drop_slope', type: 'gain', position: [sy2[0] - 400, sy2[1] + 500], params: { gain: -(values.dropSlope ?? 0) }, label: 'drop the slope explains' },
      { id: 'step_drop', type: 'add', position: [sy2[0] - 280, sy2[1] + 450], label: 'rise ahead less the slope' },
    );
    terrain.nodes.push('drop_slope', 'step_drop', 'drop_ahead', 'drop_smooth');
    edges.push(
      { from: 'ahead.rise', to: 'step_drop.in' },
      { from: 'slope.along', to: 'drop_slope.in' },
      { from: 'drop_slope.out', to: 'step_drop.in' },
      { from: 'step_drop.out', to: 'drop_ahead.in' },
      { from: 'drop_ahead.out', to: 'drop_smooth.in' },
    );
    const term = (id, gain, to, label) => {
      if (!gain) return;
      const at = node(to.split('.')[0]).position;
      g.nodes.push({ id, type: 'gain', position: [at[0] - 120, at[1] + 120], params: { gain }, label });
      frame(to.split('.')[0]).push(id);
      edges.push({ from: 'drop_smooth.out', to: `${id}.in` }, { from: `${id}.out`, to });
    };
    term('drop_lean', values.dropLean, 'torso_pitch.in', 'lean back over a drop');
    if (values.velocity) term('drop_velocity', values.dropVelocity, 'desired_velocity.in', 'slower over a drop');
    if (values.kneeDown) term('drop_knee', -values.dropKnee, 'knee_terrain.in', 'knee bend over a drop');
    if (values.hipSlope) term('drop_hip', values.dropHip, 'sagittal_with_slope.in', 'swing hip over a drop');
    if (values.stepIncline && values.dropStep) {
      const sz = node('swing_z').position;
      g.nodes.push({ id: 'step_scale_drop', type: 'add', position: [sz[0] - 50, sz[1] + 160], label: 'step length scale with the drop' });
      frame('swing_z').push('step_scale_drop');
      const se = g.edges.concat(edges).find((x) => x.from === 'step_scale.out' && x.to === 'swing_z_terrain.in');
      se.from = 'step_scale_drop.out';
      edges.push({ from: 'step_scale.out', to: 'step_scale_drop.in' });
      term('drop_step', values.dropStep, 'step_scale_drop.in', 'shorter steps over a drop');
    }
    if (values.dropCv) {
      const sf = node('sagittal_feedback').position;
      g.nodes.push(
        { id: 'drop_cv_product', type: 'multiply', position: [sf[0] - 150, sf[1] + 150], label: 'velocity x drop' },
        { id: 'drop_cv', type: 'gain', position: [sf[0], sf[1] + 150], params: { gain: values.dropCv }, label: 'more velocity feedback over a drop' },
      );
      frame('sagittal_feedback').push('drop_cv_product', 'drop_cv');
      edges.push(
        { from: 'vel.sagittal', to: 'drop_cv_product.in' },
        { from: 'drop_smooth.out', to: 'drop_cv_product.in' },
        { from: 'drop_cv_product.out', to: 'drop_cv.in' },
        { from: 'drop_cv.out', to: 'sagittal_feedback.in' },
      );
    }
  }
  g.edges.push(...edges);
  return g;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  await main(() => {
    const out = process.argv[2] ? path.resolve(process.argv[2]) : OUT;
    const values = process.env.WALK_TERRAIN_VALUES ? { ...VALUES, ...JSON.parse(process.env.WALK_TERRAIN_VALUES) } : VALUES;
    fs.writeFileSync(out, `${JSON.stringify(build(values), null, 1)}\n`);
    log(`wrote ${path.relative(ROOT, out)}`);
  });
}
