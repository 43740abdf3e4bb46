// The static `mnet` (musl; what the container image ships) computes exactly what the glibc
// build computes: the same walk frame for frame, the same sampler archives, sharded and
// merged as docs/sampler.md's cluster recipe does. It should: sim-core's float functions go
// through the libm crate, never the C library's, so the two libcs have nothing to differ on.
// Outputs are compared as text (serde_json prints each float's shortest round-tripping
// decimal, so equal text is equal bits), less the wall-clock fields.
//
// Needs both builds (about 6 min each on a 2-core machine), so it is not in the default
// `npm test`: run it with `npm test -- static` (which builds them) or `npm run image`; by hand
// after `cargo build --release` and `cargo build --release --target x86_64-unknown-linux-musl --bin mnet`:
//   node --test scripts/static/
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { elfInterpreter } from '../lib/elf.mjs';
import { MNET, MNET_STATIC } from '../lib/steps.mjs';
import { ROOT } from '../lib/util.mjs';

const BUILDS = { glibc: MNET, static: MNET_STATIC };
/** Fields that time the run on the wall clock: they differ between any two runs. */
const WALL_CLOCK = ['wall_seconds', 'steps_per_second', 'seconds', 'rollouts_per_second'];
const graph = (name) => path.join(ROOT, 'graphs', name);

/** Runs every command with each build in a fresh folder of its own (so relative output names
 *  match); returns, per build, each command's JSON less WALL_CLOCK and the files written. */
function runBoth(commands) {
  const out = {};
  for (const [build, bin] of Object.entries(BUILDS)) {
    assert.ok(fs.existsSync(bin), `${path.relative(ROOT, bin)} is missing: build it first (npm test -- static builds both)`);
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), `mnet-${build}-`));
    try {
      const printed = commands.map((args) => {
        const v = JSON.parse(execFileSync(bin, args, { cwd: dir, encoding: 'utf8', maxBuffer: 256 << 20 }));
        for (const k of WALL_CLOCK) delete v[k];
        return v;
      });
      const files = Object.fromEntries(fs.readdirSync(dir).sort().map((f) => [f, fs.readFileSync(path.join(dir, f), 'utf8')]));
      out[build] = { printed, files };
    } finally {
      fs.rmSync(dir, { recursive: true, force: true });
    }
  }
  return out;
}

/** Equal text, else a failure that shows where the two first part. */
function sameText(glibc, musl, what) {
  if (glibc === musl) return;
  let i = 0;
  while (i < glibc.length && glibc[i] === musl[i]) i++;
  const at = (s) => JSON.stringify(s.slice(Math.max(0, i - 60), i + 60));
  assert.fail(`${what}: first difference at character ${i} of ${glibc.length}:\n  glibc  ${at(glibc)}\n  static ${at(musl)}`);
}

function assertSame({ glibc, static: musl }) {
  assert.deepEqual(Object.keys(musl.files), Object.keys(glibc.files), 'the files written');
  for (const [name, text] of Object.entries(glibc.files)) sameText(text, musl.files[name], name);
  musl.printed.forEach((v, i) => assert.deepStrictEqual(v, glibc.printed[i], `what command ${i + 1} printed`));
}

test('the static mnet has no ELF interpreter (no libc to load); the glibc one does', () => {
  assert.equal(elfInterpreter(MNET_STATIC), null, `${path.relative(ROOT, MNET_STATIC)} is dynamically linked`);
  assert.match(elfInterpreter(MNET) ?? 'none', /ld-linux/, 'the glibc build names its loader');
});

test('mnet run graphs/walk.json --seconds 10: the same report and every frame of the recording', () => {
  const r = runBoth([['run', graph('walk.json'), '--seconds', '10', '--record', 'walk.rec.json', '--json']]);
  assert.equal(r.glibc.printed[0].fell, false, 'the walk stands for 10 s');
  assert.ok(r.glibc.printed[0].distance_m > 1, `the walk walks (${r.glibc.printed[0].distance_m} m)`);
  assertSame(r);
});

test('mnet sample graphs/jump.json --budget 32: the same archive and summary', () => {
  const r = runBoth([['sample', graph('jump.json'), '--seed', '1', '--workers', '2', '--budget', '32', '--quiet', '--out', 'jump.archive.json', '--json']]);
  assert.equal(r.glibc.printed[0].tried, 32);
  assert.ok(r.glibc.printed[0].successes > 0, 'some rollouts succeed, so the archive holds samples to compare');
  assertSame(r);
});

test('two shards and merge-archives (the cluster recipe): the same shard archives and merged archive', () => {
  const shard = (i) => ['sample', graph('jump.json'), '--seed', '1', '--workers', '2', '--budget', '16', '--shard', `${i}/2`, '--quiet', '--out', `jump.${i}.json`, '--json'];
  const r = runBoth([shard(0), shard(1), ['merge-archives', 'jump.0.json', 'jump.1.json', '--out', 'jump.merged.json', '--json']]);
  assert.equal(r.glibc.printed[2].tried, 32, 'the merged archive counts both shards');
  assertSame(r);
});
