/**
 * The history's versions as plain data, and its rules, pure: a version per autosave point
 * (a save within MERGE_MS of an unnamed latest version replaces it, as typing a number is
 * one undo step), bounded to LIMITS (the oldest unnamed version goes first, the newest
 * never), and what each version's measured behaviour says.
 */

/** What a background run measured (the core's `run_summary_json`, trimmed). */
export interface RunSummary {
  seconds: number;
  distance_m: number;
  fell: boolean;
  fall_time: number | null;
}

/** What a push test found (the core's `push_test_json`, trimmed). */
export interface PushSummary {
  weakest_n: number;
  /** The direction whose limit is the weakest (the first such one). */
  direction: string;
  reached_max: boolean;
  directions: number;
  phases: number;
  step_n: number;
}

export type Measured<T> = { ok: true; value: T } | { ok: false; error: string };

export interface Version {
  id: number;
  /** When it was saved (ms since 1970). */
  at: number;
  /** The graph file as the autosave wrote it. */
  json: string;
  /** The graph's name in the app (the gallery name, "shared"...). */
  graph: string;
  /** The designer's name for it; a named version is kept before unnamed ones. */
  label?: string;
  /** The version it was restored from, when it is a restore. */
  restoredFrom?: number;
  run?: Measured<RunSummary>;
  push?: Measured<PushSummary>;
}

export interface Limits {
  count: number;
  /** Characters of graph text over all versions. */
  chars: number;
}

export const LIMITS: Limits = { count: 100, chars: 8_000_000 };
export const MERGE_MS = 1000;

/**
 * The list after saving `json` at `at`: unchanged when it is the latest version's text; the
 * latest replaced when it is unnamed, of the same graph and younger than MERGE_MS (a burst of
 * typing is one version) unless it is `keep` (the version a page opened with: the first edit
 * after it is its own version however soon it comes); else one more version. `nextId` is
 * the id a new version gets.
 */
export function append(
  list: Version[],
  save: { json: string; graph: string; at: number; restoredFrom?: number },
  nextId: number,
  keep?: number,
): { list: Version[]; added: Version | null; replaced: Version | null } {
  const last = list[list.length - 1];
  if (last && last.json === save.json && last.graph === save.graph) return { list, added: null, replaced: null };
  const v: Version = { id: nextId, at: save.at, json: save.json, graph: save.graph, ...(save.restoredFrom !== undefined ? { restoredFrom: save.restoredFrom } : {}) };
  const merge = last && last.id !== keep && !last.label && last.restoredFrom === undefined && save.restoredFrom === undefined && last.graph === save.graph && save.at - last.at < MERGE_MS;
  return merge ? { list: [...list.slice(0, -1), v], added: v, replaced: last } : { list: [...list, v], added: v, replaced: null };
}

/** The ids to drop so that `list` (oldest first) fits `limits`: the oldest unnamed first,
 *  then the oldest named; never the newest. */
export function overLimit(list: Version[], limits: Limits = LIMITS): number[] {
  let count = list.length;
  let chars = list.reduce((s, v) => s + v.json.length, 0);
  const drop: number[] = [];
  const candidates = [...list.slice(0, -1).filter((v) => !v.label), ...list.slice(0, -1).filter((v) => v.label)];
  for (const v of candidates) {
    if (count <= limits.count && chars <= limits.chars) break;
    drop.push(v.id);
    count--;
    chars -= v.json.length;
  }
  return drop;
}

/** What makes the motion: the file without node positions and labels (moving a node or
 *  renaming it changes no measurement, so versions that differ only so share theirs). */
export function behaviourKey(json: string): string {
  try {
    const d = JSON.parse(json) as { nodes?: Record<string, unknown>[] };
    const nodes = (d.nodes ?? []).map(({ position: _p, label: _l, ...rest }) => rest);
    return JSON.stringify({ ...d, nodes });
  } catch {
    return json;
  }
}

/** The versions where the graph started to fall: their run fell and the measured version
 *  before them did not. */
export function fallStarts(list: Version[]): Set<number> {
  const out = new Set<number>();
  let before: boolean | null = null;
  for (const v of list) {
    if (!v.run?.ok) continue;
    if (v.run.value.fell && before === false) out.add(v.id);
    before = v.run.value.fell;
  }
  return out;
}

/** The core's run report as the panel keeps it. */
export function runSummary(report: { sim_seconds: number; distance_m: number; fell: boolean; fall_time: number | null }): RunSummary {
  return { seconds: report.sim_seconds, distance_m: report.distance_m, fell: report.fell, fall_time: report.fall_time };
}

/** The core's push-test report as the panel keeps it. */
export function pushSummary(report: {
  weakest_n: number;
  config: { directions: number; phases: number; step: number };
  directions: { name: string; limit_n: number; reached_max: boolean }[];
}): PushSummary {
  const weakest = report.directions.find((d) => d.limit_n === report.weakest_n) ?? report.directions[0];
  return {
    weakest_n: report.weakest_n,
    direction: weakest?.name ?? '',
    reached_max: weakest?.reached_max ?? false,
    directions: report.config.directions,
    phases: report.config.phases,
    step_n: report.config.step,
  };
}

/** One line for a run: "walked 9.8 m in 10 s", "fell at 3.2 s (1.1 m)". */
export function describeRun(r: RunSummary): string {
  const d = `${r.distance_m.toFixed(1)} m`;
  if (r.fell) return `fell at ${(r.fall_time ?? r.seconds).toFixed(1)} s (${d})`;
  return r.distance_m >= 0.5 ? `walked ${d} in ${r.seconds.toFixed(0)} s` : `stood ${r.seconds.toFixed(0)} s (moved ${d})`;
}

/** One line for a push test: "weakest push 230 N (back-right)". */
export function describePush(p: PushSummary): string {
  return `weakest push ${p.reached_max ? '≥ ' : ''}${p.weakest_n.toFixed(0)} N${p.direction ? ` (${p.direction})` : ''}`;
}
