import { describe, expect, it } from 'vitest';
import { decodeShare, encodeShare, isShareHash } from './share';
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
