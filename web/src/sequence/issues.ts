/** The core's complaints about the sequence section, out of a validation report: the issues
 *  whose place is in `sequence` (e.g. `sequence.transitions[1].blend`), for its panel. */
import type { Report } from '../document/core';

export interface SequenceIssue {
  place: string;
  message: string;
  /** The transition the place is in, when it is in one. */
  transition: number | null;
}

export function sequenceIssues(report: Report | null): SequenceIssue[] {
  if (!report) return [];
  return report.errors
    .filter((e) => typeof e.place === 'string' && /^sequence(\.|$)/.test(e.place))
    .map((e) => {
      const m = /^sequence\.transitions\[(\d+)\]/.exec(e.place!);
      return { place: e.place!, message: e.message, transition: m ? Number(m[1]) : null };
    });
}
