/**
 * What a tracking worker does with each message (track.worker.ts is its facade): holds one
 * replica of the core's search (the wasm `Tracker`) and answers. The search and its
 * meaning stay in the core; this only passes its answers on.
 */
import { errorMessage } from '../sim/protocol';
import { Tracker } from '../wasm/sim_core.js';
import type { FromTrackWorker, Step, ToTrackWorker } from './protocol';

export class TrackHost {
  private tracker: Tracker | null = null;

  handle(msg: ToTrackWorker): FromTrackWorker {
    try {
      switch (msg.type) {
        case 'start':
          this.free();
          this.tracker = new Tracker(msg.bvh, msg.name, msg.options);
          return { type: 'step', id: msg.id, step: this.step(this.tracker.progress_json()) };
        case 'costs':
          return { type: 'costs', id: msg.id, costs: this.held().costs(msg.from, msg.to) };
        case 'advance':
          return { type: 'step', id: msg.id, step: this.step(this.held().advance(msg.costs)) };
        case 'result': {
          const t = this.held();
          return { type: 'result', id: msg.id, result: { graph: t.graph_json(), poses: t.reference_poses(), animHz: t.anim_hz() } };
        }
      }
    } catch (err) {
      return { type: 'error', id: msg.id, message: errorMessage(err) };
    }
  }

  free(): void {
    this.tracker?.free();
    this.tracker = null;
  }

  private held(): Tracker {
    if (!this.tracker) throw new Error('no clip is being tracked in this worker');
    return this.tracker;
  }

  private step(progressJson: string): Step {
    return { progress: JSON.parse(progressJson), samples: this.held().sample_count() };
  }
}
