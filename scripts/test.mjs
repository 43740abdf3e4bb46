#!/usr/bin/env node
// npm test: every default test suite, all of them even when one fails, then a summary.
//   npm test                 rust + parity + runtime + unit + e2e
//   npm test -- rust e2e     only the named suites
//   npm test -- static       an opt-in suite (never in the default run)
// Suites: rust   = cargo test --release in sim-core (release: physics tests are slow in debug)
//         parity = node --test scripts/parity (native and wasm give bit-identical motion)
//         runtime = node --test scripts/runtime (the runtime package, packed and installed,
//                  in plain Node: the native CLI's poses bit for bit, the core's errors)
//         unit   = vitest run (web unit tests)
//         e2e    = playwright test (headless Debian Chromium against the app)
//         static = opt-in: node --test scripts/static (the static musl mnet of the container
//                  image = the glibc one, bit for bit); it builds both, a second full build
//                  (minutes), so the default run (and CI) leaves it out; `npm run image` runs it
import path from 'node:path';
import { IS_CI, ROOT, SIM_CORE, StepError, bold, fail, firstExisting, fmtSeconds, green, log, main, nodeBin, red, run, step } from './lib/util.mjs';
import {
  MUSL_TARGET,
  PLAYWRIGHT_CONFIGS,
  VITEST_CONFIGS,
  buildNative,
  buildStatic,
  buildWasm,
  ensureChromium,
  ensureNpm,
  ensureRustTarget,
  ensureWasmBindgen,
  runStaticTest,
} from './lib/steps.mjs';
import { buildRuntimePackage } from './lib/runtime-package.mjs';
import fs from 'node:fs';

/** `--locked` in CI, so CI builds exactly the committed Cargo.lock. */
const cargoLocked = () => (IS_CI && fs.existsSync(path.join(SIM_CORE, 'Cargo.lock')) ? ['--locked'] : []);

/** Preparation steps; a suite runs only when the steps it needs succeeded. */
const PREP = {
  npm: ensureNpm,
  wasm: () => {
    ensureRustTarget();
    ensureWasmBindgen();
    buildWasm();
    // The app's play page imports the package's dist/, so e2e needs it as well.
    buildRuntimePackage();
  },
  chromium: ensureChromium,
  musl: () => {
    ensureRustTarget(MUSL_TARGET);
    buildStatic();
  },
};

const SUITES = [
  {
    name: 'rust',
    title: 'cargo test --release (sim-core)',
    needs: [],
    run: () => run('cargo', ['test', '--release', ...cargoLocked()], { cwd: SIM_CORE }),
  },
  {
    name: 'parity',
    title: 'node --test (native = wasm, bit for bit)',
    needs: ['npm', 'wasm'],
    run: () => {
      // The same build as the rust suite's (which also builds target/release/mnet), so after
      // it cargo only checks: a plain `cargo build` unifies features without the
      // dev-dependencies and would rebuild rapier and the rest once more.
      const built = run('cargo', ['test', '--release', '--no-run', ...cargoLocked()], { cwd: SIM_CORE });
      if (built !== 0) return built;
      return run(process.execPath, ['--test', path.join('scripts', 'parity', 'native-wasm.test.mjs')], { cwd: ROOT });
    },
  },
  {
    name: 'runtime',
    title: 'node --test (the runtime package, installed)',
    needs: ['npm', 'wasm'],
    run: () => {
      // The same build as the rust and parity suites' (see there): cargo only checks.
      const built = run('cargo', ['test', '--release', '--no-run', ...cargoLocked()], { cwd: SIM_CORE });
      if (built !== 0) return built;
      return run(process.execPath, ['--test', path.join('scripts', 'runtime', 'package.test.mjs')], { cwd: ROOT });
    },
  },
  {
    name: 'unit',
    title: 'vitest run (web unit tests)',
    needs: ['npm', 'wasm'],
    run: () => {
      const config = firstExisting(VITEST_CONFIGS);
      if (!config) fail(`no Vitest/Vite config found (looked for ${VITEST_CONFIGS.join(', ')}): is web/ there yet?`);
      return run(nodeBin('vitest'), ['run', '--config', path.relative(ROOT, config)]);
    },
  },
  {
    name: 'e2e',
    title: 'playwright test (headless Chromium)',
    needs: ['npm', 'wasm', 'chromium'],
    run: () => {
      const config = firstExisting(PLAYWRIGHT_CONFIGS);
      if (!config) fail(`no Playwright config found (looked for ${PLAYWRIGHT_CONFIGS.join(', ')}): is e2e/ there yet?`);
      return run(nodeBin('playwright'), ['test', '--config', path.relative(ROOT, config)]);
    },
  },
  {
    name: 'static',
    title: 'node --test (static mnet = glibc mnet)',
    needs: ['musl'],
    optIn: true,
    run: () => {
      // A plain `cargo build`, without the dev-dependencies as the musl build is: the two
      // builds then differ in their target only.
      buildNative();
      return runStaticTest();
    },
  },
];

