// The setup and build steps shared by start / test / bench / build.
// Each step prints what it does, skips itself when its result is already there,
// and throws a StepError with a clear message when it cannot do its job.
import fs from 'node:fs';
import path from 'node:path';
import {
  IS_CI,
  IS_ROOT,
  ROOT,
  SIM_CORE,
  WASM_OUT,
  capture,
  fail,
  fmtSeconds,
  info,
  newestMtime,
  oldestMtime,
  run,
  runOrFail,
  step,
  warn,
  which,
} from './util.mjs';
import { elfInterpreter } from './elf.mjs';

const WASM_TARGET = 'wasm32-unknown-unknown';
/** cargo writes the .wasm here (cargo runs in sim-core/ so that sim-core/.cargo/config.toml applies). */
export const WASM_FILE = path.join(SIM_CORE, 'target', WASM_TARGET, 'release', 'sim_core.wasm');
export const WASM_JS = path.join(WASM_OUT, 'sim_core.js');
export const WASM_BG = path.join(WASM_OUT, 'sim_core_bg.wasm');
export const MNET = path.join(SIM_CORE, 'target', 'release', process.platform === 'win32' ? 'mnet.exe' : 'mnet');
const WASM_STAMP = path.join(SIM_CORE, 'target', 'wasm-build-stamp.json');
export const MUSL_TARGET = 'x86_64-unknown-linux-musl';
export const MNET_STATIC = path.join(SIM_CORE, 'target', MUSL_TARGET, 'release', 'mnet');
/**
 * The name section (function names for stack traces, 245 KB raw, 59 KB gzipped) and the
 * producers section are left out of the wasm the page downloads: the code is the same
 * byte for byte, so speed and motion do not change (docs/performance.md).
 */
const WASM_BINDGEN_FLAGS = ['--remove-name-section', '--remove-producers-section'];

/** `--locked` under CI: a Cargo.lock that is out of date with Cargo.toml fails the build there. */
const cargoLocked = () => (IS_CI && fs.existsSync(path.join(SIM_CORE, 'Cargo.lock')) ? ['--locked'] : []);

function timed(fn) {
  const t0 = Date.now();
  const r = fn();
  return { result: r, ms: Date.now() - t0 };
}

// ---------------------------------------------------------------------------------------
// npm packages

/** `npm ci` when node_modules is missing or older than package-lock.json (always under CI=true). */
export function ensureNpm() {
  step('npm packages');
  const lock = path.join(ROOT, 'package-lock.json');
  if (!fs.existsSync(lock)) {
    fail('package-lock.json is missing: run `npm install` once and commit package-lock.json (npm ci needs it).');
  }
  if (!which('npm')) fail('npm was not found on PATH (Node.js 20+ with npm is required).');
  const marker = path.join(ROOT, 'node_modules', '.package-lock.json'); // written by npm ci / install
  const markerTime = oldestMtime([marker]);
  const lockTime = oldestMtime([lock]);
  let why = null;
  if (IS_CI) why = 'CI=true: always a clean install';
  else if (!fs.existsSync(path.join(ROOT, 'node_modules'))) why = 'node_modules is missing';
  else if (markerTime === 0) why = 'node_modules has no install record';
  else if (markerTime < lockTime) why = 'package-lock.json is newer than node_modules';
  if (!why) {
    info('node_modules is up to date with package-lock.json: skipping npm ci');
    return;
  }
  info(`${why}: running npm ci`);
  const { ms } = timed(() =>
    runOrFail('npm ci', 'npm', ['ci', '--no-audit', '--no-fund'], {
      // don't let any package try to fetch browsers during install (downloads are blocked)
      env: { PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' },
    }),
  );
  info(`npm ci done in ${fmtSeconds(ms)}`);
}

// ---------------------------------------------------------------------------------------
// Rust toolchain

function ensureCargo() {
  if (!which('cargo')) {
    fail('cargo was not found (looked on PATH and in ~/.cargo/bin). Install Rust with rustup: https://rustup.rs');
  }
}

/** Make sure a Rust target's standard library is installed (by default wasm32-unknown-unknown). */
export function ensureRustTarget(target = WASM_TARGET) {
  step(`Rust target ${target}`);
  ensureCargo();
  const sysroot = capture('rustc', ['--print', 'sysroot'], { cwd: SIM_CORE });
  if (sysroot && fs.existsSync(path.join(sysroot, 'lib', 'rustlib', target))) {
    info('installed');
    return;
  }
  if (!which('rustup')) {
    fail(`the ${target} target is not installed and rustup is not available to add it.`);
  }
  runOrFail(`rustup target add ${target}`, 'rustup', ['target', 'add', target], { cwd: SIM_CORE });
}

/**
 * The wasm-bindgen version the crate pins, e.g. "0.2.130". The CLI must match the crate
 * exactly (the wasm carries a schema version), so it is read from sim-core/Cargo.toml
 * (`wasm-bindgen = "=0.2.130"`), with Cargo.lock as the fallback for a non-exact requirement.
 */
export function pinnedWasmBindgenVersion() {
  const toml = fs.readFileSync(path.join(SIM_CORE, 'Cargo.toml'), 'utf8');
  const m = toml.match(/^\s*wasm-bindgen\s*=\s*(?:"([^"]+)"|\{[^}\n]*\bversion\s*=\s*"([^"]+)")/m);
  if (!m) fail('sim-core/Cargo.toml has no wasm-bindgen dependency: cannot tell which wasm-bindgen-cli to use.');
  const req = (m[1] ?? m[2]).trim();
  let locked = null;
  const lockPath = path.join(SIM_CORE, 'Cargo.lock');
  if (fs.existsSync(lockPath)) {
    const lm = fs.readFileSync(lockPath, 'utf8').match(/\[\[package\]\]\s*name = "wasm-bindgen"\s*version = "([^"]+)"/);
    locked = lm?.[1] ?? null;
  }
  const exact = req.match(/^=\s*(\d+\.\d+\.\d+)$/)?.[1];
  if (exact) {
    if (locked && locked !== exact) warn(`Cargo.lock has wasm-bindgen ${locked} but Cargo.toml pins =${exact}; cargo will update the lock.`);
    return exact;
  }
  if (locked) {
    warn(`wasm-bindgen is not pinned exactly in sim-core/Cargo.toml ("${req}"); using Cargo.lock's ${locked}.`);
    return locked;
  }
  fail(`wasm-bindgen must be pinned exactly in sim-core/Cargo.toml (e.g. "=0.2.130"), found "${req}".`);
}

