/**
 * Edits of the document's world (`mnet-world/1`, docs/world-format.md) as pure functions
 * of the graph document: the world panel calls them through `GraphStore.apply`, so each
 * is one undo step and is hot-swapped like any other edit. They only move JSON around:
 * the core checks what the values mean (a negative size is its error, named by place).
 */
import { copyOfShipped, isObject, type ShippedLookup } from '../document/shippedCopy';
import type { GraphDoc } from '../document/types';

export type { ShippedLookup };

export const WORLD_FORMAT = 'mnet-world/1';

export type Vec3Field = 'size' | 'position' | 'rotation';

export interface BoxDoc {
  size: unknown;
  position: unknown;
  rotation?: unknown;
  friction?: unknown;
  [key: string]: unknown;
}

export interface WorldDoc {
  format: string;
  name?: string;
  boxes?: BoxDoc[];
  [key: string]: unknown;
}

/**
 * The world a document's `world` field stands for, as an object to edit, or the reason it
 * cannot be: absent is the flat ground (no boxes), a shipped name is a copy of its file
 * named "<name> (edited)" (the shipped file itself is never changed), an object is itself.
 */
export type Editable = { ok: true; world: WorldDoc } | { ok: false; error: string };

export function editableWorld(world: unknown, shipped: ShippedLookup): Editable {
  const fail = (error: string): Editable => ({ ok: false, error });
  if (world === undefined || world === null) return { ok: true, world: { format: WORLD_FORMAT, name: 'flat ground (edited)', boxes: [] } };
  if (typeof world === 'string') {
    const copy = copyOfShipped(world, shipped, 'world');
    return copy.ok ? { ok: true, world: copy.value as WorldDoc } : fail(copy.error);
  }
  if (isObject(world)) return { ok: true, world: world as WorldDoc };
  return fail('the graph\'s "world" is neither a name nor a world object');
}

/** The boxes of an editable world ([] when it has none or they are not a list). */
export function boxesOf(world: WorldDoc): BoxDoc[] {
  return Array.isArray(world.boxes) ? world.boxes : [];
}

/** The document with its world changed by `edit`, embedded (a shipped or flat world is
 *  copied first). The same document back when the world cannot be edited or `edit`
 *  returned it unchanged, so nothing is recorded. */
export function editWorld(doc: GraphDoc, shipped: ShippedLookup, edit: (w: WorldDoc) => WorldDoc): GraphDoc {
  const e = editableWorld(doc.world, shipped);
  if (!e.ok) return doc;
  const next = edit(e.world);
  if (next === e.world) return doc;
  return { ...doc, world: next };
}

function withBoxes(world: WorldDoc, boxes: BoxDoc[]): WorldDoc {
  return { ...world, boxes };
}

/** One coordinate of a box's size, position or rotation (radians); a missing rotation is
 *  [0, 0, 0] as the core reads it. */
export function setBoxAxis(world: WorldDoc, index: number, field: Vec3Field, axis: 0 | 1 | 2, value: number): WorldDoc {
  const boxes = boxesOf(world);
  const box = boxes[index];
  if (!box) return world;
  const old = Array.isArray(box[field]) ? (box[field] as unknown[]) : [0, 0, 0];
  if (old[axis] === value) return world;
  const vec = [0, 1, 2].map((i) => (i === axis ? value : (old[i] ?? 0)));
  return withBoxes(world, boxes.map((b, i) => (i === index ? { ...b, [field]: vec } : b)));
}

/** A box's friction; `null` removes it, so the box takes the world's ground friction. */
export function setBoxFriction(world: WorldDoc, index: number, value: number | null): WorldDoc {
  const boxes = boxesOf(world);
  const box = boxes[index];
  if (!box || box.friction === (value ?? undefined)) return world;
  const { friction: _old, ...rest } = box;
  return withBoxes(world, boxes.map((b, i) => (i === index ? (value === null ? rest : { ...rest, friction: value }) : b)));
}

/** The friction of the ground plane (and of every box without its own). */
export function setGroundFriction(world: WorldDoc, value: number): WorldDoc {
  if (world.ground_friction === value) return world;
  return { ...world, ground_friction: value };
}

/** A box dragged in the 3D view: its new size, position and rotation together (one
 *  edit), rounded to millimetres and 0.0001 rad as typed values would be. */
export function placeBox(
  world: WorldDoc,
  index: number,
  p: { size: readonly number[]; position: readonly number[]; rotation: readonly number[] },
): WorldDoc {
  const boxes = boxesOf(world);
  const box = boxes[index];
  if (!box) return world;
  const placed = {
    size: p.size.map(round),
    position: p.position.map(round),
    rotation: p.rotation.map((r) => Math.round(r * 1e4) / 1e4 || 0),
  };
  const same = (k: Vec3Field) => JSON.stringify(box[k] ?? (k === 'rotation' ? [0, 0, 0] : null)) === JSON.stringify(placed[k]);
  if (same('size') && same('position') && same('rotation')) return world;
  return withBoxes(world, boxes.map((b, i) => (i === index ? { ...b, ...placed } : b)));
}

export function addBox(world: WorldDoc, box: BoxDoc): WorldDoc {
  return withBoxes(world, [...boxesOf(world), box]);
}

/** A copy of box `index` right after it in the list, one box depth further along its z
 *  (so duplicating a tread lays the next one). */
export function duplicateBox(world: WorldDoc, index: number): WorldDoc {
  const boxes = boxesOf(world);
  const box = boxes[index];
  if (!box) return world;
  const copy: BoxDoc = structuredClone(box);
  const size = Array.isArray(box.size) ? box.size : [];
  const pos = Array.isArray(box.position) ? box.position : [];
  if (typeof size[2] === 'number' && pos.length === 3 && pos.every((x) => typeof x === 'number')) {
    copy.position = [pos[0], pos[1], round(pos[2] + size[2])];
  }
  return withBoxes(world, [...boxes.slice(0, index + 1), copy, ...boxes.slice(index + 1)]);
}

export function deleteBox(world: WorldDoc, index: number): WorldDoc {
  const boxes = boxesOf(world);
  if (!boxes[index]) return world;
  return withBoxes(world, boxes.filter((_, i) => i !== index));
}

/** Millimetres (and milliradians) are plenty for a designer's box; keeps the file short. */
const round = (x: number) => Math.round(x * 1000) / 1000 || 0; // never -0

export const NEW_BOX_SIZE: [number, number, number] = [1, 0.1, 0.5];
/** How far in front of the character a new box is put. */
export const AHEAD_M = 1.5;

/**
 * A new box on the ground `AHEAD_M` in front of the pelvis, turned to the character's
 * heading: the pelvis's +z (the way the character faces, docs/physics.md) flattened onto
 * the ground. `quaternion` is x, y, z, w.
 */
export function boxAhead(pelvis: readonly number[], quaternion: readonly number[]): BoxDoc {
  const [x, y, z, w] = quaternion;
  // the rotated +z axis, x and z parts
  const fx = 2 * (x * z + w * y);
  const fz = 1 - 2 * (x * x + y * y);
  const len = Math.hypot(fx, fz);
  const [hx, hz] = len > 1e-6 ? [fx / len, fz / len] : [0, 1];
  const yaw = Math.atan2(hx, hz);
  return {
    size: [...NEW_BOX_SIZE],
    position: [round(pelvis[0] + AHEAD_M * hx), NEW_BOX_SIZE[1] / 2, round(pelvis[2] + AHEAD_M * hz)],
    rotation: [0, round(yaw), 0],
  };
}

export { toDegrees, toRadians } from '../ui/angles';
