/**
 * Notices a simulation worker that stopped answering. After messages were sent to it the
 * watchdog sends a ping (at most one at a time, at most once per check); the worker
 * handles messages strictly in order, so its pong proves that everything sent before the
 * ping was done. A ping unanswered for `timeoutMs` means a step, a swap or a reply that
 * does not come back: the worker is hung or gone, and `onHang` is called once.
 *
 * WATCHDOG_MS = 5 s: the longest thing the worker does between two messages is one tick
 * (within its 30 ms budget) or compiling a graph (well under a second for the 200-node
 * graph here); 5 s is far beyond either, and short enough for a designer waiting.
 */
export const WATCHDOG_MS = 5000;
/** How often the watchdog looks (ms). */
export const WATCHDOG_CHECK_MS = 1000;

export class Watchdog {
  private dirty = false;
  private pingId = 0;
  private pingAt: number | null = null;
  private fired = false;

  constructor(
    private sendPing: (id: number) => void,
    private onHang: (waitedMs: number) => void,
    private timeoutMs = WATCHDOG_MS,
    private now: () => number = () => performance.now(),
  ) {}

  /** A message the worker must get through was sent. */
  sent(): void {
    this.dirty = true;
  }

  pong(id: number): void {
    if (id === this.pingId) this.pingAt = null;
  }

  /** Called every WATCHDOG_CHECK_MS while the worker is meant to be running. */
  check(): void {
    if (this.fired) return;
    const t = this.now();
    if (this.pingAt !== null) {
      if (t - this.pingAt > this.timeoutMs) {
        this.fired = true;
        this.onHang(t - this.pingAt);
      }
      return;
    }
    if (!this.dirty) return;
    this.dirty = false;
    this.pingAt = t;
    this.sendPing(++this.pingId);
  }
}
