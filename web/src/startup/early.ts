/**
 * Started by the page's entry (main.tsx) while the app's bundle downloads, so that the
 * two slowest steps to the first frame are under way before the app runs: the
 * simulation worker (its script, then the core's download and compile) and the 3D view's
 * WebGL context (a second or more to make on a software renderer). The app adopts each
 * once: SimClient the worker, CharacterView the context; a restart makes new ones.
 */
import { viewContext, type ViewContext } from '../viewport/quality';
import { markOnce, STARTUP_MARKS } from './marks';

/** The extensions three.js's WebGLRenderer asks for as it starts (r187, WebGLExtensions.init). */
const THREE_FIRST_EXTENSIONS = [
  'EXT_color_buffer_float',
  'WEBGL_clip_cull_distance',
  'OES_texture_float_linear',
  'EXT_color_buffer_half_float',
  'WEBGL_multisampled_render_to_texture',
  'WEBGL_render_shared_exponent',
];

let worker: Worker | null = null;
let view: ViewContext | null = null;
/** What the worker said before the app took it: given to the app's handlers then. */
const early: Event[] = [];
const keep = (e: Event) => {
  e.preventDefault();
  early.push(e);
};

/** Starts the worker and makes the context (each failure is left for the app to meet and
 *  report: it then makes its own). */
export function startEarly(): void {
  try {
    worker = new Worker(new URL('../sim/sim.worker.ts', import.meta.url), { type: 'module', name: 'sim' });
    markOnce(STARTUP_MARKS.workerStart);
    worker.addEventListener('message', keep);
    worker.addEventListener('error', keep);
  } catch {
    worker = null;
  }
  try {
    view = viewContext();
    // The first calls that need the GPU side wait for it to finish making the context (a
    // second or more on a software renderer): made now, three.js finds them answered.
    for (const name of THREE_FIRST_EXTENSIONS) view.context?.getExtension(name);
  } catch {
    view = null;
  }
}

/** The worker started early, once; its early messages and errors reach the handlers the
 *  caller sets right after this returns (they are replayed in a microtask). */
export function takeSimWorker(): Worker | null {
  const w = worker;
  worker = null;
  if (!w) return null;
  w.removeEventListener('message', keep);
  w.removeEventListener('error', keep);
  const events = early.splice(0);
  queueMicrotask(() => {
    for (const e of events) {
      w.dispatchEvent(
        e instanceof MessageEvent ? new MessageEvent('message', { data: e.data }) : new ErrorEvent('error', { message: (e as ErrorEvent).message, cancelable: true }),
      );
    }
  });
  return w;
}

/** The view's quality and context made early, once (null: make them now). */
export function takeViewContext(): ViewContext | null {
  const v = view;
  view = null;
  return v;
}