/** Installed wasm-bindgen CLI version, or null. */
export function installedWasmBindgenVersion() {
  const out = capture('wasm-bindgen', ['--version']);
  return out?.match(/^wasm-bindgen (\S+)/)?.[1] ?? null;
}

/** wasm-bindgen-cli at exactly the pinned version; `cargo install` (~3 min) only when it differs. */
export function ensureWasmBindgen() {
  const want = pinnedWasmBindgenVersion();
  step(`wasm-bindgen-cli ${want}`);
  const have = installedWasmBindgenVersion();
  if (have === want) {
    info(`wasm-bindgen ${have} is installed (${which('wasm-bindgen')})`);
    return;
  }
  ensureCargo();
  info(have ? `found wasm-bindgen ${have}, need ${want}: reinstalling` : 'not installed: installing (takes a few minutes)');
  // No --locked: wasm-bindgen-cli's own lock file does not build with current toolchains.
  const { ms } = timed(() =>
    runOrFail('installing wasm-bindgen-cli', 'cargo', ['install', 'wasm-bindgen-cli', '--version', want, '--force']),
  );
  const now = installedWasmBindgenVersion();
  if (now !== want) fail(`after cargo install, \`wasm-bindgen --version\` reports ${now ?? 'nothing'} instead of ${want} (is another wasm-bindgen earlier on PATH?)`);
  info(`installed wasm-bindgen ${now} in ${fmtSeconds(ms)}`);
}

// ---------------------------------------------------------------------------------------
// Builds

/** Source files the last wasm build depended on, from cargo's dep-info file (catches include_str!). */
function depInfoInputs() {
  const d = WASM_FILE.replace(/\.wasm$/, '.d');
  if (!fs.existsSync(d)) return [];
  const text = fs.readFileSync(d, 'utf8');
  const line = text.split('\n').find((l) => l.includes(': ')) ?? '';
  return line
    .slice(line.indexOf(': ') + 2)
    .split(/(?<!\\) /)
    .map((p) => p.replace(/\\ /g, ' ').trim())
    .filter((p) => p && p.startsWith(ROOT)); // our own files; registry crates never change in place
}

