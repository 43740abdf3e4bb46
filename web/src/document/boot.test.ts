import { describe, expect, it } from 'vitest';
import { boot as bootWith, isLocalWork } from './boot';
import { readShare } from './readShare';
import { encodeShare, encodeShareLink } from './share';
import { graphFile, testCore } from './testCore';

/** Boot as the page does: the link read and checked by the core first. */
const boot = (hash: string) => bootWith(hash ? readShare(testCore(), hash) : null);
const same = (a: string, b: string) => expect(JSON.parse(a)).toEqual(JSON.parse(b));

describe('which graph opens', () => {
  const stand = graphFile('stand');
  const edited = JSON.stringify({ ...JSON.parse(stand), name: 'Edited stand' });

  it('the default graph without a link or an autosave', () => {
    const b = boot('');
    expect(b.name).toBe('stand');
    expect(JSON.parse(b.json)).toEqual(JSON.parse(stand));
    expect(b.notice).toBeNull();
  });

  it('a shared graph when there is no local work', () => {
    const b = boot(encodeShare(edited));
    same(b.json, edited);
    expect(b.name).toBe('shared');
    expect(b.share).toBeNull();
  });

  it('a damaged link: a clear message, and the current graph', () => {
    const h = encodeShare(edited);
    const b = boot(h.slice(0, 30) + h.slice(h.lastIndexOf('.')));
    expect(b.notice?.kind).toBe('error');
    expect(b.notice?.text).toMatch(/could not be opened: it is damaged.*current graph is kept/);
    expect(b.name).toBe('stand');
  });

  it('a link to something that is not a graph says so', () => {
    const r = readShare(testCore(), encodeShare('{"hello": 1}'));
    expect('error' in r && r.error).toMatch(/not a graph file/);
  });

  it('local work is a graph that differs from its gallery file', () => {
    expect(isLocalWork(stand, 'stand')).toBe(false);
    expect(isLocalWork(JSON.stringify(JSON.parse(stand)), 'stand')).toBe(false);
    expect(isLocalWork(edited, 'stand')).toBe(true);
    expect(isLocalWork(stand, 'shared')).toBe(true);
  });

  it('a link with an archive: the shared graph, and the archive to load with it', () => {
    const archive = graphFile('crouch.archive');
    const b = boot(encodeShareLink(edited, archive).hash);
    same(b.json, edited);
    expect(b.name).toBe('shared');
    expect(b.archive).toEqual({ text: archive });
  });

  it('a link whose archive part is damaged still opens its graph, and says what is wrong', () => {
    const { hash } = encodeShareLink(edited, graphFile('crouch.archive'));
    const b = boot(hash.slice(0, -50));
    same(b.json, edited);
    expect(b.name).toBe('shared');
    expect(b.archive && 'error' in b.archive && b.archive.error).toMatch(/damaged|cut off/);
  });

  it('a link without an archive opens as before (no archive)', () => {
    expect(boot(encodeShare(edited)).archive).toBeNull();
  });
});
