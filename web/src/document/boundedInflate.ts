/**
 * Inflates raw DEFLATE data, refusing to produce more than `limit` bytes. A share link is
 * hostile input: a few hundred KB of deflate can expand a thousandfold, so the output is
 * counted while it is produced and the inflate stops as soon as it passes the limit,
 * before the memory is spent. fflate's streaming `Inflate` inflates everything pushed so
 * far in one go, so the input is pushed in small chunks: one chunk can expand to at most
 * about 1032 times its size (DEFLATE's best ratio), i.e. half a MB past the limit.
 */
import { Inflate } from 'fflate';

const CHUNK = 512;

export class InflateLimitError extends Error {}

export function inflateBounded(data: Uint8Array, limit: number): Uint8Array {
  const parts: Uint8Array[] = [];
  let total = 0;
  let ended = false;
  const inflate = new Inflate((chunk, final) => {
    total += chunk.length;
    if (total > limit) throw new InflateLimitError(`it unpacks to more than ${limit} bytes`);
    parts.push(chunk);
    if (final) ended = true;
  });
  for (let i = 0; i < data.length; i += CHUNK) {
    const end = Math.min(i + CHUNK, data.length);
    inflate.push(data.subarray(i, end), end === data.length);
  }
  if (data.length === 0) inflate.push(new Uint8Array(0), true);
  if (!ended) throw new Error('unexpected end of the compressed data');
  const out = new Uint8Array(total);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}
