/**
 * Edits of the document's character (`mnet-character/1`, docs/character-format.md) as pure
 * functions of the graph document: the character panel calls them through
 * `GraphStore.apply`, so each is one undo step and is hot-swapped like any other edit.
 * They only move JSON around: the core checks what the values mean (a negative mass is its
 * error, named by body).
 */
import type { Report } from '../document/core';
import { errorsIn } from '../document/errorsIn';
import { copyOfShipped, isObject, type ShippedLookup } from '../document/shippedCopy';
import type { GraphDoc } from '../document/types';

export type { ShippedLookup };

export const CHARACTER_FORMAT = 'mnet-character/1';
/** The character a graph without a `character` field drives. */
const DEFAULT_NAME = 'humanoid';

export interface BodyDoc {
  name?: unknown;
  mass?: unknown;
  size?: unknown;
  [key: string]: unknown;
}

export type Gain = 'kp' | 'kd' | 'max_torque';
export const GAINS: Gain[] = ['kp', 'kd', 'max_torque'];

export interface JointDoc {
  name?: unknown;
  kind?: unknown;
  kp?: unknown;
  kd?: unknown;
  max_torque?: unknown;
  limits?: unknown;
  [key: string]: unknown;
}

export interface CharacterDoc {
  format: string;
  name?: string;
  bodies?: BodyDoc[];
  joints?: JointDoc[];
  [key: string]: unknown;
}

/**
 * The character a document's `character` field stands for, as an object to edit, or why
 * it cannot be: absent is the humanoid, a shipped name is a copy of its file named
 * "<name> (edited)" (the shipped file itself is never changed), an object is itself.
 */
export type Editable = { ok: true; character: CharacterDoc } | { ok: false; error: string };

export function editableCharacter(character: unknown, shipped: ShippedLookup): Editable {
  if (character === undefined || character === null || typeof character === 'string') {
    const copy = copyOfShipped(typeof character === 'string' ? character : DEFAULT_NAME, shipped, 'character');
    return copy.ok ? { ok: true, character: copy.value as CharacterDoc } : copy;
  }
  if (isObject(character)) return { ok: true, character: character as CharacterDoc };
  return { ok: false, error: 'the graph\'s "character" is neither a name nor a character object' };
}

export const bodiesOf = (c: CharacterDoc): BodyDoc[] => (Array.isArray(c.bodies) ? c.bodies : []);
export const jointsOf = (c: CharacterDoc): JointDoc[] => (Array.isArray(c.joints) ? c.joints : []);

/** The document with its character changed by `edit`, embedded (a shipped character is
 *  copied first). The same document back when the character cannot be edited or `edit`
 *  returned it unchanged, so nothing is recorded. */
export function editCharacter(doc: GraphDoc, shipped: ShippedLookup, edit: (c: CharacterDoc) => CharacterDoc): GraphDoc {
  const e = editableCharacter(doc.character, shipped);
  if (!e.ok) return doc;
  const next = edit(e.character);
  if (next === e.character) return doc;
  return { ...doc, character: next };
}

/** `list` with item `index` replaced by `change(item)`; the same list when unchanged. */
function replaced<T>(list: T[], index: number, change: (item: T) => T): T[] | null {
  const item = list[index];
  if (item === undefined) return null;
  const next = change(item);
  return next === item ? null : list.map((x, i) => (i === index ? next : x));
}

export function setBodyMass(c: CharacterDoc, body: number, mass: number): CharacterDoc {
  const bodies = replaced(bodiesOf(c), body, (b) => (b.mass === mass ? b : { ...b, mass }));
  return bodies ? { ...c, bodies } : c;
}

/** One full extent (m) of a body's box. */
export function setBodySize(c: CharacterDoc, body: number, axis: 0 | 1 | 2, value: number): CharacterDoc {
  const bodies = replaced(bodiesOf(c), body, (b) => {
    const old = Array.isArray(b.size) ? (b.size as unknown[]) : [0, 0, 0];
    if (old[axis] === value) return b;
    return { ...b, size: [0, 1, 2].map((i) => (i === axis ? value : (old[i] ?? 0))) };
  });
  return bodies ? { ...c, bodies } : c;
}

/** A joint's gain; `null` removes it, so the core derives it from the body again. */
export function setJointGain(c: CharacterDoc, joint: number, gain: Gain, value: number | null): CharacterDoc {
  const joints = replaced(jointsOf(c), joint, (j) => {
    if (j[gain] === (value ?? undefined)) return j;
    const { [gain]: _old, ...rest } = j;
    return value === null ? rest : { ...rest, [gain]: value };
  });
  return joints ? { ...c, joints } : c;
}

/**
 * One end (0: min, 1: max) of a joint's limit about `axis` ("x", "y", "z"), in radians.
 * `fallback` is the pair the core runs when the file gives none (its other end is kept).
 */
export function setJointLimit(c: CharacterDoc, joint: number, axis: string, end: 0 | 1, value: number, fallback: readonly [number, number]): CharacterDoc {
  const joints = replaced(jointsOf(c), joint, (j) => {
    const limits = isObject(j.limits) ? j.limits : {};
    const old = Array.isArray(limits[axis]) ? (limits[axis] as unknown[]) : fallback;
    if (old[end] === value) return j;
    const pair = end === 0 ? [value, old[1]] : [old[0], value];
    return { ...j, limits: { ...limits, [axis]: pair } };
  });
  return joints ? { ...c, joints } : c;
}

/** A joint's free axes by its kind (docs/character-format.md: hinge x, universal x and z, ball x, y, z). */
export function freeAxes(kind: unknown): string[] {
  if (kind === 'hinge') return ['x'];
  if (kind === 'universal') return ['x', 'z'];
  if (kind === 'ball') return ['x', 'y', 'z'];
  return [];
}

/** The core's complaints about the character, out of a validation report: the issues whose
 *  place is in the graph's `character` (e.g. `character: body "head"`), with the body or
 *  joint they name. */
export interface CharacterIssue {
  place: string;
  message: string;
  body: string | null;
  joint: string | null;
}

export function characterIssues(report: Report | null): CharacterIssue[] {
  return errorsIn(report, 'character').map((e) => {
    const named = (what: string) => new RegExp(`${what} "([^"]*)"`).exec(e.place)?.[1] ?? null;
    return { place: e.place, message: e.message, body: named('body'), joint: named('joint') };
  });
}

/** The character as a file of its own (`Save character…`): the shipped file the document
 *  names (absent: the humanoid's) as it is, or its embedded object; null when there is none. */
export function characterFileText(character: unknown, shipped: ShippedLookup): string | null {
  if (character === undefined || character === null) return shipped(DEFAULT_NAME) ?? null;
  if (typeof character === 'string') return shipped(character) ?? null;
  return isObject(character) ? `${JSON.stringify(character, null, 2)}\n` : null;
}
