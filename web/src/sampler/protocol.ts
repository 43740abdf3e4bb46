/** Messages between the sampler's pool and its rollout workers. */

/** `generation`: which load of the pool this graph is (its refusal names it). */
export type ToRolloutWorker = { type: 'graph'; graph: string; generation: number } | { type: 'run'; id: number; params: number[] };

export type FromRolloutWorker =
  | { type: 'outcome'; id: number; json: string }
  /** `id` null: the graph of load `generation` was refused. */
  | { type: 'error'; id: number | null; generation?: number; message: string };

/** A candidate as the core's search draws it (`SamplerSearch.next_batch_json`). */
export interface Candidate {
  index: number;
  params: number[];
  round: number;
  level: number;
  epoch: number;
}

/** Where the search stands (`SamplerSearch.progress_json`). */
export interface Progress {
  tried: number;
  successes: number;
  success_rate: number;
  round: number;
  level: number;
  best_cost: [number | null, number | null];
  median_cost: [number | null, number | null];
  covered_cells: number;
  cells: number;
  target: number[] | null;
}

/** The parts of an archive file (`mnet-archive/1`) the panel shows. */
export interface ArchiveView {
  dims: { name: string }[];
  descriptors: string[];
  objectives: { name: string; min: number; max: number; tolerance: number }[];
  samples: { params: number[]; descriptors: (number | null)[]; cost: number; round: number }[];
  stats: { tried: number; best_curve: [number, number][] };
}
