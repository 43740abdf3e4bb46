// Driving a graph's inputs from the keyboard or a gamepad, shared by the game demo and the
// editor's Drive mode: W/ArrowUp raise the speed input and S/ArrowDown lower it (it stays
// where it was left), A/D or ArrowLeft/Right turn while held (back to straight on release),
// Space holds an action input (`jump`, `action`...) at its maximum, at its minimum when let go.
// Pure (no DOM): keys and stick in, input values out.

/** An input as the core lists it (the runtime's GraphInput, the editor's InputInfo). */
export interface InputRange {
  name: string;
  min: number;
  max: number;
  default: number;
  value: number;
}

/** The inputs that mean forward speed, turning and an action (a key a controller switch
 *  reads: docs/graph-format.md, "Sequences of controllers"), found by name. */
export interface DriveTargets {
  speed: InputRange | null;
  turn: InputRange | null;
  action: InputRange | null;
}

export type DriveKey = 'faster' | 'slower' | 'left' | 'right' | 'action';

const KEYS: Record<string, DriveKey> = {
  KeyW: 'faster',
  ArrowUp: 'faster',
  KeyS: 'slower',
  ArrowDown: 'slower',
  KeyA: 'left',
  ArrowLeft: 'left',
  KeyD: 'right',
  ArrowRight: 'right',
  Space: 'action',
};

/** The drive key of a `KeyboardEvent.code`, or null. */
export function driveKeyFor(code: string): DriveKey | null {
  return KEYS[code] ?? null;
}

// By meaning: `speed`, `walk_speed`, `forward_velocity`...; `turn_rate`, `yaw_rate`, `steer`...
const SPEED = /speed|velocity|forward/i;
const TURN = /turn|yaw|steer/i;
const ACTION = /jump|action/i;

/** The speed, turn and action inputs of a graph, or null when it has none (nothing to drive). */
export function driveTargets(inputs: readonly InputRange[]): DriveTargets | null {
  const turn = inputs.find((i) => TURN.test(i.name)) ?? null;
  const speed = inputs.find((i) => i !== turn && SPEED.test(i.name)) ?? null;
  const action = inputs.find((i) => i !== turn && i !== speed && ACTION.test(i.name)) ?? null;
  return speed || turn || action ? { speed, turn, action } : null;
}

/** Seconds to sweep the speed input over its whole range with a key held. */
const SPEED_SWEEP_S = 2;
/** Seconds for the turn input to go from straight to full. */
const TURN_RAMP_S = 0.25;
/** Stick deflections below this are drift, not steering. */
export const STICK_DEADZONE = 0.15;

const clamp = (v: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, v));
const deadzone = (v: number) => (Math.abs(v) < STICK_DEADZONE ? 0 : v);

export interface InputChange {
  name: string;
  value: number;
}

/**
 * Held keys and a stick turned into input values, changed only when they move. Times are
 * seconds on one clock (`performance.now() / 1000`, which key events' `timeStamp` share):
 * a key counts for exactly as long as it was held, however far apart the frames are.
 */
export class Drive {
  private held = new Set<DriveKey>();
  private clock: number | null = null;
  private stickX = 0;
  private stickY = 0;
  private speedValue: number;
  private turnValue: number;
  private sent = new Map<string, number>();

  constructor(readonly targets: DriveTargets) {
    this.speedValue = targets.speed?.value ?? 0;
    this.turnValue = targets.turn?.value ?? 0;
    this.markSent();
  }

  /** A key went down at time `t`; true when it is one of the drive's (the page claims it). */
  press(code: string, t: number): boolean {
    const k = this.keyFor(code);
    if (k) {
      this.advance(t);
      this.held.add(k);
    }
    return k !== null;
  }

  release(code: string, t: number): boolean {
    const k = this.keyFor(code);
    if (k) {
      this.advance(t);
      this.held.delete(k);
    }
    return k !== null;
  }

