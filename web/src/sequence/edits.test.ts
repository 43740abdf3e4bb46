import { describe, expect, it } from 'vitest';
import type { GraphDoc } from '../document/types';
import { sequenceOf, setTransitionBlend, setTransitionWhen } from './edits';

const doc: GraphDoc = {
  format: 'mnet-graph/2',
  nodes: [],
  edges: [],
  sequence: {
    start: 'a',
    controllers: [{ name: 'a', template: 'a' }, { name: 'b', template: 'b' }],
    transitions: [{ from: 'a', to: 'b', when: 'done', blend: 0.5 }, { from: 'b', to: 'a', when: 'back' }],
  },
};

describe('sequence edits', () => {
  it('set a blend and a condition, the rest of the section kept', () => {
    const slow = setTransitionBlend(doc, 1, 2);
    expect(sequenceOf(slow)!.transitions![1]).toEqual({ from: 'b', to: 'a', when: 'back', blend: 2 });
    expect(sequenceOf(slow)!.transitions![0]).toBe(sequenceOf(doc)!.transitions![0]);
    expect(sequenceOf(slow)!.controllers).toBe(sequenceOf(doc)!.controllers);
    const other = setTransitionWhen(doc, 0, 'done.out');
    expect(sequenceOf(other)!.transitions![0].when).toBe('done.out');
  });
  it('change nothing for the same value, a missing transition or a document without a sequence', () => {
    expect(setTransitionBlend(doc, 0, 0.5)).toBe(doc);
    expect(setTransitionBlend(doc, 7, 1)).toBe(doc);
    const plain: GraphDoc = { format: 'mnet-graph/2', nodes: [], edges: [] };
    expect(setTransitionWhen(plain, 0, 'x')).toBe(plain);
    expect(sequenceOf({ ...plain, sequence: [1, 2] })).toBeNull();
  });
});
