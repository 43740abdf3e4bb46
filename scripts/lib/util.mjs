// Small helpers shared by every script: paths, logging, running commands.
// Node builtins only: these scripts run before node_modules exists.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/** Repository root (scripts/lib/ -> ../..). */
export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const SIM_CORE = path.join(ROOT, 'sim-core');
export const WEB = path.join(ROOT, 'web');
export const WASM_OUT = path.join(WEB, 'src', 'wasm');
export const IS_CI = /^(1|true|yes)$/i.test(process.env.CI ?? '');
export const IS_ROOT = typeof process.getuid === 'function' && process.getuid() === 0;

// cargo installs binaries (wasm-bindgen) into ~/.cargo/bin: make sure every child sees it.
const cargoBin = path.join(process.env.CARGO_HOME ?? path.join(os.homedir(), '.cargo'), 'bin');
if (!(process.env.PATH ?? '').split(path.delimiter).includes(cargoBin)) {
  process.env.PATH = `${cargoBin}${path.delimiter}${process.env.PATH ?? ''}`;
}

/** Where step messages and child stdout go. bench.mjs switches this to stderr so that
 *  its stdout is exactly one JSON object. */
let logFd = 1;
export function logToStderr() {
  logFd = 2;
}

const useColor = process.stdout.isTTY && !process.env.NO_COLOR;
const paint = (code, s) => (useColor ? `\x1b[${code}m${s}\x1b[0m` : s);
export const bold = (s) => paint('1', s);
export const green = (s) => paint('32', s);
export const red = (s) => paint('31', s);
export const yellow = (s) => paint('33', s);

export function log(msg = '') {
  fs.writeSync(logFd, `${msg}\n`);
}
/** A step header: "==> what is happening". */
export function step(msg) {
  log(bold(`==> ${msg}`));
}
export function info(msg) {
  log(`    ${msg}`);
}
export function warn(msg) {
  fs.writeSync(2, `${yellow(`warning: ${msg}`)}\n`);
}

/** An error whose message is meant for the user as-is (no stack trace). */
export class StepError extends Error {}

export function fail(msg) {
  throw new StepError(msg);
}

export function fmtSeconds(ms) {
  const s = ms / 1000;
  return s < 60 ? `${s.toFixed(1)}s` : `${Math.floor(s / 60)}m${String(Math.round(s % 60)).padStart(2, '0')}s`;
}

/** Is `cmd` an executable on PATH (or an existing path)? */
export function which(cmd) {
  if (cmd.includes('/')) return fs.existsSync(cmd) ? cmd : null;
  for (const dir of (process.env.PATH ?? '').split(path.delimiter)) {
    if (!dir) continue;
    const p = path.join(dir, cmd);
    try {
      fs.accessSync(p, fs.constants.X_OK);
      if (fs.statSync(p).isFile()) return p;
    } catch {
      /* not here */
    }
  }
  return null;
}

/**
 * Run a command with inherited stdio (output streams live); returns the exit status.
 * Never throws for a non-zero exit; throws StepError if the command cannot start.
 */
export function run(cmd, args = [], { cwd = ROOT, env = {}, quiet = false } = {}) {
  if (!quiet) info(`$ ${[cmd, ...args].join(' ')}${cwd !== ROOT ? `   (in ${path.relative(ROOT, cwd) || '.'})` : ''}`);
  const r = spawnSync(cmd, args, {
    cwd,
    env: { ...process.env, ...env },
    stdio: ['inherit', logFd, 'inherit'],
  });
  if (r.error) {
    if (r.error.code === 'ENOENT') fail(`'${cmd}' was not found on PATH.`);
    fail(`could not run '${cmd}': ${r.error.message}`);
  }
  if (r.signal) return 128 + (os.constants.signals[r.signal] ?? 0);
  return r.status ?? 1;
}

/** Run a command and fail the step with `what` when it exits non-zero. */
export function runOrFail(what, cmd, args = [], opts = {}) {
  const status = run(cmd, args, opts);
  if (status !== 0) fail(`${what} failed (exit ${status}): ${[cmd, ...args].join(' ')}`);
}

/** Run a command and capture its stdout (trimmed); null when it cannot run or exits non-zero. */
export function capture(cmd, args = [], { cwd = ROOT } = {}) {
  const r = spawnSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  if (r.error || r.status !== 0) return null;
  return r.stdout.trim();
}

/** Newest mtime (ms) of the files under the given paths (files or directories); 0 if none. */
export function newestMtime(paths) {
  let newest = 0;
  const visit = (p) => {
    let st;
    try {
      st = fs.statSync(p);
    } catch {
      return;
    }
    if (st.isDirectory()) {
      for (const e of fs.readdirSync(p)) visit(path.join(p, e));
    } else {
      newest = Math.max(newest, st.mtimeMs);
    }
  };
  paths.forEach(visit);
  return newest;
}

/** Oldest mtime (ms) of the given files; 0 if any is missing. */
export function oldestMtime(files) {
  let oldest = Infinity;
  for (const f of files) {
    try {
      oldest = Math.min(oldest, fs.statSync(f).mtimeMs);
    } catch {
      return 0;
    }
  }
  return oldest === Infinity ? 0 : oldest;
}

/** First existing path among candidates (relative to ROOT), as an absolute path; or null. */
export function firstExisting(candidates) {
  for (const c of candidates) {
    const p = path.join(ROOT, c);
    if (fs.existsSync(p)) return p;
  }
  return null;
}

/** A project-local binary from node_modules/.bin (never npx: it may try to download). */
export function nodeBin(name) {
  const p = path.join(ROOT, 'node_modules', '.bin', name);
  if (!fs.existsSync(p)) fail(`node_modules/.bin/${name} is missing: is '${name}' in package.json's devDependencies? (run npm ci)`);
  return p;
}

/**
 * Run a script's main function: a StepError prints its message clearly and exits 1;
 * anything else is a bug in the script and prints its stack.
 */
export async function main(fn) {
  try {
    const code = await fn();
    process.exitCode = typeof code === 'number' ? code : 0;
  } catch (e) {
    if (e instanceof StepError) {
      fs.writeSync(2, `\n${red(bold('error:'))} ${e.message}\n`);
    } else {
      fs.writeSync(2, `\n${red(bold('internal error in the script:'))} ${e?.stack ?? e}\n`);
    }
    process.exitCode = 1;
  }
}