await main(async () => {
  const wanted = process.argv.slice(2).filter((a) => !a.startsWith('-'));
  const unknown = wanted.filter((w) => !SUITES.some((s) => s.name === w));
  if (unknown.length) fail(`unknown suite(s) ${unknown.join(', ')}; suites are ${SUITES.map((s) => s.name + (s.optIn ? ' (opt-in)' : '')).join(', ')}`);
  const suites = wanted.length ? SUITES.filter((s) => wanted.includes(s.name)) : SUITES.filter((s) => !s.optIn);
  const t0 = Date.now();

  // Preparation, in order; remember what failed so that the suites needing it report why.
  const prepFailed = {};
  const prepTimes = [];
  for (const name of Object.keys(PREP)) {
    if (!suites.some((s) => s.needs.includes(name))) continue;
    const t = Date.now();
    try {
      PREP[name]();
    } catch (e) {
      if (!(e instanceof StepError)) throw e;
      prepFailed[name] = e.message;
      log(`${red(bold('error:'))} ${e.message}`);
    }
    prepTimes.push(`${name} ${fmtSeconds(Date.now() - t)}`);
  }

  const results = [];
  for (const s of suites) {
    step(`Test suite "${s.name}": ${s.title}`);
    const t = Date.now();
    const missing = s.needs.filter((n) => prepFailed[n]);
    let ok = false;
    let note = '';
    if (missing.length) {
      note = `not run: ${missing.map((n) => `${n} step failed (${prepFailed[n].split('\n')[0]})`).join('; ')}`;
      log(red(note));
    } else {
      try {
        const status = s.run();
        ok = status === 0;
        if (!ok) note = `exit ${status}`;
      } catch (e) {
        if (!(e instanceof StepError)) throw e;
        note = e.message;
        log(`${red(bold('error:'))} ${e.message}`);
      }
    }
    results.push({ name: s.name, title: s.title, ok, note, ms: Date.now() - t });
  }

  log('');
  log(bold('==> Summary'));
  if (prepTimes.length) log(`    preparation: ${prepTimes.join(', ')}`);
  for (const r of results) {
    const mark = r.ok ? green('PASS') : red('FAIL');
    log(`    ${mark}  ${r.name.padEnd(7)} ${r.title.padEnd(44)} ${fmtSeconds(r.ms).padStart(7)}${r.note ? `  ${r.note.split('\n')[0]}` : ''}`);
  }
  const failed = results.filter((r) => !r.ok);
  log(`    total ${fmtSeconds(Date.now() - t0)}`);
  log(failed.length ? red(bold(`${failed.length} of ${results.length} suite(s) failed`)) : green(bold(`all ${results.length} suite(s) passed`)));
  return failed.length ? 1 : 0;
});
