// Fixed-step accumulation: the core advances in whole animation frames (each one graph
// evaluation and physics_hz / anim_hz physics steps), so step(seconds) runs the frames that
// are due and keeps the remainder for the next call. Time is counted in frames, not summed
// in floating point, so 60 calls of 1/60 s at 60 Hz are exactly 60 frames.

/** Due frames are rounded up when within this fraction of a frame (float error in `seconds`). */
const FRAME_EPSILON = 1e-6;

export class FrameClock {
  private requested = 0; // seconds asked for since the start (or the last reset)
  private done = 0; // whole frames run

  constructor(readonly hz: number) {}

  /** How many frames to run now for `seconds` more of simulated time. */
  advance(seconds: number): number {
    if (typeof seconds !== 'number' || !Number.isFinite(seconds) || seconds < 0) {
      throw new Error(`step: seconds must be a finite number >= 0, got ${String(seconds)}`);
    }
    this.requested += seconds;
    const due = Math.floor(this.requested * this.hz + FRAME_EPSILON);
    const n = Math.max(0, due - this.done);
    this.done += n;
    return n;
  }

  /** Simulated seconds asked for but not yet run (less than one frame). */
  get remainder(): number {
    return Math.max(0, this.requested - this.done / this.hz);
  }

  reset(): void {
    this.requested = 0;
    this.done = 0;
  }
}
