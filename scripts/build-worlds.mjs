#!/usr/bin/env node
// The shipped worlds (worlds/*.json, mnet-world/1, docs/world-format.md), written by this
// script so that their numbers are made the same way every time: slopes, stairs, rubble
// (random slabs from a seeded generator: the same file on every run), a narrow beam and ice.
// Each starts flat for 1.5 m in front of the character (it starts at the origin facing +z),
// on the ground or on a platform at the feature's starting height. `crossAt` (the COM's z
// once across, a metre past the feature's end) and `stayOn` (the beam: the feet must stay
// on it) are what scripts/measure-worlds.mjs checks.
//   node scripts/build-worlds.mjs          write worlds/*.json
//   node scripts/build-worlds.mjs --check  fail if a file differs from what it would write
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { ROOT, fail, log, main } from './lib/util.mjs';

const OUT = path.join(ROOT, 'worlds');
/** Where every feature starts (m along +z): the flat run-up. */
const START = 1.5;
/** Width of slopes, stairs and platforms (m). */
const WIDTH = 4;
/** Platforms behind the start reach this far back (m). */
const BACK = -1.5;
/** Flat ground or plateau after a feature (m): longer than a 20 s walk goes past it. */
const AFTER = 20;
/** Horizontal run of a slope (m). */
const SLOPE_RUN = 5;
/** Thickness of a ramp box (m). */
const RAMP = 0.3;
/** Steps (risers) of a stair and the depth of a tread (m). */
const STEPS = 8;
const TREAD = 0.3;
/** Length of the rubble field, the beam and the ice (m). */
const FIELD = 6;

const r5 = (v) => Math.round(v * 1e5) / 1e5 || 0;
const vec = (a) => a.map(r5);
const deg = (d) => (d * Math.PI) / 180;

function box(size, position, rotation) {
  const b = { size: vec(size), position: vec(position) };
  if (rotation && rotation.some((x) => x !== 0)) b.rotation = vec(rotation);
  return b;
}

/** A ramp of angle `a` (rad, > 0 rising along +z) whose top face runs from (z0, y0) for `run`
 *  metres along z. The box is rotated about x (three.js Euler XYZ [-a, 0, 0] rises along +z);
 *  its ends reach into the ground or the platforms it joins. */
function ramp(a, z0, y0, run) {
  const len = run / Math.cos(Math.abs(a));
  const [c, s] = [Math.cos(a), Math.sin(a)];
  // The centre is the top near edge minus R * (0, RAMP/2, -len/2), R = Rx(-a).
  const y = y0 - ((RAMP / 2) * c - (len / 2) * s);
  const z = z0 - (-(RAMP / 2) * s - (len / 2) * c);
  return box([WIDTH, RAMP, len], [0, y, z], [-a, 0, 0]);
}

/** A platform of height `h` from z = `z0` to `z1`, `w` wide. */
const platform = (h, z0, z1, w = WIDTH) => box([w, h, z1 - z0], [0, h / 2, (z0 + z1) / 2]);

function slope(degrees, up) {
  const a = deg(degrees);
  const rise = SLOPE_RUN * Math.tan(a);
  const end = START + SLOPE_RUN;
  const boxes = up
    ? [ramp(a, START, 0, SLOPE_RUN), platform(rise, end, end + AFTER)]
    : [platform(rise, BACK, START), ramp(-a, START, rise, SLOPE_RUN)];
  const way = up ? 'up' : 'down';
  return {
    name: `slope-${way}-${degrees}`,
    description: `A ${degrees} degree slope ${way} (${r5(rise)} m over ${SLOPE_RUN} m from z = ${START} m to ${end} m), then flat.`,
    boxes,
    crossAt: end + 1,
  };
}

function stairs(cm, up, tread = TREAD) {
  const h = cm / 100;
  const top = STEPS * h;
  const end = START + (STEPS - 1) * tread;
  const boxes = [];
  if (up) {
    for (let k = 1; k < STEPS; k++) boxes.push(platform(k * h, START + (k - 1) * tread, START + k * tread));
    boxes.push(platform(top, end, end + AFTER));
  } else {
    boxes.push(platform(top, BACK, START));
    for (let k = 1; k < STEPS; k++) boxes.push(platform(top - k * h, START + (k - 1) * tread, START + k * tread));
  }
  const way = up ? 'up' : 'down';
  return {
    name: `stairs-${way}-${cm}cm${tread === TREAD ? '' : `-tread-${r5(tread * 100)}cm`}`,
    description: `${STEPS} steps of ${cm} cm ${way} (treads of ${r5(tread * 100)} cm from z = ${START} m, ${r5(top)} m in all), then flat.`,
    boxes,
    crossAt: end + 1,
  };
}

