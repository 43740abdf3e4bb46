// The speed anchor: MuJoCo's humanoid with PD servos (scripts/bench/mujoco-humanoid.xml) at
// our physics rate, timed in Python (scripts/bench/mujoco_humanoid.py) in a venv of its own
// under .cache/mujoco-venv (git-ignored; made with `python3 -m venv` + `pip install`).
// Without Python, venv, pip or the wheel it answers { skipped: why } and the bench goes on.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, fail, info, which } from './util.mjs';
import { parseJsonOutput } from './bench-native.mjs';

/** The MuJoCo release the anchor uses (a history line compares like with like). */
export const MUJOCO_VERSION = process.env.BENCH_MUJOCO_VERSION || '4.1.0';
const VENV = path.join(ROOT, '.cache', 'mujoco-venv');
const PYTHON = path.join(VENV, ...(process.platform === 'win32' ? ['Scripts', 'python.exe'] : ['bin', 'python']));
const SCRIPT = path.join(ROOT, 'scripts', 'bench', 'mujoco_humanoid.py');
const MODEL = path.join(ROOT, 'scripts', 'bench', 'mujoco-humanoid.xml');

/** Run a command for the venv; its output's last lines on failure. */
function sh(cmd, args, timeoutS) {
  info(`$ ${[path.relative(ROOT, cmd).startsWith('..') ? cmd : path.relative(ROOT, cmd), ...args].join(' ')}`);
  const r = spawnSync(cmd, args, { cwd: ROOT, encoding: 'utf8', timeout: timeoutS * 1000, env: { ...process.env, PIP_DISABLE_PIP_VERSION_CHECK: '1' } });
  const tail = `${r.stdout ?? ''}${r.stderr ?? ''}`.trim().split('\n').slice(-2).join(' | ').slice(-400);
  return { ok: !r.error && r.status === 0, out: r.stdout ?? '', why: r.error?.message ?? (r.signal ? `killed (${r.signal}) after ${timeoutS} s` : tail) };
}

const installed = () => {
  if (!fs.existsSync(PYTHON)) return null;
  const r = spawnSync(PYTHON, ['-c', 'import mujoco; print(mujoco.__version__)'], { encoding: 'utf8' });
  return r.status === 0 ? r.stdout.trim() : null;
};

/** The venv's python with MuJoCo `MUJOCO_VERSION`, or { skipped } saying what is missing. */
export function ensureMujoco() {
  if (installed() === MUJOCO_VERSION) return { python: PYTHON };
  const python3 = which('python3') ?? which('python');
  if (!python3) return { skipped: 'no python3 on PATH' };
  if (!fs.existsSync(PYTHON)) {
    const r = sh(python3, ['-m', 'venv', VENV], 120);
    if (!r.ok) return { skipped: `python3 -m venv failed (on Debian: apt-get install python3-venv): ${r.why}` };
  }
  const r = sh(PYTHON, ['-m', 'pip', 'install', '--quiet', `mujoco==${MUJOCO_VERSION}`], 600);
  if (!r.ok) return { skipped: `pip install mujoco==${MUJOCO_VERSION} failed (offline, or no wheel for this Python): ${r.why}` };
  const v = installed();
  if (v !== MUJOCO_VERSION) return { skipped: `mujoco ${MUJOCO_VERSION} was installed but does not import (got ${v})` };
  return { python: PYTHON };
}

/** Steps per second of the servoed humanoid (median of `runs`), or { skipped }. */
export function benchMujoco({ physicsHz, simSeconds, runs, warmupSeconds = 1 }) {
  const env = ensureMujoco();
  if (env.skipped) return env;
  const args = [SCRIPT, MODEL, '--hz', String(physicsHz), '--seconds', String(simSeconds), '--runs', String(runs), '--warmup', String(warmupSeconds)];
  // one thread for everything numpy or MuJoCo might spread
  const r = spawnSync(env.python, args, { cwd: ROOT, encoding: 'utf8', env: { ...process.env, OMP_NUM_THREADS: '1', OPENBLAS_NUM_THREADS: '1' } });
  const out = parseJsonOutput(r.stdout ?? '');
  if (r.status !== 0 || !out || typeof out.steps_per_second !== 'number') {
    fail(`the MuJoCo benchmark failed (exit ${r.status}): ${(r.stderr ?? '').trim().split('\n').slice(-3).join(' | ')}`);
  }
  info(`MuJoCo ${out.mujoco}: ${Math.round(out.steps_per_second)} steps/s (median of ${out.runs})`);
  return {
    ...out,
    model: path.relative(ROOT, MODEL),
    note: 'servos hold the initial standing pose; with no balance controller the body falls between 2 and 3 s of sim time and lies on the floor for the rest of a run',
  };
}
