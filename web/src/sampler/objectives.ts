/** The objectives a graph's "sampling" section exposes, and the values the sliders send. */
export interface SamplingObjective {
  name: string;
  min: number;
  max: number;
  tolerance: number;
}

/** The graph document's objectives (none without a "sampling" section). */
export function objectivesOf(doc: Record<string, unknown>): SamplingObjective[] {
  return (doc.sampling as { objectives?: SamplingObjective[] } | undefined)?.objectives ?? [];
}

/** Every objective's value: the one set, else the middle of its range (where a slider starts). */
export function objectiveValues(objectives: SamplingObjective[], set: Record<string, number> = {}): Record<string, number> {
  return Object.fromEntries(objectives.map((o) => [o.name, set[o.name] ?? (o.min + o.max) / 2]));
}