/** mulberry32: a small seeded generator, so the rubble is the same on every run. */
function random(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function rubble(seed = 20240613) {
  const rnd = random(seed);
  const between = (a, b) => a + (b - a) * rnd();
  const cell = 0.4;
  const boxes = [];
  for (let z = START + cell / 2; z < START + FIELD; z += cell) {
    for (let x = -1.2 + cell / 2; x < 1.2; x += cell) {
      if (rnd() < 0.25) continue;
      const t = between(0.02, 0.05);
      const size = [between(0.25, 0.45), t, between(0.25, 0.45)];
      const at = [x + between(-0.08, 0.08), t / 2, z + between(-0.08, 0.08)];
      boxes.push(box(size, at, [0, between(-0.6, 0.6), 0]));
    }
  }
  return {
    name: seed === 20240613 ? 'rubble' : `rubble-${seed}`,
    description: `Random slabs 2 to 5 cm thick, 25 to 45 cm across and turned, over ${FIELD} m from z = ${START} m (seeded: scripts/build-worlds.mjs).`,
    boxes,
    crossAt: START + FIELD + 1,
  };
}

function beam() {
  const h = 0.2;
  const end = START + FIELD;
  return {
    name: 'beam',
    description: `A beam 20 cm wide and ${h * 100} cm high from z = ${START} m to ${end} m between two platforms 1.5 m wide.`,
    boxes: [platform(h, BACK, START, 1.5), platform(h, START, end, 0.2), platform(h, end, end + AFTER, 1.5)],
    crossAt: end + 1,
    // On the beam, a foot on the ground beside it (its centre below 10 cm) has stepped off.
    stayOn: { from: START, to: end, footAbove: h / 2 },
  };
}

function ice() {
  return {
    name: 'ice',
    description: 'Flat ground as slippery as ice: friction 0.2 (the walk is made on 0.9).',
    ground_friction: 0.2,
    boxes: [],
    crossAt: START + FIELD + 1,
  };
}

const withCrossing = ({ crossAt, stayOn, ...w }) => ({
  crossAt: r5(crossAt),
  stayOn: stayOn ?? null,
  world: { format: 'mnet-world/1', ...w },
});

/** Every shipped world with where it counts as crossed. */
export function worlds() {
  return [
    slope(5, true),
    slope(5, false),
    slope(10, true),
    slope(10, false),
    stairs(10, true),
    stairs(10, false),
    stairs(15, true),
    stairs(15, false),
    rubble(),
    beam(),
    ice(),
  ].map(withCrossing);
}

/** Worlds like the shipped ones that are not shipped (other angles, risers, treads and
 *  rubble), to see how a graph made on the shipped ones does on terrain it has not met. */
export function variants() {
  return [
    ...[3, 7, 12].flatMap((d) => [slope(d, true), slope(d, false)]),
    ...[5, 8, 12, 17].flatMap((cm) => [stairs(cm, true), stairs(cm, false)]),
    ...[0.25, 0.35].flatMap((t) => [stairs(10, true, t), stairs(10, false, t), stairs(15, true, t), stairs(15, false, t)]),
    ...[1, 2, 3].map((seed) => rubble(seed)),
  ].map(withCrossing);
}

/** One world as its file's text. */
export const text = (world) =>
  `{\n${Object.entries(world)
    .map(([k, v]) =>
      Array.isArray(v) && v.length
        ? `  ${JSON.stringify(k)}: [\n${v.map((b) => `    ${JSON.stringify(b)}`).join(',\n')}\n  ]`
        : `  ${JSON.stringify(k)}: ${JSON.stringify(v)}`,
    )
    .join(',\n')}\n}\n`;

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  await main(() => {
    const check = process.argv.includes('--check');
    fs.mkdirSync(OUT, { recursive: true });
    for (const { world } of worlds()) {
      const file = path.join(OUT, `${world.name}.json`);
      const want = text(world);
      if (check) {
        const have = fs.existsSync(file) ? fs.readFileSync(file, 'utf8') : '';
        if (have !== want) fail(`${path.relative(ROOT, file)} is not what scripts/build-worlds.mjs writes; run it`);
      } else {
        fs.writeFileSync(file, want);
        log(`${path.relative(ROOT, file)}: ${world.boxes.length} boxes`);
      }
    }
  });
}
