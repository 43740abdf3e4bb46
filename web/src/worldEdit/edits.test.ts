import { describe, expect, it } from 'vitest';
import type { GraphDoc } from '../document/types';
import { shippedWorldText } from '../worlds';
import * as edit from './edits';
import { worldIssues } from './issues';

const graph = (world?: unknown): GraphDoc => ({ format: 'mnet-graph/2', nodes: [], edges: [], ...(world === undefined ? {} : { world }) });
const box = (z: number): edit.BoxDoc => ({ size: [4, 0.1, 0.3], position: [0, 0.05, z] });
const embedded = (boxes: edit.BoxDoc[]) => ({ format: edit.WORLD_FORMAT, name: 'mine', boxes });
const worldOf = (d: GraphDoc) => d.world as edit.WorldDoc;

describe('the world to edit', () => {
  it('is an empty embedded world for the flat ground', () => {
    const d = edit.editWorld(graph(), shippedWorldText, (w) => edit.addBox(w, box(2)));
    expect(worldOf(d)).toEqual({ format: 'mnet-world/1', name: 'flat ground (edited)', boxes: [box(2)] });
  });

  it('is a copy of a shipped world, renamed, the shipped text unchanged', () => {
    const before = shippedWorldText('stairs-up-10cm')!;
    const d = edit.editWorld(graph('stairs-up-10cm'), shippedWorldText, (w) => edit.deleteBox(w, 0));
    const shipped = JSON.parse(before) as edit.WorldDoc;
    expect(worldOf(d).name).toBe('stairs-up-10cm (edited)');
    expect(worldOf(d).boxes).toEqual(shipped.boxes!.slice(1));
    expect(shippedWorldText('stairs-up-10cm')).toBe(before);
  });

  it('cannot be a name this build does not ship', () => {
    const e = edit.editableWorld('atlantis', shippedWorldText);
    expect(e.ok).toBe(false);
    expect(!e.ok && e.error).toMatch(/"atlantis" is not a shipped world/);
    const d = graph('atlantis');
    expect(edit.editWorld(d, shippedWorldText, (w) => edit.addBox(w, box(1)))).toBe(d);
  });

  it('records nothing for an edit that changes nothing', () => {
    const d = graph(embedded([box(1)]));
    expect(edit.editWorld(d, shippedWorldText, (w) => edit.setBoxAxis(w, 0, 'size', 1, 0.1))).toBe(d);
    expect(edit.editWorld(d, shippedWorldText, (w) => edit.deleteBox(w, 5))).toBe(d);
  });
});

describe('box edits', () => {
  const w = embedded([box(1), box(2)]);

  it('set one coordinate, leaving the rest and the other boxes', () => {
    const next = edit.setBoxAxis(w, 1, 'position', 1, 0.2);
    expect(next.boxes![1].position).toEqual([0, 0.2, 2]);
    expect(next.boxes![0]).toBe(w.boxes![0]);
    expect(w.boxes![1].position).toEqual([0, 0.05, 2]);
  });

  it('give a box without a rotation one from [0, 0, 0]', () => {
    expect(edit.setBoxAxis(w, 0, 'rotation', 1, 0.5).boxes![0].rotation).toEqual([0, 0.5, 0]);
  });

  it('keep a bad value for the core to name', () => {
    expect(edit.setBoxAxis(w, 0, 'size', 0, -1).boxes![0].size).toEqual([-1, 0.1, 0.3]);
  });

  it('set and clear the friction', () => {
    const icy = edit.setBoxFriction(w, 0, 0.2);
    expect(icy.boxes![0].friction).toBe(0.2);
    expect('friction' in edit.setBoxFriction(icy, 0, null).boxes![0]).toBe(false);
  });

  it('set the ground friction, the boxes untouched', () => {
    const icy = edit.setGroundFriction(w, 0.2);
    expect(icy.ground_friction).toBe(0.2);
    expect(icy.boxes).toBe(w.boxes);
    expect(edit.setGroundFriction(icy, 0.2)).toBe(icy);
  });

  it('duplicate a box right after it, one depth further', () => {
    const next = edit.duplicateBox(w, 0);
    expect(next.boxes).toHaveLength(3);
    expect(next.boxes![1]).toEqual({ size: [4, 0.1, 0.3], position: [0, 0.05, 1.3] });
    expect(next.boxes![2]).toBe(w.boxes![1]);
  });

  it('delete a box', () => {
    expect(edit.deleteBox(w, 0).boxes).toEqual([box(2)]);
  });
});

describe('a new box', () => {
  it('lies on the ground 1.5 m ahead of a character facing +z', () => {
    expect(edit.boxAhead([0.1, 0.9, 0.2], [0, 0, 0, 1])).toEqual({ size: [1, 0.1, 0.5], position: [0.1, 0.05, 1.7], rotation: [0, 0, 0] });
  });

  it('turns with the heading (a quarter turn left faces +x)', () => {
    const s = Math.SQRT1_2;
    const b = edit.boxAhead([0, 0.9, 0], [0, s, 0, s]);
    expect(b.position).toEqual([1.5, 0.05, 0]);
    expect((b.rotation as number[])[1]).toBeCloseTo(Math.PI / 2, 3);
  });
});

describe('degrees', () => {
  it('round-trip a typed angle exactly as typed', () => {
    for (const d of [5, -30, 90, 12.5]) expect(edit.toDegrees(edit.toRadians(d))).toBe(d);
  });
});

describe('the core\'s world errors', () => {
  it('are the report\'s issues placed in the world, with their box', () => {
    const report = {
      ok: false,
      warnings: [],
      errors: [
        { place: 'world.boxes[3].size[1]', message: 'must be a size in metres from 0.001 to 1000, found -1' },
        { place: 'world', message: 'unknown field' },
        { place: 'node "n1" param "value"', message: 'not a number', node: 'n1' },
        { message: 'no place' },
      ],
    };
    expect(worldIssues(report)).toEqual([
      { place: 'world.boxes[3].size[1]', message: 'must be a size in metres from 0.001 to 1000, found -1', box: 3 },
      { place: 'world', message: 'unknown field', box: null },
    ]);
    expect(worldIssues(null)).toEqual([]);
  });
});

describe('a box dragged in the 3D view', () => {
  const w = embedded([box(1)]);
  it('takes its new size, position and rotation in one edit, rounded', () => {
    const next = edit.placeBox(w, 0, { size: [4, 0.1000004, 0.3], position: [0.25, 0.05, 1.1234567], rotation: [0, 0.123456, -0] });
    expect(next.boxes![0]).toEqual({ size: [4, 0.1, 0.3], position: [0.25, 0.05, 1.123], rotation: [0, 0.1235, 0] });
  });
  it('records nothing when it was let go where it was', () => {
    expect(edit.placeBox(w, 0, { size: [4, 0.1, 0.3], position: [0, 0.05, 1], rotation: [0, 0, 0] })).toBe(w);
  });
});
