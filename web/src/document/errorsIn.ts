/** The core's errors about one section of the document, out of a validation report: those
 *  whose place is in the top-level field `section` (`world.boxes[3].size[1]`,
 *  `character: body "head"`, `sequence.transitions[0].blend`), for that section's panel. */
import type { Problem, Report } from './core';

export type PlacedProblem = Problem & { place: string };

export function errorsIn(report: Report | null, section: string): PlacedProblem[] {
  if (!report) return [];
  const inSection = new RegExp(`^${section}(?![A-Za-z0-9_])`);
  return report.errors.filter((e): e is PlacedProblem => typeof e.place === 'string' && inSection.test(e.place));
}
