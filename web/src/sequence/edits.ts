/**
 * Edits of a document's `sequence` section (docs/graph-format.md, "Sequences of
 * controllers") as plain data: each returns a new document (the same one when nothing
 * changes). The core judges the values: a blend out of range or a `when` naming no boolean
 * comes back as an error naming `sequence.transitions[i]...`, and the edit is kept.
 */
import type { GraphDoc } from '../document/types';

export interface TransitionDoc {
  from?: string;
  to?: string;
  when?: string;
  blend?: number;
  [key: string]: unknown;
}

export interface SequenceDoc {
  start?: string;
  controllers?: { name?: string; template?: string }[];
  transitions?: TransitionDoc[];
  [key: string]: unknown;
}

/** The document's sequence section, or null when it has none (or it is not an object). */
export function sequenceOf(doc: GraphDoc): SequenceDoc | null {
  const s = doc.sequence;
  return s && typeof s === 'object' && !Array.isArray(s) ? (s as SequenceDoc) : null;
}

/** The same transition default the core applies when `blend` is left out. */
export const DEFAULT_BLEND_S = 0.5;

function setTransition(doc: GraphDoc, index: number, patch: Partial<TransitionDoc>): GraphDoc {
  const seq = sequenceOf(doc);
  const list = Array.isArray(seq?.transitions) ? seq!.transitions! : [];
  const old = list[index];
  if (!seq || !old || Object.entries(patch).every(([k, v]) => old[k] === v)) return doc;
  const transitions = list.map((t, i) => (i === index ? { ...t, ...patch } : t));
  return { ...doc, sequence: { ...seq, transitions } };
}

/** Transition `index`'s blend, seconds. */
export function setTransitionBlend(doc: GraphDoc, index: number, blend: number): GraphDoc {
  return setTransition(doc, index, { blend });
}

/** Transition `index`'s condition: a boolean output `node.port` (or `node`). */
export function setTransitionWhen(doc: GraphDoc, index: number, when: string): GraphDoc {
  return setTransition(doc, index, { when });
}
