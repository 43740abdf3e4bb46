import { createStore } from 'zustand/vanilla';
import { describe, expect, it } from 'vitest';
import { ArchiveStore } from '../sampler/archiveStore';
import type { SimClient } from '../sim/SimClient';
import { applyOverlay, OverlayStore, paramsChanged, withoutEdited } from './overlay';
import { EditorSession } from './session';
import { GraphStore, parseDoc, serializeDoc } from './store';
import { graphFile, testCore } from './testCore';
import type { GraphDoc } from './types';

const doc = (values: number[]): GraphDoc => ({
  format: 'mnet-graph/1',
  nodes: values.map((v, i) => ({ id: `c${i}`, type: 'constant', params: { value: v } })),
  edges: [],
});
const valueOf = (d: GraphDoc, id: string) => d.nodes.find((n) => n.id === id)?.params?.value;

describe('the sampler overlay (pure)', () => {
  it('is the params that differ, within f32 rounding', () => {
    const base = doc([1, 2, 0.1]);
    const next = doc([1, 3, Math.fround(0.1)]);
    expect(paramsChanged(base, next)).toEqual([{ node: 'c1', param: 'value', value: 3 }]);
  });

  it('applies on top of a document without touching it, and skips nodes that are gone', () => {
    const base = doc([1, 2]);
    const o = { source: 'sampler', values: [{ node: 'c1', param: 'value', value: 9 }, { node: 'gone', param: 'value', value: 1 }] };
    const shown = applyOverlay(base, o);
    expect(valueOf(shown, 'c1')).toBe(9);
    expect(valueOf(base, 'c1')).toBe(2);
    expect(shown.nodes[0]).toBe(base.nodes[0]);
  });

  it('loses a value once the designer edits that param', () => {
    const o = { source: 'sampler', values: [{ node: 'c0', param: 'value', value: 5 }, { node: 'c1', param: 'value', value: 6 }] };
    expect(withoutEdited(o, doc([1, 2]), doc([1, 7])).values).toEqual([{ node: 'c0', param: 'value', value: 5 }]);
    expect(withoutEdited(o, doc([1, 2]), doc([1, 2]))).toBe(o);
  });
});

describe('the sampler overlay in the session (real core)', () => {
  function setup() {
    const swapped: string[] = [];
    // the worker's side of a check, with the real core: its report, and the swap when valid
    const checkGraph = (j: string, swap: boolean) => {
      const report = testCore().validate(j);
      if (swap && report.ok) swapped.push(j);
      return Promise.resolve({ report: JSON.stringify(report) });
    };
    const state = createStore(() => ({ graphName: 'crouch', refused: null }));
    const client = { state, getSnapshot: state.getState, checkGraph, loadGraph: () => {} };
    const store = new GraphStore(parseDoc(graphFile('crouch')));
    const overlays = new OverlayStore();
    const session = new EditorSession(store, testCore(), client as unknown as SimClient, new ArchiveStore(), overlays);
    const node = store.getDoc().nodes.find((n) => n.type === 'constant' || typeof n.params?.value === 'number')!;
    return { store, overlays, session, swapped, node };
  }
  const tick = () => new Promise((r) => setTimeout(r, 0));
  const lastSwap = (swapped: string[]) => parseDoc(swapped[swapped.length - 1]);

  it('runs on top of the document; an ordinary edit keeps it; commit is one undoable edit; drop goes back', async () => {
    const { store, overlays, session, swapped, node } = setup();
    const other = store.getDoc().nodes.find((n) => n.id !== node.id && n.position)!;
    const before = node.params!.value as number;
    overlays.set({ source: 'sampler', values: [{ node: node.id, param: 'value', value: before + 0.25 }] });
    await tick();
    expect(valueOf(lastSwap(swapped), node.id)).toBe(before + 0.25);
    expect(valueOf(store.getDoc(), node.id)).toBe(before); // the document itself is not changed

    store.moveNodes([{ id: other.id, position: [5, 5] }]);
    await tick();
    expect(valueOf(lastSwap(swapped), node.id)).toBe(before + 0.25); // re-applied on top
    expect(session.getState().overlay?.values.length).toBe(1);

    session.commitOverlay();
    await tick();
    expect(overlays.get()).toBeNull();
    expect(valueOf(store.getDoc(), node.id)).toBe(before + 0.25);
    store.undo();
    expect(valueOf(store.getDoc(), node.id)).toBe(before);
    expect(store.getDoc().nodes.find((n) => n.id === other.id)?.position).toEqual([5, 5]);

    overlays.set({ source: 'sampler', values: [{ node: node.id, param: 'value', value: 42 }] });
    await tick();
    session.dropOverlay();
    await tick();
    expect(serializeDoc(lastSwap(swapped))).toBe(serializeDoc(store.getDoc()));
  });

  it('an edit of an overlaid value wins over the overlay', async () => {
    const { store, overlays, swapped, node } = setup();
    overlays.set({ source: 'sampler', values: [{ node: node.id, param: 'value', value: 3 }] });
    store.setParam(node.id, 'value', 0.5);
    await tick();
    expect(overlays.get()).toBeNull();
    expect(valueOf(lastSwap(swapped), node.id)).toBe(0.5);
  });
});