/** The wasm build's inputs, for the "is it up to date?" check. */
function wasmInputs() {
  return [
    path.join(SIM_CORE, 'src'),
    path.join(SIM_CORE, 'characters'),
    path.join(SIM_CORE, 'Cargo.toml'),
    path.join(SIM_CORE, 'Cargo.lock'),
    path.join(SIM_CORE, 'build.rs'),
    path.join(SIM_CORE, '.cargo', 'config.toml'),
    ...depInfoInputs(),
  ];
}

/** Why the wasm must be rebuilt, or null when web/src/wasm is up to date. */
function wasmStaleReason(bindgenVersion) {
  if (!fs.existsSync(WASM_JS) || !fs.existsSync(WASM_BG)) return 'web/src/wasm is missing';
  let stamp;
  try {
    stamp = JSON.parse(fs.readFileSync(WASM_STAMP, 'utf8'));
  } catch {
    return 'no record of a previous build';
  }
  if (stamp.wasmBindgen !== bindgenVersion) return `last built with wasm-bindgen ${stamp.wasmBindgen}`;
  if (JSON.stringify(stamp.wasmBindgenFlags ?? []) !== JSON.stringify(WASM_BINDGEN_FLAGS)) return 'last built with other wasm-bindgen flags';
  // Compare with the time the last build *started*: an edit made during a build counts as newer.
  if (oldestMtime([WASM_JS, WASM_BG]) < stamp.startedAt) return 'web/src/wasm is older than the last build';
  if (newestMtime(wasmInputs()) >= stamp.startedAt) return 'sim-core changed since the last build';
  return null;
}

/**
 * Build sim-core to WebAssembly and generate the JS bindings into web/src/wasm
 * (wasm-bindgen --target web). Skipped when the outputs are newer than every input.
 */
export function buildWasm({ force = false } = {}) {
  step('Build sim-core -> WebAssembly (web/src/wasm)');
  const bindgen = installedWasmBindgenVersion() ?? 'none';
  const why = force ? 'forced' : wasmStaleReason(bindgen);
  if (!why) {
    info('up to date: outputs are newer than sim-core/src, Cargo.*, characters/ (skipping)');
    return;
  }
  info(`${why}: building`);
  ensureCargo();
  const startedAt = Date.now();
  const t1 = timed(() =>
    runOrFail(
      'cargo build (wasm)',
      'cargo',
      ['build', '--release', '--target', WASM_TARGET, '--lib', ...cargoLocked()],
      { cwd: SIM_CORE },
    ),
  );
  if (!fs.existsSync(WASM_FILE)) fail(`cargo finished but ${path.relative(ROOT, WASM_FILE)} does not exist (is crate-type "cdylib" set?)`);
  const t2 = timed(() =>
    runOrFail('wasm-bindgen', 'wasm-bindgen', ['--target', 'web', ...WASM_BINDGEN_FLAGS, '--out-dir', path.relative(ROOT, WASM_OUT), path.relative(ROOT, WASM_FILE)]),
  );
  fs.writeFileSync(WASM_STAMP, JSON.stringify({ wasmBindgen: bindgen, wasmBindgenFlags: WASM_BINDGEN_FLAGS, startedAt }, null, 2) + '\n');
  const kb = (fs.statSync(WASM_BG).size / 1024).toFixed(0);
  info(`built in ${fmtSeconds(t1.ms + t2.ms)} (cargo ${fmtSeconds(t1.ms)}, wasm-bindgen ${fmtSeconds(t2.ms)}); sim_core_bg.wasm is ${kb} KiB`);
}

/** Native release build of sim-core: the `mnet` CLI (cargo's own up-to-date check is quick). */
export function buildNative() {
  step('Build sim-core natively (sim-core/target/release/mnet)');
  ensureCargo();
  const { ms } = timed(() => runOrFail('cargo build (native)', 'cargo', ['build', '--release', ...cargoLocked()], { cwd: SIM_CORE }));
  if (!fs.existsSync(MNET)) fail(`cargo finished but ${path.relative(ROOT, MNET)} does not exist (is the [[bin]] "mnet" declared?)`);
  info(`done in ${fmtSeconds(ms)}`);
}

/**
 * The static `mnet` (musl, what the container image ships): Rust's musl target brings its
 * own C runtime and libc, so this needs no musl-gcc (sim-core has no C dependencies).
 * Fails unless the result is static, i.e. has no ELF interpreter to load a libc with.
 */
