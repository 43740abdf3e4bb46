// The runtime package as a user gets it: `npm pack` in packages/runtime, the tarball
// installed into an empty folder, imported from plain Node. Its walk must be the native
// CLI's (`mnet run --record`) bit for bit, stepped in chunks that are not whole frames
// (the fixed-step accumulation), and bad documents must reject with the core's message.
//
// Run by `npm test` (suite "runtime") after the wasm, the package and the native builds;
// by hand: node --test scripts/runtime/
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { MNET } from '../lib/steps.mjs';
import { RUNTIME_DIR } from '../lib/runtime-package.mjs';
import { ROOT } from '../lib/util.mjs';

const SECONDS = 10;
const WALK = path.join(ROOT, 'graphs', 'walk.json');
const ELBOW = path.join(ROOT, 'sim-core', 'tests', 'fixtures', 'stand-elbow-input.json');
const HUMANOID = path.join(ROOT, 'sim-core', 'characters', 'humanoid.json');
let dir;

/** Run `code` (an ES module) with plain Node inside the install folder; its stdout as JSON. */
function inInstall(code) {
  const file = path.join(dir, `check-${Math.random().toString(36).slice(2)}.mjs`);
  fs.writeFileSync(file, code);
  return JSON.parse(execFileSync(process.execPath, [file], { cwd: dir, encoding: 'utf8', maxBuffer: 64 << 20 }));
}

before(() => {
  assert.ok(fs.existsSync(path.join(RUNTIME_DIR, 'dist', 'index.js')), 'packages/runtime/dist is missing: node scripts/build-runtime.mjs');
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mnet-runtime-'));
  const packed = JSON.parse(execFileSync('npm', ['pack', '--json', '--pack-destination', dir], { cwd: RUNTIME_DIR, encoding: 'utf8' }));
  const tarball = path.join(dir, packed[0].filename);
  const app = path.join(dir, 'app');
  fs.mkdirSync(app);
  fs.writeFileSync(path.join(app, 'package.json'), JSON.stringify({ name: 'a-game', private: true, type: 'module' }));
  // No registry needed: the package has no dependencies (three is an optional peer).
  execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', tarball], { cwd: app, stdio: 'pipe' });
  dir = app;
});

after(() => fs.rmSync(path.dirname(dir), { recursive: true, force: true }));

test('the installed tarball holds no .wasm file and nothing outside dist/', () => {
  const pkg = path.join(dir, 'node_modules', '@motion-networks', 'runtime');
  const files = fs.readdirSync(pkg, { recursive: true });
  assert.ok(files.includes(path.join('dist', 'index.js')));
  assert.ok(files.includes(path.join('dist', 'index.d.ts')));
  assert.deepEqual(files.filter((f) => f.endsWith('.wasm')), []);
  assert.deepEqual(files.filter((f) => !f.startsWith('dist') && !['package.json', 'README.md'].includes(f)), []);
});

test(`the walk through the package (${SECONDS} s, stepped 1/144 s at a time) = mnet run --record, bit for bit`, () => {
  assert.ok(fs.existsSync(MNET), `${MNET} is missing: build sim-core natively first (cargo build --release)`);
  const rec = path.join(dir, 'rec.json');
  execFileSync(MNET, ['run', WALK, '--seconds', String(SECONDS), '--record', rec, '--json'], { encoding: 'utf8', maxBuffer: 64 << 20 });
  const recording = JSON.parse(fs.readFileSync(rec, 'utf8'));
  const perSecond = Math.round(recording.anim_hz);
  // serde_json writes each f32 as its shortest round-tripping decimal: fround restores it.
  const native = recording.frames.filter((_, i) => i % perSecond === 0).map((f) => f.poses.map(Math.fround));

  const got = inInstall(`
    import fs from 'node:fs';
    import { createSimulation } from '@motion-networks/runtime';
    const sim = await createSimulation({ graph: fs.readFileSync(${JSON.stringify(WALK)}, 'utf8') });
    const flat = () => sim.bodies().flatMap((b) => [...b.position, ...b.rotation]);
    const out = [{ time: sim.time, poses: flat() }];
    for (let s = 1; s <= ${SECONDS}; s++) {
      for (let k = 0; k < 144; k++) sim.step(1 / 144);
      out.push({ time: sim.time, poses: flat() });
    }
    console.log(JSON.stringify({ out, fell: sim.fell, names: sim.bodies().map((b) => b.name) }));
    sim.dispose();
  `);
  assert.equal(got.fell, false, 'the walk does not fall');
  assert.equal(got.names[0], 'pelvis');
  assert.equal(native.length, SECONDS + 1);
  assert.equal(got.out.length, native.length);
  for (let s = 0; s < native.length; s++) {
    assert.ok(Math.abs(got.out[s].time - s) < 1e-4, `time after ${s} s of steps is ${got.out[s].time}`);
    const a = native[s];
    const b = got.out[s].poses;
    assert.equal(b.length, a.length, `pose size at ${s} s`);
    const i = a.findIndex((v, k) => !Object.is(v, b[k]));
    if (i >= 0) assert.fail(`first difference at ${s} s, body ${Math.floor(i / 7)} float ${i % 7}: native ${a[i]} vs package ${b[i]}`);
  }
});

