import { describe, expect, it } from 'vitest';
import { createStore } from 'zustand/vanilla';
import { ArchiveStore } from '../sampler/archiveStore';
import type { SimClient } from '../sim/SimClient';
import { EditorSession } from './session';
import { GraphStore, parseDoc } from './store';
import { graphFile, testCore } from './testCore';

/** The sim is not needed to load an archive: a client that records what it is asked. */
function session(json: string) {
  const loaded: string[] = [];
  const state = createStore(() => ({ graphName: 'shared', refused: null }));
  const client = { state, getSnapshot: state.getState, checkGraph: () => Promise.resolve(null), loadGraph: (_: string, name: string) => loaded.push(name) };
  const archives = new ArchiveStore();
  const s = new EditorSession(new GraphStore(parseDoc(json)), testCore(), client as unknown as SimClient, archives);
  return { s, archives, loaded };
}

describe('a share link\'s archive', () => {
  const crouch = graphFile('crouch');
  const archive = graphFile('crouch.archive');

  it('is loaded for the graph it came with when the core says it fits', () => {
    const { s, archives } = session(crouch);
    s.takeArchive({ text: archive }, 'shared', crouch, 'Opened the shared graph.');
    expect(archives.getLoaded()?.graph).toBe('shared');
    expect(archives.getLoaded()?.text).toBe(archive);
    expect(s.getState().notice).toEqual({ kind: 'info', text: expect.stringMatching(/^Opened the shared graph\. The sampler has the archive/) });
  });

  it('that the core refuses for the graph is not loaded, and the message says why', () => {
    const jump = graphFile('jump');
    const { s, archives } = session(jump);
    s.takeArchive({ text: archive }, 'shared', jump, 'Opened the shared graph.');
    expect(archives.getLoaded()).toBeNull();
    expect(s.getState().notice?.kind).toBe('error');
    expect(s.getState().notice?.text).toMatch(/^Opened the shared graph\. The sampler archive in the link was not loaded: it does not fit this graph \(.+\)\.$/);
  });

  it('that is damaged is reported; the graph opened all the same', () => {
    const { s, archives, loaded } = session(graphFile('stand'));
    s.offerShare({ doc: parseDoc(crouch), json: crouch, archive: { error: 'it is damaged (the checksum does not match; was it cut off or edited?)' } });
    s.acceptShare();
    expect(loaded).toEqual(['shared']);
    expect(archives.getLoaded()).toBeNull();
    expect(s.getState().notice?.text).toMatch(/Opened the shared graph\. Undo .* The sampler archive in the link was not loaded: it is damaged/);
  });

  it('a later link without an archive drops the earlier link\'s one', () => {
    const { s, archives } = session(crouch);
    s.offerShare({ doc: parseDoc(crouch), json: crouch, archive: { text: archive } });
    s.acceptShare();
    expect(archives.getLoaded()?.text).toBe(archive);
    s.offerShare({ doc: parseDoc(crouch), json: crouch, archive: null });
    s.acceptShare();
    expect(archives.getLoaded()).toBeNull();
    expect(s.getState().notice?.text).toBe('Opened the shared graph. Undo (Ctrl+Z) brings back yours.');
  });
});

describe('checking edits', () => {
  it('an edit is checked once, by the core in the worker; the page does not compile it', async () => {
    const core = testCore();
    let pageChecks = 0;
    const counting = { ...core, validate: (j: string) => (pageChecks++, core.validate(j)) };
    const checks: boolean[] = [];
    const state = createStore(() => ({ graphName: 'stand', refused: null }));
    const client = {
      state,
      getSnapshot: state.getState,
      checkGraph: (j: string, swap: boolean) => (checks.push(swap), Promise.resolve({ report: JSON.stringify(core.validate(j)) })),
      loadGraph: () => {},
    };
    const store = new GraphStore(parseDoc(graphFile('stand')));
    const s = new EditorSession(store, counting, client as unknown as SimClient, new ArchiveStore());
    const tick = () => new Promise((r) => setTimeout(r, 0));
    await tick();
    store.setParam('knee_bend', 'value', 0.2);
    expect(s.getState().status).toBe('pending');
    await tick();
    expect(checks).toEqual([false, true]);
    expect(s.getState().status).toBe('synced');
    store.setParam('knee_bend', 'value', 'oops');
    await tick();
    expect(s.getState().status).toBe('invalid');
    expect(s.getState().report?.errors[0]?.node).toBe('knee_bend');
    expect(pageChecks).toBe(0);
  });

  it('a graph the core accepts but the simulation refuses to run is the graph\'s error, not "synced"', async () => {
    const core = testCore();
    const state = createStore<{ graphName: string; refused: string | null }>(() => ({ graphName: 'stand', refused: null }));
    const client = {
      state,
      getSnapshot: state.getState,
      checkGraph: (j: string) => Promise.resolve({ report: JSON.stringify(core.validate(j)) }),
      loadGraph: () => {},
    };
    const s = new EditorSession(new GraphStore(parseDoc(graphFile('stand'))), core, client as unknown as SimClient, new ArchiveStore());
    await new Promise((r) => setTimeout(r, 0));
    expect(s.getState().status).toBe('synced');
    const why = 'channel "joint/left_knee/angle/x": the graph drives channel "joint/left_knee/angle/x" to a non-finite value (NaN or infinite) at time 0';
    state.setState({ refused: why });
    expect(s.getState().status).toBe('invalid');
    expect(s.getState().report?.errors).toEqual([{ message: `the simulation refused this graph: ${why}` }]);
    state.setState({ refused: null }); // a graph loaded
    expect(s.getState().status).toBe('synced');
  });
});
