// @motion-networks/runtime: a designed controller, live, in someone else's program. A thin
// layer over the sim-core wasm (the editor's own core): documents in, poses out.
import { Sim } from './core/sim_core.js';
import { documentText, type JsonInput } from './document.js';
import { FrameClock } from './stepping.js';
import { ensureCore } from './wasm.js';

export type { JsonInput } from './document.js';
export type Vec3 = [number, number, number];
export type Quat = [number, number, number, number];

export interface SimulationOptions {
  /** The graph document (`mnet-graph/2`, as the editor saves it): an object or JSON text. */
  graph: JsonInput;
  /** Written into the document's `character` field; the core judges it. */
  character?: JsonInput;
  /** Written into the document's `world` field; the core judges it. */
  world?: JsonInput;
}

/** How `reset` restarts: `here: true` stands the character up where it lies. */
export interface ResetOptions {
  here?: boolean;
}

/** A body's pose in the world frame (metres; quaternion x, y, z, w). */
export interface BodyPose {
  name: string;
  position: Vec3;
  rotation: Quat;
}

/** A body's box: full extents in metres, its side for colouring, its mass in kg. */
export interface BodyShape {
  name: string;
  size: Vec3;
  side: 'left' | 'right' | 'center' | string;
  mass: number;
}

export interface PushOptions {
  /** A body's name, e.g. 'torso' (see `bodyShapes()`). */
  body: string;
  /** Newtons, world frame. */
  force: Vec3;
  /** Seconds of simulated time, from now. */
  duration: number;
}

/** One input of the graph (an `input` node): its range, default and current value. */
export interface GraphInput {
  name: string;
  min: number;
  max: number;
  default: number;
  value: number;
}

/** The controller of a sequence running now (docs/graph-format.md, "Sequences of
 *  controllers"): its name, seconds since it started, and while a transition blends, the
 *  controller it comes from and its own weight (1 when none). */
export interface ActiveController {
  name: string;
  time: number;
  from?: string;
  weight: number;
}

/** A world as the core reports it (docs/world-format.md): boxes and heightfields on the
 *  ground plane y = 0, each with its friction. */
export interface WorldDocument {
  format: 'mnet-world/1';
  name?: string;
  ground_friction: number;
  boxes: { size: Vec3; position: Vec3; rotation: Vec3; friction: number }[];
  heightfields: { size: [number, number]; position: Vec3; heights: number[][]; friction: number }[];
}

export interface Simulation {
  /** Advance simulated time by `seconds` in whole animation frames; the remainder carries over. */
  step(seconds: number): void;
  /** Simulated seconds (whole frames run). */
  readonly time: number;
  /** Every body's pose, in the core's body order. */
  bodies(): BodyPose[];
  /** The boxes the bodies are, in the same order as `bodies()`. */
  bodyShapes(): BodyShape[];
  /** 7 floats a body (position xyz, quaternion xyzw), the core's own f32 values. */
  poses(): Float32Array;
  /** A force on a body from now for `duration` seconds. */
  push(options: PushOptions): void;
  /** Set a graph input (a number within its range) from the next frame on; an unknown
   *  name or a value out of range throws, naming the input and its range. */
  setInput(name: string, value: number | boolean | Vec3): void;
  /** The graph's inputs with their current values, in the document's node order. */
  inputs(): GraphInput[];
  /** The terrain the character is on: the document's world as the core reads it (a shipped
   *  name resolved, every default filled in), an `mnet-world/1` object. */
  world(): WorldDocument;
  /** Whether the character has fallen (stays true until reset). */
  readonly fell: boolean;
  /** The controller running in the last frame when the document has a `sequence` of
   *  them, else null. */
  controller(): ActiveController | null;
  /** Graph evaluations per second (the step size of `step`). */
  readonly animationHz: number;
  /** Physics steps per second. */
  readonly physicsHz: number;
  /**
   * Back to time 0: to the document's initial pose, or with `{ here: true }` to that pose
   * moved to where the character lies now (its start heading kept, raised onto the terrain
   * there): standing up where it fell.
   */
  reset(options?: ResetOptions): void;
  /** Frees the core's memory; any later call throws. */
  dispose(): void;
}