  /** Space is the action key only when there is an action input (else it stays the page's). */
  private keyFor(code: string): DriveKey | null {
    const k = driveKeyFor(code);
    return k === 'action' && !this.targets.action ? null : k;
  }

  /** Lets go of every key (the window lost focus: no keyup will come). */
  releaseAll(t: number): void {
    this.advance(t);
    this.held.clear();
  }

  /** A gamepad's left stick at time `t`: x right +, y down + (the Gamepad API's axes 0 and 1). */
  stick(x: number, y: number, t: number): void {
    this.advance(t);
    this.stickX = deadzone(Number.isFinite(x) ? clamp(x, -1, 1) : 0);
    this.stickY = deadzone(Number.isFinite(y) ? clamp(y, -1, 1) : 0);
  }

  get speed(): number | null {
    return this.targets.speed ? this.speedValue : null;
  }

  get turn(): number | null {
    return this.targets.turn ? this.turnValue : null;
  }

  /**
   * Takes the speed the host shows now (a slider moved, a reset restored the default) when
   * nothing here is changing it; the turn stays the drive's own (straight unless held).
   */
  adopt(inputs: readonly InputRange[]): void {
    const speed = this.targets.speed;
    if (!speed || this.held.has('faster') || this.held.has('slower') || this.stickY !== 0) return;
    const shown = inputs.find((i) => i.name === speed.name)?.value;
    if (shown === undefined || !Number.isFinite(shown) || shown === this.sent.get(speed.name)) return;
    this.speedValue = clamp(shown, speed.min, speed.max);
    this.sent.set(speed.name, shown);
  }

  /** Back to the inputs' defaults (the simulation's reset restores them), straight ahead. */
  reset(): void {
    this.speedValue = this.targets.speed?.default ?? 0;
    this.turnValue = this.targets.turn?.default ?? 0;
    this.markSent();
  }

  /** Holds on until time `t`; the inputs whose value changed since the last update, to set. */
  update(t: number): InputChange[] {
    this.advance(t);
    const { speed, turn } = this.targets;
    const out: InputChange[] = [];
    const send = (target: InputRange | null, v: number) => {
      if (target && this.sent.get(target.name) !== v) {
        this.sent.set(target.name, v);
        out.push({ name: target.name, value: v });
      }
    };
    send(speed, this.speedValue);
    send(turn, this.turnValue);
    const action = this.targets.action;
    if (action) send(action, this.held.has('action') ? action.max : action.min);
    return out;
  }

  /** Integrates what is held from the last time seen to `t` (a clock going back counts 0). */
  private advance(t: number): void {
    if (!Number.isFinite(t)) return;
    const step = this.clock === null ? 0 : Math.max(0, t - this.clock);
    this.clock = this.clock === null ? t : Math.max(this.clock, t);
    const { speed, turn } = this.targets;
    if (speed) {
      const keys = (this.held.has('faster') ? 1 : 0) - (this.held.has('slower') ? 1 : 0);
      const push = this.stickY !== 0 ? -this.stickY : keys;
      this.speedValue = clamp(this.speedValue + (push * (speed.max - speed.min) * step) / SPEED_SWEEP_S, speed.min, speed.max);
    }
    if (turn) {
      const keys = (this.held.has('left') ? 1 : 0) - (this.held.has('right') ? 1 : 0);
      const want = this.stickX !== 0 ? -this.stickX : keys; // left +, as the inputs are
      const straight = clamp(0, turn.min, turn.max);
      const goal = want > 0 ? straight + want * (turn.max - straight) : straight + want * (straight - turn.min);
      const rate = (Math.max(turn.max - straight, straight - turn.min) * step) / TURN_RAMP_S;
      this.turnValue = clamp(goal, this.turnValue - rate, this.turnValue + rate);
    }
  }

  private markSent(): void {
    if (this.targets.speed) this.sent.set(this.targets.speed.name, this.speedValue);
    if (this.targets.turn) this.sent.set(this.targets.turn.name, this.turnValue);
    if (this.targets.action) this.sent.set(this.targets.action.name, this.targets.action.value);
  }
}