test('bad documents and calls reject with the core\'s message; nothing is left half-made', () => {
  const got = inInstall(`
    import fs from 'node:fs';
    import { createSimulation } from '@motion-networks/runtime';
    const walk = JSON.parse(fs.readFileSync(${JSON.stringify(WALK)}, 'utf8'));
    const errors = {};
    const grab = async (name, fn) => {
      try { await fn(); errors[name] = null; } catch (e) { errors[name] = { isError: e instanceof Error, message: e.message }; }
    };
    await grab('unknownType', () => createSimulation({ graph: { format: 'mnet-graph/2', nodes: [{ id: 'a', type: 'nope' }] } }));
    await grab('notJson', () => createSimulation({ graph: '{"format": ' }));
    await grab('noGraph', () => createSimulation({}));
    await grab('character', () => createSimulation({ graph: walk, character: { bodies: [] } }));
    await grab('characterName', () => createSimulation({ graph: walk, character: '"robot"' }));
    // a character the core takes: the humanoid with a head twice as tall, and the shipped one by name
    const bigHead = JSON.parse(fs.readFileSync(${JSON.stringify(HUMANOID)}, 'utf8'));
    const head = bigHead.bodies.find((b) => b.name === 'head');
    head.size[1] *= 2;
    head.center[1] += head.size[1] / 4;
    const tall = await createSimulation({ graph: walk, character: bigHead });
    const headHeight = tall.bodyShapes().find((b) => b.name === 'head').size[1];
    tall.dispose();
    const named = await createSimulation({ graph: walk, character: 'humanoid' });
    const plain = await createSimulation({ graph: walk });
    named.step(1);
    plain.step(1);
    const sameAsPlain = JSON.stringify(named.bodies()) === JSON.stringify(plain.bodies());
    named.dispose();
    plain.dispose();
    await grab('world', () => createSimulation({ graph: walk, world: '{"terrain": "hills"}' }));
    // a world the core takes: one box 10 cm high under the start, embedded as an object
    const onBox = await createSimulation({ graph: walk, world: { format: 'mnet-world/1', name: 'box', boxes: [{ size: [2, 0.1, 2], position: [0, 0.05, 0], rotation: [0, 0, 0] }] } });
    const pelvisOnBox = onBox.bodies().find((b) => b.name === 'pelvis').position[1];
    onBox.dispose();
    const sim = await createSimulation({ graph: walk });
    const pelvisFlat = sim.bodies().find((b) => b.name === 'pelvis').position[1];
    await grab('push', () => sim.push({ body: 'nose', force: [1, 0, 0], duration: 0.2 }));
    await grab('pushForce', () => sim.push({ body: 'torso', force: [1, 0], duration: 0.2 }));
    await grab('setInput', () => sim.setInput('speed', 1.2));
    await grab('step', () => sim.step(-1));
    sim.step(0.5);
    const time = sim.time;
    sim.dispose();
    await grab('afterDispose', () => sim.step(0.1));
    console.log(JSON.stringify({ errors, time, raised: pelvisOnBox - pelvisFlat, headHeight, headRest: head.size[1], sameAsPlain }));
  `);
  const e = got.errors;
  for (const [name, v] of Object.entries(e)) assert.ok(v && v.isError, `${name}: expected a thrown Error, got ${JSON.stringify(v)}`);
  assert.match(e.unknownType.message, /node "a".*unknown node type "nope"/);
  // Text goes to the core as given: its parser's message, with the position.
  assert.match(e.notJson.message, /not valid JSON: EOF while parsing a value at line 1 column 11/);
  assert.match(e.noGraph.message, /`graph` is required/);
  // A bad character or world gets the core's errors, naming the place.
  assert.match(e.character.message, /character: not a character \(mnet-character\/1\): missing field `format`/);
  assert.match(e.characterName.message, /character: no shipped character "robot"; the shipped characters are humanoid, child, tall, stubby/);
  assert.ok(Math.abs(got.headHeight - got.headRest) < 1e-6, `the embedded character's own head: ${got.headHeight} m tall`);
  assert.ok(got.sameAsPlain, 'character "humanoid" moves exactly as no character field');
  assert.match(e.world.message, /world\.terrain: unknown field/);
  assert.match(e.world.message, /world\.format: missing/);
  // the character starts standing on the embedded box
  assert.ok(Math.abs(got.raised - 0.1) < 1e-3, `pelvis raised ${got.raised} m by a 10 cm box`);
  assert.match(e.push.message, /body "nose": no such body/);
  assert.match(e.pushForce.message, /force/);
  assert.match(e.setInput.message, /setInput: input "speed": no such input; the graph has no inputs/);
  assert.match(e.step.message, /seconds must be a finite number >= 0/);
  assert.match(e.afterDispose.message, /disposed/);
  // After six refused documents and bad calls, the next simulation runs as any other.
  assert.equal(got.time, 0.5);
});