export function buildStatic() {
  step(`Build the static mnet (${path.relative(ROOT, MNET_STATIC)})`);
  ensureCargo();
  const { ms } = timed(() =>
    runOrFail('cargo build (static)', 'cargo', ['build', '--release', '--target', MUSL_TARGET, '--bin', 'mnet', ...cargoLocked()], { cwd: SIM_CORE }),
  );
  if (!fs.existsSync(MNET_STATIC)) fail(`cargo finished but ${path.relative(ROOT, MNET_STATIC)} does not exist`);
  const interp = elfInterpreter(MNET_STATIC);
  if (interp) fail(`${path.relative(ROOT, MNET_STATIC)} is dynamically linked (it asks for ${interp}): the image has no libc to give it`);
  const mib = (fs.statSync(MNET_STATIC).size / 2 ** 20).toFixed(1);
  info(`done in ${fmtSeconds(ms)}; static, ${mib} MiB`);
}

/** The test that the static mnet computes what the glibc one does, bit for bit (needs both built). */
export const STATIC_TEST = path.join('scripts', 'static', 'musl-glibc.test.mjs');
export function runStaticTest() {
  return run(process.execPath, ['--test', STATIC_TEST], { cwd: ROOT });
}

// ---------------------------------------------------------------------------------------
// Container image

/** Debian's podman for `npm run image` (like Chromium: apt-get as root, else the command to run). */
export function ensurePodman() {
  step('podman (builds the container image)');
  const have = which('podman');
  if (have) {
    info(`${capture('podman', ['--version']) ?? 'podman'} (${have})`);
    return;
  }
  if (!which('apt-get')) fail('podman is not installed and apt-get is not available: install podman (https://podman.io) and re-run.');
  if (!IS_ROOT) {
    fail('podman is not installed and installing it needs root. Run once:\n    sudo apt-get update && sudo apt-get install -y podman\nthen re-run this command.');
  }
  const env = { DEBIAN_FRONTEND: 'noninteractive' };
  const { ms } = timed(() => {
    runOrFail('apt-get update', 'apt-get', ['update'], { env });
    runOrFail('apt-get install podman', 'apt-get', ['install', '-y', 'podman'], { env });
  });
  if (!which('podman')) fail('apt-get installed podman but `podman` is still not on PATH.');
  info(`installed in ${fmtSeconds(ms)}`);
}

// ---------------------------------------------------------------------------------------
// Browser for Playwright

export const CHROMIUM = '/usr/bin/chromium';

/** Debian's chromium for Playwright (browser downloads are blocked): apt-get when missing. */
export function ensureChromium() {
  step('Chromium for Playwright (/usr/bin/chromium)');
  if (fs.existsSync(CHROMIUM)) {
    info('installed');
    return;
  }
  if (!which('apt-get')) fail(`${CHROMIUM} is missing and apt-get is not available: install Chromium so that ${CHROMIUM} exists.`);
  if (!IS_ROOT) {
    fail(`${CHROMIUM} is missing and installing it needs root. Run once:\n    sudo apt-get update && sudo apt-get install -y chromium\nthen re-run this command.`);
  }
  const env = { DEBIAN_FRONTEND: 'noninteractive' };
  const { ms } = timed(() => {
    runOrFail('apt-get update', 'apt-get', ['update'], { env });
    runOrFail('apt-get install chromium', 'apt-get', ['install', '-y', 'chromium'], { env });
  });
  if (!fs.existsSync(CHROMIUM)) fail(`apt-get installed chromium but ${CHROMIUM} still does not exist.`);
  info(`installed in ${fmtSeconds(ms)}`);
}

// ---------------------------------------------------------------------------------------
// The web helper's config files (found, never edited: web/ and the configs are theirs)

export const VITE_CONFIGS = ['web/vite.config.ts', 'web/vite.config.mts', 'web/vite.config.js', 'web/vite.config.mjs', 'vite.config.ts', 'vite.config.mts', 'vite.config.js', 'vite.config.mjs'];
export const VITEST_CONFIGS = ['vitest.config.ts', 'vitest.config.mts', 'vitest.config.js', 'vitest.config.mjs', 'web/vitest.config.ts', 'web/vitest.config.mts', 'web/vitest.config.js', 'web/vitest.config.mjs', ...VITE_CONFIGS];
export const PLAYWRIGHT_CONFIGS = ['playwright.config.ts', 'playwright.config.mts', 'playwright.config.js', 'playwright.config.mjs', 'e2e/playwright.config.ts', 'e2e/playwright.config.mts', 'e2e/playwright.config.js', 'e2e/playwright.config.mjs'];
