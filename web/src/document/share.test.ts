import { describe, expect, it } from 'vitest';
import { decodeShare, decodeShareLink, encodeShare, encodeShareLink, isShareHash, SHARE_ARCHIVE_LIMIT } from './share';
import { graphFile } from './testCore';

describe('share-URL codec', () => {
  const json = graphFile('stand');

  it('round-trips a graph exactly, URL-safe and smaller than the file', () => {
    const h = encodeShare(json);
    expect(isShareHash(h)).toBe(true);
    expect(h).toMatch(/^#g=[A-Za-z0-9_-]+\.[0-9a-z]+$/);
    expect(h.length).toBeLessThan(json.length);
    expect(decodeShare(h)).toBe(json);
  });

  it('round-trips non-ASCII text', () => {
    const t = JSON.stringify({ format: 'mnet-graph/1', name: 'Gång — 步行 ✓', nodes: [], edges: [] });
    expect(decodeShare(encodeShare(t))).toBe(t);
  });

  it('says a truncated link is damaged', () => {
    const h = encodeShare(json);
    const dot = h.lastIndexOf('.');
    expect(() => decodeShare(h.slice(0, dot - 10) + h.slice(dot))).toThrow(/damaged|cut off/);
    expect(() => decodeShare(h.slice(0, 40))).toThrow(/cut off|incomplete/);
  });

  it('says a tampered link is damaged', () => {
    const h = encodeShare(json);
    const i = 20;
    const flipped = h.slice(0, i) + (h[i] === 'A' ? 'B' : 'A') + h.slice(i + 1);
    expect(() => decodeShare(flipped)).toThrow(/damaged/);
    expect(() => decodeShare('#g=<script>.x')).toThrow(/characters/);
    expect(() => decodeShare('#x')).toThrow(/not a graph link/);
  });
});

describe('share links with a sampler archive', () => {
  const crouch = graphFile('crouch');
  const crouchArchive = graphFile('crouch.archive');
  const jump = graphFile('jump');
  const jumpArchive = graphFile('jump.archive');

  it('round-trips a graph and its archive exactly', () => {
    const { hash, archive } = encodeShareLink(crouch, crouchArchive);
    expect(archive).toEqual({ kind: 'included' });
    expect(hash).toMatch(/^#g=[A-Za-z0-9_-]+\.[0-9a-z]+&a=[A-Za-z0-9_-]+\.[0-9a-z]+$/);
    expect(hash.length).toBeLessThanOrEqual(SHARE_ARCHIVE_LIMIT);
    expect(decodeShareLink(hash)).toEqual({ json: crouch, archive: { text: crouchArchive } });
    expect(decodeShare(hash)).toBe(crouch);
  });

  it('leaves out an archive that would make the link too long, and says why', () => {
    const { hash, archive } = encodeShareLink(jump, jumpArchive);
    expect(hash).toBe(encodeShare(jump));
    expect(archive.kind).toBe('omitted');
    expect(archive.kind === 'omitted' && archive.reason).toMatch(/^archive not in the link \(\d+ KB compressed, limit 32 KB for the whole link\): use Save archive/);
    expect(decodeShareLink(hash)).toEqual({ json: jump, archive: null });
    // the limit is the whole hash: a tiny one leaves out even the crouch archive
    expect(encodeShareLink(crouch, crouchArchive, 1000).archive.kind).toBe('omitted');
  });

  it('the shipped archives: crouch fits the limit, jump does not', () => {
    const size = (a: string) => encodeShareLink('', a, Infinity).hash.length - encodeShare('').length;
    expect(size(crouchArchive)).toBeLessThan(8 * 1024);
    expect(size(jumpArchive)).toBeGreaterThan(SHARE_ARCHIVE_LIMIT);
  });

  it('a graph-only link, as written before archives were shared, opens as before', () => {
    // made by the encoder as it was before the archive part existed; never regenerate it
    const old = '#g=q1ZKyy_KTSxRslLKzUst0U0vSizI0DdU0lHKS8xNBYr656Qo5GTmZYNE8lNSi5WsomN1lFJT0iHMWgA.1sftl26';
    const json = '{"format":"mnet-graph/1","name":"Old link","nodes":[],"edges":[]}';
    expect(decodeShare(old)).toBe(json);
    expect(decodeShareLink(old)).toEqual({ json, archive: null });
    expect(encodeShareLink(json, null)).toEqual({ hash: old, archive: { kind: 'none' } });
  });

  it('a tampered or cut archive part is reported and the graph still decodes', () => {
    const { hash } = encodeShareLink(crouch, crouchArchive);
    const amp = hash.indexOf('&a=');
    const i = amp + 20;
    const flipped = hash.slice(0, i) + (hash[i] === 'A' ? 'B' : 'A') + hash.slice(i + 1);
    const cases = [flipped, hash.slice(0, -200), hash.slice(0, amp + 1), hash.slice(0, amp + 3) + 'x*y.z'];
    for (const h of cases) {
      const r = decodeShareLink(h);
      expect(r.json).toBe(crouch);
      expect(r.archive && 'error' in r.archive && r.archive.error, h.slice(amp)).toMatch(/damaged|cut off|incomplete|characters/);
    }
    // a damaged graph part is still an error, whatever follows it
    expect(() => decodeShareLink(hash.slice(0, 30) + hash.slice(amp))).toThrow(/damaged|cut off|incomplete/);
  });
});