test('reset({ here: true }) stands a felled walker up where it lies; reset() goes back to the start', () => {
  const got = inInstall(`
    import fs from 'node:fs';
    import { createSimulation } from '@motion-networks/runtime';
    const sim = await createSimulation({ graph: fs.readFileSync(${JSON.stringify(WALK)}, 'utf8') });
    const pelvis = () => sim.bodies().find((b) => b.name === 'pelvis').position;
    const start = pelvis();
    sim.step(4);
    sim.push({ body: 'torso', force: [1500, 0, 0], duration: 0.3 });
    sim.step(4);
    const fell = sim.fell;
    const lying = pelvis();
    sim.reset({ here: true });
    const here = { time: sim.time, fell: sim.fell, pelvis: pelvis() };
    sim.step(2);
    const walksOn = !sim.fell;
    sim.reset();
    console.log(JSON.stringify({ start, fell, lying, here, walksOn, back: pelvis() }));
  `);
  assert.ok(got.fell, 'a 1500 N side push fells the walk');
  assert.equal(got.here.time, 0);
  assert.equal(got.here.fell, false);
  assert.ok(Math.abs(got.here.pelvis[0] - got.lying[0]) < 1e-4 && Math.abs(got.here.pelvis[2] - got.lying[2]) < 1e-4, `stood up at ${got.here.pelvis} where it lay at ${got.lying}`);
  assert.ok(Math.abs(got.here.pelvis[1] - got.start[1]) < 1e-6, 'at the start pose\'s height');
  assert.ok(got.walksOn, 'it walks on from there');
  assert.deepEqual(got.back, got.start);
});

