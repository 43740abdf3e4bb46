/**
 * What a rollout worker does with each message (rollout.worker.ts is its facade): builds
 * the graph it is sent with the wasm `Rollouts`, runs rollouts, and answers. A run that
 * arrives after its graph was refused gets the core's reason, not "no graph".
 */
import { errorMessage } from '../sim/protocol';
import { Rollouts } from '../wasm/sim_core.js';
import type { FromRolloutWorker, ToRolloutWorker } from './protocol';

export class RolloutHost {
  private rollouts: Rollouts | null = null;
  private refused: string | null = null;

  /** The answer to `msg`, or null when it needs none (a graph that was built). */
  handle(msg: ToRolloutWorker): FromRolloutWorker | null {
    try {
      if (msg.type === 'graph') {
        this.rollouts?.free();
        this.rollouts = null;
        this.refused = null;
        try {
          this.rollouts = new Rollouts(msg.graph);
        } catch (err) {
          this.refused = errorMessage(err);
          throw err;
        }
        return null;
      }
      if (!this.rollouts) throw new Error(this.refused ?? 'no graph loaded in the rollout worker');
      return { type: 'outcome', id: msg.id, json: this.rollouts.run_json(JSON.stringify(msg.params)) };
    } catch (err) {
      const message = errorMessage(err);
      return msg.type === 'run' ? { type: 'error', id: msg.id, message } : { type: 'error', id: null, generation: msg.generation, message };
    }
  }
}
