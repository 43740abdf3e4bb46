/**
 * Share links are hostile input. Each link here is refused with a message that says
 * what is wrong, quickly and without unpacking more than the limit, and nothing of it
 * would reach the editor: readShare (the function the page runs in its checking worker)
 * with the real core.
 */
import { deflateSync, strToU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { inflateBounded } from './boundedInflate';
import { readShare } from './readShare';
import { encodeShare, SHARE_HASH_LIMIT, SHARE_TEXT_LIMIT } from './share';
import { parseDoc } from './store';
import { graphFile, testCore } from './testCore';

const core = testCore();

const b64url = (bytes: Uint8Array): string => Buffer.from(bytes).toString('base64url');
/** A link part made by hand: any data, any checksum. */
const link = (data: string, sum = '0') => `#g=${data}.${sum}`;
const graph = (nodes: unknown[], edges: unknown[] = []) => JSON.stringify({ format: 'mnet-graph/1', name: 'hostile', nodes, edges });

/** Reads `hash` and returns the error; fails the test if it opened or took long. */
function refusal(hash: string): string {
  const t0 = performance.now();
  const r = readShare(core, hash);
  const ms = performance.now() - t0;
  expect(ms, 'reading a hostile link must stay fast').toBeLessThan(3000);
  if (!('error' in r)) throw new Error(`the link opened: ${JSON.stringify(r.doc).slice(0, 200)}`);
  expect(r.error).toMatch(/^This share link could not be opened: .+\. Your current graph is kept\.$/);
  return r.error;
}

describe('hostile share links', () => {
  it('a deflate bomb (40 MB of graph in a small link) stops at the limit', () => {
    const bomb = graph([{ id: 'a', type: 'constant', label: 'x'.repeat(40 * 1024 * 1024) }]);
    const hash = encodeShare(bomb);
    expect(hash.length).toBeLessThan(100 * 1024);
    const heap0 = process.memoryUsage().heapUsed;
    expect(refusal(hash)).toMatch(/graph in it is too large \(it unpacks to more than 4 MB/);
    // the 40 MB text was never built (the check ends just past 4 MB)
    expect(process.memoryUsage().heapUsed - heap0).toBeLessThan(32 * 1024 * 1024);
  });

  it('the bounded inflate gives back what fits and stops at what does not', () => {
    const text = strToU8('y'.repeat(SHARE_TEXT_LIMIT));
    expect(Buffer.from(inflateBounded(deflateSync(text), SHARE_TEXT_LIMIT)).equals(text)).toBe(true);
    expect(() => inflateBounded(deflateSync(strToU8('y'.repeat(SHARE_TEXT_LIMIT + 1))), SHARE_TEXT_LIMIT)).toThrow(/more than/);
  });

  it('a truncated link, a wrong checksum, a missing checksum', () => {
    const h = encodeShare(graphFile('stand'));
    const dot = h.lastIndexOf('.');
    expect(refusal(h.slice(0, dot - 40) + h.slice(dot))).toMatch(/damaged/);
    expect(refusal(h.slice(0, dot + 1) + 'zzzz')).toMatch(/checksum does not match/);
    expect(refusal(h.slice(0, dot))).toMatch(/checksum is missing/);
    expect(refusal('#g=')).toMatch(/checksum is missing|damaged/);
  });

  it('text that is not base64url, and base64 that is not deflate', () => {
    expect(refusal(link('<img src=x onerror=alert(1)>'))).toMatch(/characters a share link never has/);
    expect(refusal(link('%00%FF'))).toMatch(/characters/);
    expect(refusal(link(b64url(strToU8('{"format":"mnet-graph/1"}'))))).toMatch(/damaged/);
  });

  it('a link of 1 MB of random data, and one over the 2 MB limit', () => {
    const bytes = new Uint8Array(768 * 1024).map((_, i) => (i * 2654435761) >>> 24);
    const mb = link(b64url(bytes));
    expect(mb.length).toBeGreaterThan(1000 * 1024);
    expect(refusal(mb)).toMatch(/damaged/);
    expect(refusal(link('A'.repeat(SHARE_HASH_LIMIT)))).toMatch(/too long/);
  });

  it('a checksummed link whose text is not JSON, or JSON that is not a graph', () => {
    expect(refusal(encodeShare('not json at all'))).toMatch(/cannot read its graph/);
    expect(refusal(encodeShare('[1,2,3]'))).toMatch(/cannot read its graph/);
    expect(refusal(encodeShare('{"hello": 1}'))).toMatch(/cannot read its graph/);
    expect(refusal(encodeShare('['.repeat(100000)))).toMatch(/cannot read its graph/);
  });

  it('a label that is an object, params that are a list', () => {
    expect(refusal(encodeShare(graph([{ id: 'c', type: 'constant', label: { toString: 1 } }])))).toMatch(/label|string/);
    expect(refusal(encodeShare(graph([{ id: 'c', type: 'constant', params: [1, 2] }])))).toMatch(/params|map|object/);
    // the same document from anywhere else (an autosave) is refused before a view renders it
    expect(() => parseDoc(graph([{ id: 'c', type: 'constant', label: { a: 1 } }]))).toThrow(/node "c": "label" is not a text/);
    expect(() => parseDoc(graph([{ id: 'c', type: 'constant', position: [0, null] }]))).toThrow(/"position"/);
  });

  it('NaN, infinite and huge numbers', () => {
    const constant = (value: string) => encodeShare(graph([{ id: 'c', type: 'constant', params: { value: 0 } }]).replace('"value":0', `"value":${value}`));
    expect(refusal(constant('NaN'))).toMatch(/cannot read its graph/);
    expect(refusal(constant('Infinity'))).toMatch(/cannot read its graph/);
    expect(refusal(constant('1e999'))).toMatch(/cannot read its graph|finite|range/);
    // the core names the place and the number (written short by newer cores)
    expect(refusal(constant('3.5e38'))).toMatch(/node "c" port "value": .+ is (out of range for|not) a (finite )?32-bit number/);
    expect(refusal(constant('-1e300'))).toMatch(/is (out of range for|not) a (finite )?32-bit number/);
    const farAway = graph([{ id: 'c', type: 'constant', params: { value: 1 }, position: [1e308, -1e308] }]);
    expect(readShare(core, encodeShare(farAway))).not.toHaveProperty('error'); // a far position is no harm
  });

  it('a graph the core does not accept (unknown node type, a wire to nowhere)', () => {
    expect(refusal(encodeShare(graph([{ id: 'x', type: 'no_such_node' }])))).toMatch(/refuses its graph \(.*unknown node type/);
    expect(refusal(encodeShare(graph([{ id: 'c', type: 'constant' }], [{ from: 'c.out', to: 'ghost.in' }])))).toMatch(/refuses its graph/);
  });

  it('a real graph still opens', () => {
    const r = readShare(core, encodeShare(graphFile('walk')));
    expect('error' in r ? r.error : r.doc.nodes.length).toBeGreaterThan(10);
  });
});
