/** The core's complaints about the world, out of a validation report: the issues whose
 *  place is in the graph's `world` (e.g. `world.boxes[3].size[1]`), for the world panel. */
import type { Report } from '../document/core';
import { errorsIn } from '../document/errorsIn';

export interface WorldIssue {
  place: string;
  message: string;
  /** The box the place is in, when it is in one. */
  box: number | null;
}

export function worldIssues(report: Report | null): WorldIssue[] {
  return errorsIn(report, 'world').map((e) => {
    const m = /^world\.boxes\[(\d+)\]/.exec(e.place);
    return { place: e.place, message: e.message, box: m ? Number(m[1]) : null };
  });
}
