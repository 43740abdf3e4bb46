/** Messages between the history's measurer and its worker (the wasm core's run and push test). */
export type ToMeasureWorker =
  | { type: 'run'; id: number; graph: string; seconds: number }
  | { type: 'push'; id: number; graph: string; config: string };

export type FromMeasureWorker = { type: 'done'; id: number; json: string } | { type: 'error'; id: number; message: string };

/** Sim seconds of each version's background run. */
export const RUN_SECONDS = 10;

/** The push test a version gets (`PushTestConfig`): the quick search of
 *  `scripts/results-table.mjs --quick`, 4 directions x 2 phases in 50 N steps after a 5 s
 *  warm-up, so that one test of the walk takes minutes in one worker, not an hour. */
export const PUSH_CONFIG = { directions: 4, phases: 2, step: 50, warmup: 5 };
