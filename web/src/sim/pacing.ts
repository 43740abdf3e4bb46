/**
 * Real-time pacing of the simulation, free of any framework or worker API so it can be
 * tested directly.
 *
 * At speed `s` the sim should advance `s` seconds per second of wall time. The sim only
 * moves in whole animation frames (1/anim_hz s), so the pacer accumulates sim time and
 * releases a frame whenever a whole one has built up: at 1/16x and 60 Hz that is one frame
 * every ~267 ms of wall time, at 4x four frames per 60 Hz display frame.
 *
 * A slow machine must not spiral (more backlog -> longer ticks -> more backlog): the wall
 * time of one tick is clamped, and at most `maxFramesPerTick` frames are released; the
 * rest of the backlog is dropped and reported, so the sim simply runs slower than asked.
 */
export interface PacerOptions {
  /** Seconds per animation frame (1 / anim_hz). */
  frameDt: number;
  /** Upper bound on frames released by one tick. */
  maxFramesPerTick: number;
  /** Wall time longer than this (a hidden tab, a debugger pause) counts as this much. */
  maxWallDt: number;
}

export interface TickResult {
  /** Whole frames to step now. */
  frames: number;
  /** Frames owed but dropped to stay responsive. */
  dropped: number;
}

// Accumulated time within this fraction of a frame counts as a whole frame, so that
// e.g. 60 ticks of 1/60 s at 1x give exactly 60 frames despite float rounding.
const EPS = 1e-6;

export class Pacer {
  private acc = 0;
  readonly opts: PacerOptions;

  constructor(opts: Partial<PacerOptions> & { frameDt: number }) {
    this.opts = { maxFramesPerTick: 16, maxWallDt: 0.25, ...opts };
    if (!(this.opts.frameDt > 0)) throw new Error(`frameDt must be > 0, got ${this.opts.frameDt}`);
  }

  /** Sim time accumulated but not yet stepped, in seconds (always < one frame after a tick). */
  get pending(): number {
    return this.acc;
  }

  /** Account for `wallDt` seconds of wall time at `speed`; returns the frames to step. */
  tick(wallDt: number, speed: number): TickResult {
    const { frameDt, maxFramesPerTick, maxWallDt } = this.opts;
    if (!(wallDt > 0) || !(speed > 0)) return { frames: 0, dropped: 0 };
    this.acc += Math.min(wallDt, maxWallDt) * speed;
    let frames = Math.floor(this.acc / frameDt + EPS);
    this.acc = Math.max(0, this.acc - frames * frameDt);
    let dropped = 0;
    if (frames > maxFramesPerTick) {
      dropped = frames - maxFramesPerTick;
      frames = maxFramesPerTick;
    }
    return { frames, dropped };
  }

  /** Forget the backlog (on pause, reset, or when the work budget ran out). */
  reset(): void {
    this.acc = 0;
  }
}

/**
 * Steps up to `frames` frames one at a time, stopping early once `budgetMs` of work has
 * been spent (measured with `now`). Returns how many frames were stepped. `stepOne` may
 * throw; the error propagates after the frames that did succeed.
 */
export function stepWithinBudget(
  frames: number,
  stepOne: () => void,
  now: () => number,
  budgetMs: number,
): number {
  const t0 = now();
  let done = 0;
  while (done < frames) {
    stepOne();
    done++;
    if (now() - t0 >= budgetMs) break;
  }
  return done;
}

/**
 * Measures how fast sim time moves relative to wall time, smoothed over a window, so the
 * page can say "0.6x real time" when the machine cannot keep up with the chosen speed.
 */
export class RateMeter {
  private samples: { wall: number; sim: number }[] = [];
  constructor(private windowSec = 1) {}

  add(wallSec: number, simSec: number): void {
    const s = this.samples;
    if (s.length && simSec < s[s.length - 1].sim) s.length = 0; // reset went backwards
    s.push({ wall: wallSec, sim: simSec });
    while (s.length > 2 && wallSec - s[0].wall > this.windowSec) s.shift();
  }

  clear(): void {
    this.samples = [];
  }

  /** Sim seconds per wall second over the window, or null until there is enough data. */
  get rate(): number | null {
    const s = this.samples;
    if (s.length < 2) return null;
    const dw = s[s.length - 1].wall - s[0].wall;
    if (dw < 0.25) return null;
    return (s[s.length - 1].sim - s[0].sim) / dw;
  }
}
