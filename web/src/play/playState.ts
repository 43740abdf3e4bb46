/** What the game demo reports on `window.__play` (read by e2e/play.spec.ts). */
import type { PageBench } from './bench';

export interface Hit {
  body: string;
  force: number[];
  time: number;
  pelvis: number[];
}

export interface PlayState {
  ready: boolean;
  error: string | null;
  name: string;
  from: string;
  worker: boolean;
  time: number;
  fell: boolean;
  pelvis: number[];
  hits: Hit[];
  /** play.html?bench=1: the package's speed in this browser (no game). */
  bench?: PageBench;
  /** Where a body's centre is on the screen, in CSS pixels (for the tests' clicks). */
  screenOf(body: string): [number, number] | null;
}