const vec3 = (v: unknown): v is Vec3 => Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x));

class CoreSimulation implements Simulation {
  private sim: Sim | null;
  private readonly clock: FrameClock;
  private readonly shapes: BodyShape[];

  constructor(sim: Sim) {
    this.sim = sim;
    this.clock = new FrameClock(sim.anim_hz());
    this.shapes = JSON.parse(sim.bodies_json());
  }

  private core(what: string): Sim {
    if (!this.sim) throw new Error(`${what}: the simulation was disposed`);
    return this.sim;
  }

  step(seconds: number): void {
    const sim = this.core('step');
    const frames = this.clock.advance(seconds);
    if (frames > 0) sim.step_frames(frames);
  }

  get time(): number {
    return this.core('time').time();
  }

  poses(): Float32Array {
    return this.core('poses').poses();
  }

  bodies(): BodyPose[] {
    const p = this.poses();
    return this.shapes.map((b, i) => {
      const o = i * 7;
      return { name: b.name, position: [p[o], p[o + 1], p[o + 2]], rotation: [p[o + 3], p[o + 4], p[o + 5], p[o + 6]] };
    });
  }

  bodyShapes(): BodyShape[] {
    this.core('bodyShapes');
    return this.shapes.map((b) => ({ ...b, size: [...b.size] as Vec3 }));
  }

  push(options: PushOptions): void {
    const sim = this.core('push');
    const { body, force, duration } = options ?? ({} as PushOptions);
    if (typeof body !== 'string') throw new Error('push: `body` must be a body name (a string), e.g. "torso"');
    if (!vec3(force)) throw new Error('push: `force` must be [x, y, z], three finite numbers (newtons)');
    if (typeof duration !== 'number' || !Number.isFinite(duration) || duration <= 0) throw new Error('push: `duration` must be a finite number of seconds > 0');
    sim.push(body, force[0], force[1], force[2], duration);
  }

  setInput(name: string, value: number | boolean | Vec3): void {
    const sim = this.core('setInput');
    if (typeof name !== 'string') throw new Error('setInput: `name` must be an input name (a string)');
    // inputs are numbers; anything else is refused here, before the core sees it
    if (typeof value !== 'number') throw new Error(`setInput: input ${JSON.stringify(name)} takes a number, got ${JSON.stringify(value)}`);
    try {
      sim.set_input(name, value);
    } catch (e) {
      throw new Error(`setInput: ${e instanceof Error ? e.message : String(e)}`);
    }
  }

  inputs(): GraphInput[] {
    return JSON.parse(this.core('inputs').inputs_json());
  }

  world(): WorldDocument {
    return JSON.parse(this.core('world').world_json());
  }

  get fell(): boolean {
    return this.core('fell').fell();
  }

  controller(): ActiveController | null {
    return JSON.parse(this.core('controller').active_controller_json());
  }

  get animationHz(): number {
    return this.core('animationHz').anim_hz();
  }

  get physicsHz(): number {
    return this.core('physicsHz').physics_hz();
  }

  reset(options?: ResetOptions): void {
    const sim = this.core('reset');
    if (options?.here) sim.reset_here();
    else sim.reset();
    this.clock.reset();
  }

  dispose(): void {
    this.sim?.free();
    this.sim = null;
  }
}

/**
 * A simulation of the document's character driven by its graph. Rejects with the core's
 * message (and makes nothing) for a bad graph, character or world.
 */
export async function createSimulation(options: SimulationOptions): Promise<Simulation> {
  if (typeof options !== 'object' || options === null) throw new Error('createSimulation: expected { graph, character?, world? }');
  const text = documentText(options.graph, options.character, options.world);
  await ensureCore();
  return new CoreSimulation(new Sim(text));
}