test('a graph input: listed with its range, set within it, refused outside it; the motion follows', () => {
  const got = inInstall(`
    import fs from 'node:fs';
    import { createSimulation } from '@motion-networks/runtime';
    const graph = fs.readFileSync(${JSON.stringify(ELBOW)}, 'utf8');
    const sim = await createSimulation({ graph });
    const still = await createSimulation({ graph });
    const before = sim.inputs();
    const errors = {};
    const grab = (name, fn) => { try { fn(); errors[name] = null; } catch (e) { errors[name] = e.message; } };
    grab('range', () => sim.setInput('elbow', 5));
    grab('nan', () => sim.setInput('elbow', NaN));
    grab('bool', () => sim.setInput('elbow', true));
    grab('unknown', () => sim.setInput('speed', 1));
    sim.setInput('elbow', -1.4);
    const after = sim.inputs();
    sim.step(1.5);
    still.step(1.5);
    const forearm = (s) => s.bodies().find((b) => b.name === 'left_lower_arm');
    const moved = Math.hypot(...forearm(sim).position.map((v, i) => v - forearm(still).position[i]));
    sim.reset();
    console.log(JSON.stringify({ before, after, reset: sim.inputs(), errors, moved }));
  `);
  // the core writes each f32 as its shortest round-tripping decimal
  assert.deepEqual(got.before, [{ name: 'elbow', min: -2.5, max: 0, default: -0.2, value: -0.2 }]);
  assert.equal(got.after[0].value, -1.4);
  assert.equal(got.reset[0].value, -0.2, 'a reset restores the default');
  assert.match(got.errors.range, /input "elbow": takes values from -2.5 to 0, found 5/);
  assert.match(got.errors.nan, /input "elbow": takes values from -2.5 to 0, found NaN/);
  assert.match(got.errors.bool, /input "elbow" takes a number, got true/);
  assert.match(got.errors.unknown, /input "speed": no such input; the graph's inputs are elbow/);
  assert.ok(got.moved > 0.05, `the forearm moved ${got.moved} m away from where it hangs at the default`);
});

test('controllers in sequence: controller() follows the same timeline as mnet run', () => {
  const swj = path.join(ROOT, 'graphs', 'stand-walk-jump.json');
  const native = JSON.parse(execFileSync(MNET, ['run', swj, '--seconds', '12', '--json'], { encoding: 'utf8' })).controllers;
  const got = inInstall(`
    import fs from 'node:fs';
    import { createSimulation } from '@motion-networks/runtime';
    const sim = await createSimulation({ graph: fs.readFileSync(${JSON.stringify(swj)}, 'utf8') });
    const walk = await createSimulation({ graph: fs.readFileSync(${JSON.stringify(WALK)}, 'utf8') });
    const starts = [];
    for (let i = 0; i < 12 * sim.animationHz; i++) {
      const frameTime = sim.time;
      sim.step(1 / sim.animationHz);
      const c = sim.controller();
      if (!starts.length || starts[starts.length - 1].name !== c.name) starts.push({ time: frameTime, name: c.name });
    }
    console.log(JSON.stringify({ starts, none: walk.controller() }));
  `);
  assert.deepEqual(got.starts.map((c) => c.name), native.map((c) => c.name));
  got.starts.forEach((c, i) => assert.ok(Math.abs(c.time - native[i].time) < 1e-4, `${c.name} at ${c.time} s, mnet ${native[i].time} s`));
  assert.equal(got.none, null, 'a graph without a sequence has no controller');
});

test('world(): the core\'s reading of the document\'s world (a shipped name resolved, defaults filled in)', () => {
  const got = inInstall(`
    import fs from 'node:fs';
    import { createSimulation } from '@motion-networks/runtime';
    const graph = fs.readFileSync(${JSON.stringify(WALK)}, 'utf8');
    const flat = await createSimulation({ graph });
    const slope = await createSimulation({ graph, world: '"slope-up-5"' });
    const own = await createSimulation({ graph, world: { format: 'mnet-world/1', ground_friction: 0.5, boxes: [{ size: [1, 0.1, 1], position: [0, 0.05, 3] }] } });
    console.log(JSON.stringify({ flat: flat.world(), slope: slope.world(), own: own.world() }));
  `);
  assert.deepEqual(got.flat.boxes, []);
  assert.equal(got.slope.name, 'slope-up-5');
  assert.equal(got.slope.boxes.length, 2);
  assert.equal(got.slope.boxes[0].rotation[0], -0.08727);
  assert.deepEqual(got.own.boxes[0].rotation, [0, 0, 0]);
  assert.equal(got.own.boxes[0].friction, 0.5, 'a piece without friction takes the ground\'s');
});

test('the types resolve for a TypeScript user (tsc --noEmit against the installed package)', () => {
  fs.writeFileSync(
    path.join(dir, 'game.ts'),
    `import { createSimulation, type BodyPose } from '@motion-networks/runtime';
const sim = await createSimulation({ graph: '{}' });
sim.step(1 / 60);
const b: BodyPose[] = sim.bodies();
const x: number = b[0].position[0] + b[0].rotation[3] + sim.time;
const fell: boolean = sim.fell;
sim.push({ body: 'torso', force: [0, 0, 100], duration: 0.2 });
console.log(x, fell);
sim.dispose();
`,
  );
  const tsconfig = { compilerOptions: { target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext', strict: true, noEmit: true, skipLibCheck: false, lib: ['ES2022', 'DOM'], types: [] }, files: ['game.ts'] };
  fs.writeFileSync(path.join(dir, 'tsconfig.json'), JSON.stringify(tsconfig));
  execFileSync(path.join(ROOT, 'node_modules', '.bin', 'tsc'), ['-p', dir], { cwd: dir, encoding: 'utf8' });
});
