/**
 * The share-URL codec: `#g=<base64url(deflate(graph json))>.<checksum>`. The checksum
 * (FNV-1a of the JSON) tells a truncated or tampered link from a real one.
 */
import { deflateSync, inflateSync, strFromU8, strToU8 } from 'fflate';

const PREFIX = '#g=';

function fnv1a(s: string): string {
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) {
    h ^= s.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return (h >>> 0).toString(36);
}

function toBase64Url(bytes: Uint8Array): string {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(s: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(s)) throw new Error('it contains characters a share link never has');
  const b64 = s.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (s.length % 4)) % 4);
  let bin: string;
  try {
    bin = atob(b64);
  } catch {
    throw new Error('it is damaged (not valid base64url; was it cut off?)');
  }
  return Uint8Array.from(bin, (c) => c.charCodeAt(0));
}

/** The hash (with `#g=`) for a graph file's text. */
export function encodeShare(json: string): string {
  return `${PREFIX}${toBase64Url(deflateSync(strToU8(json), { level: 9 }))}.${fnv1a(json)}`;
}

/** True when a location hash is a share link (well formed or not). */
export function isShareHash(hash: string): boolean {
  return hash.startsWith(PREFIX);
}

/** The graph text of a share hash; throws an Error saying what is wrong with it. */
export function decodeShare(hash: string): string {
  if (!isShareHash(hash)) throw new Error('it is not a graph link (#g=...)');
  const body = hash.slice(PREFIX.length);
  const dot = body.lastIndexOf('.');
  if (dot < 0) throw new Error('it is incomplete (the checksum is missing; was it cut off?)');
  const data = body.slice(0, dot);
  const sum = body.slice(dot + 1);
  let json: string;
  try {
    json = strFromU8(inflateSync(fromBase64Url(data)));
  } catch (err) {
    const msg = err instanceof Error ? err.message : String(err);
    throw new Error(msg.startsWith('it ') ? msg : 'it is damaged (the compressed graph does not unpack; was it cut off?)');
  }
  if (fnv1a(json) !== sum) throw new Error('it is damaged (the checksum does not match; was it cut off or edited?)');
  return json;
}
