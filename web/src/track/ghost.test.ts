/** The ghost's frame at a simulation time, and its life: kept for its graph, gone after. */
import { describe, expect, it } from 'vitest';
import { graphFile } from '../document/testCore';
import { GraphStore, parseDoc } from '../document/store';
import { followGraph, ghostFrame, ghostFrames, ghostStore, showGhost } from './ghost';

describe('ghost', () => {
  it('frame = round(t x hz), clamped to the clip; frames only when the poses fit the bodies', () => {
    expect(ghostFrame(0, 30, 10)).toBe(0);
    expect(ghostFrame(0.1, 30, 10)).toBe(3);
    expect(ghostFrame(0.049, 30, 10)).toBe(1);
    expect(ghostFrame(5, 30, 10)).toBe(9);
    expect(ghostFrame(-1, 30, 10)).toBe(0);
    expect(ghostFrame(Number.NaN, 30, 10)).toBe(0);
    expect(ghostFrames(new Float32Array(2 * 3 * 7), 3)).toBe(2);
    expect(ghostFrames(new Float32Array(2 * 3 * 7), 4)).toBe(0);
    expect(ghostFrames(new Float32Array(0), 3)).toBe(0);
  });

  it('stays while the old graph still runs and for its own graph; goes when another follows', () => {
    ghostStore.setState({ ghost: { graphName: 'clip-tracked', poses: new Float32Array(7), animHz: 30, seen: false }, show: true });
    followGraph('walk'); // the simulation has not taken the tracked graph yet
    expect(ghostStore.getState().ghost).not.toBeNull();
    followGraph('clip-tracked');
    expect(ghostStore.getState().ghost?.seen).toBe(true);
    followGraph('walk');
    expect(ghostStore.getState().ghost).toBeNull();
  });

  it('an undo back to the document it was opened over removes it; edits of its own keep it', () => {
    const before = parseDoc(graphFile('walk'));
    const store = new GraphStore(before);
    const tracked = parseDoc(graphFile('crouch'));
    store.open(tracked, { undoable: true });
    showGhost({ graphName: 'clip-tracked', poses: new Float32Array(7), animHz: 30, seen: false }, store, before);
    store.apply((d) => ({ ...d, name: 'renamed' }));
    expect(ghostStore.getState().ghost).not.toBeNull();
    store.undo(); // back to the tracked document
    expect(ghostStore.getState().ghost).not.toBeNull();
    store.undo(); // back to what was open before
    expect(ghostStore.getState().ghost).toBeNull();
  });
});
