/**
 * Start-up marks on the page's performance timeline (their startTime is ms since the
 * navigation started), so the time to the first drawn frame can be measured in the real
 * browser (e2e/perf.spec.ts reads them with performance.getEntriesByName). Each is set
 * once: a restarted worker or a new graph does not move them.
 */
export const STARTUP_MARKS = {
  /** startApp.tsx runs: the app's bundle has been fetched and evaluated. */
  appStart: 'mnet:app-start',
  /** The simulation worker was created. */
  workerStart: 'mnet:worker-start',
  /** The worker reported the core loaded and the graph built ('ready'). */
  coreReady: 'mnet:core-ready',
  /** The viewport drew the first pose the core computed. */
  firstFrame: 'mnet:first-frame',
} as const;

export type StartupMark = (typeof STARTUP_MARKS)[keyof typeof STARTUP_MARKS];

export function markOnce(name: StartupMark): void {
  if (typeof performance === 'undefined' || typeof performance.mark !== 'function') return;
  if (performance.getEntriesByName(name, 'mark').length === 0) performance.mark(name);
}
