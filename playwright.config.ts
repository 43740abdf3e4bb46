/**
 * End-to-end tests: Debian's headless Chromium against the production build served by
 * `vite preview`, with the real wasm core in the real worker (nothing is mocked).
 *
 *   npx playwright test -c playwright.config.ts
 *
 * The web server builds the app first, so web/src/wasm must have been generated
 * (cargo build --target wasm32-unknown-unknown + wasm-bindgen; see the README).
 * MNET_E2E_PORT: serve on another port; MNET_E2E_WORKERS: parallel pages (default 1);
 * MNET_CHROMIUM: another browser binary; CI=1: retries and a fresh server.
 */
import { defineConfig } from '@playwright/test';

const port = Number(process.env.MNET_E2E_PORT ?? 4173);
const baseURL = `http://127.0.0.1:${port}`;
const ci = !!process.env.CI;

export default defineConfig({
  testDir: 'e2e',
  // The README screenshot writer overwrites docs/screenshot.png: only with MNET_SCREENSHOT=1.
  // The performance scripts (numbers, not checks: the editor's, the sampler's for
  // `npm run bench`) only with MNET_PERF=1.
  testIgnore: [...(process.env.MNET_SCREENSHOT ? [] : ['**/screenshot.spec.ts']), ...(process.env.MNET_PERF ? [] : ['**/perf.spec.ts', '**/sampler-bench.spec.ts', '**/runtime-bench.spec.ts'])],
  outputDir: 'test-results',
  timeout: 90_000,
  expect: { timeout: 20_000 },
  fullyParallel: true,
  // one page at a time: each runs the physics and a software (SwiftShader) renderer
  workers: Number(process.env.MNET_E2E_WORKERS ?? 1),
  retries: ci ? 1 : 0,
  forbidOnly: ci,
  reporter: ci ? [['list'], ['html', { open: 'never', outputFolder: 'playwright-report' }]] : 'list',
  use: {
    baseURL,
    viewport: { width: 1280, height: 800 },
    trace: 'retain-on-failure',
    screenshot: 'only-on-failure',
    launchOptions: {
      executablePath: process.env.MNET_CHROMIUM ?? '/usr/bin/chromium',
      args: [
        '--no-sandbox',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
      ],
    },
  },
  projects: [{ name: 'chromium', use: { browserName: 'chromium' } }],
  webServer: {
    command: `npx vite build --config web/vite.config.ts && npx vite preview --config web/vite.config.ts --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    url: baseURL,
    reuseExistingServer: !ci,
    timeout: 180_000,
    stdout: 'pipe',
    stderr: 'pipe',
  },
});
