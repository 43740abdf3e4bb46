/**
 * The share-URL codec: `#g=<base64url(deflate(graph json))>.<checksum>`, optionally
 * followed by `&a=<base64url(deflate(sampler archive json))>.<checksum>`. Each checksum
 * (FNV-1a of the text) tells a truncated or tampered part from a real one.
 *
 * Versions: the first links held the graph part only. The archive part was added after
 * it, so an old link is simply a link without an archive and decodes exactly as before
 * (no version field is needed; the graph part's format is unchanged). The archive goes
 * last so a cut-off link loses the archive, never the graph. Both parts are carried as
 * text: what an archive means, and whether it fits the graph, is the core's to say.
 */
import { deflateSync, strFromU8, strToU8 } from 'fflate';
import { InflateLimitError, inflateBounded } from './boundedInflate';

const PREFIX = '#g=';
const ARCHIVE = '&a=';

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

/**
 * The longest hash that may carry an archive, in characters (1 KB = 1024 here). The hash
 * never reaches a server, and Chrome takes 2 MB, but a link is pasted into chats, mail
 * and issue trackers, which shorten, cut or refuse messages of some tens of KB. 32 KB
 * holds the crouch graph with its shipped archive (about 8 KB) with room to spare; the
 * jump archive alone compresses to about 35 KB, so it goes as a file. A graph is always
 * carried whatever its size (as before archives were shared).
 */
export const SHARE_ARCHIVE_LIMIT = 32 * 1024;

/**
 * The most text one part of a link (the graph, the archive) may unpack to: 4 MiB. A link
 * is hostile input (a 520 KB link once unpacked to a 400 MB graph); the largest shipped
 * graph is 110 KB and the largest archive 121 KB, so real work stays far below it.
 */
export const SHARE_TEXT_LIMIT = 4 * 1024 * 1024;

/** The longest hash read at all, in characters: Chrome's 2 MB limit on a URL. */
export const SHARE_HASH_LIMIT = 2 * 1024 * 1024;

function pack(text: string): string {
  return `${toBase64Url(deflateSync(strToU8(text), { level: 9 }))}.${fnv1a(text)}`;
}

/** The text of one `<data>.<checksum>` part; throws an Error saying what is wrong. */
function unpack(part: string, what: string): string {
  const dot = part.lastIndexOf('.');
  if (dot < 0) throw new Error('it is incomplete (the checksum is missing; was it cut off?)');
  const data = part.slice(0, dot);
  const sum = part.slice(dot + 1);
  let text: string;
  try {
    text = strFromU8(inflateBounded(fromBase64Url(data), SHARE_TEXT_LIMIT));
  } catch (err) {
    if (err instanceof InflateLimitError) throw new Error(`the ${what} in it is too large (it unpacks to more than ${SHARE_TEXT_LIMIT / 1024 / 1024} MB, the limit for a link)`);
    const msg = err instanceof Error ? err.message : String(err);
    throw new Error(msg.startsWith('it ') ? msg : `it is damaged (the compressed ${what} does not unpack; was it cut off?)`);
  }
  if (fnv1a(text) !== sum) throw new Error('it is damaged (the checksum does not match; was it cut off or edited?)');
  return text;
}

const kb = (chars: number): string => `${Math.ceil(chars / 1024)} KB`;

/** The hash (with `#g=`) for a graph file's text. */
export function encodeShare(json: string): string {
  return PREFIX + pack(json);
}

/** What became of the archive offered to a link. */
export type ArchiveInLink = { kind: 'none' } | { kind: 'included' } | { kind: 'omitted'; reason: string };

/**
 * The hash for a graph and, when the whole hash stays within `limit`, its sampler
 * archive; otherwise the graph only, and the reason in words for the designer.
 */
export function encodeShareLink(
  json: string,
  archive: string | null,
  limit = SHARE_ARCHIVE_LIMIT,
): { hash: string; archive: ArchiveInLink } {
  const hash = encodeShare(json);
  if (archive === null) return { hash, archive: { kind: 'none' } };
  const part = pack(archive);
  const whole = hash + ARCHIVE + part;
  if (whole.length <= limit) return { hash: whole, archive: { kind: 'included' } };
  const reason = `archive not in the link (${kb(part.length)} compressed, limit ${kb(limit)} for the whole link): use Save archive and send the file`;
  return { hash, archive: { kind: 'omitted', reason } };
}

/** The archive part of a link: none, its text, or what is wrong with it. */
export type SharedArchive = null | { text: string } | { error: string };

/**
 * The graph text and the archive of a share hash. A bad graph part throws an Error saying
 * what is wrong; a bad archive part does not (the graph still opens) and is reported.
 */
export function decodeShareLink(hash: string): { json: string; archive: SharedArchive } {
  if (!isShareHash(hash)) throw new Error('it is not a graph link (#g=...)');
  if (hash.length > SHARE_HASH_LIMIT) throw new Error(`it is too long (${kb(hash.length)}, the limit is ${kb(SHARE_HASH_LIMIT)})`);
  const body = hash.slice(PREFIX.length);
  // base64url and the checksum never hold '&': a link without one is graph-only
  const amp = body.indexOf('&');
  const json = unpack(amp < 0 ? body : body.slice(0, amp), 'graph');
  if (amp < 0) return { json, archive: null };
  const rest = body.slice(amp);
  if (!rest.startsWith(ARCHIVE)) return { json, archive: { error: 'it is damaged (the archive part is cut off)' } };
  try {
    return { json, archive: { text: unpack(rest.slice(ARCHIVE.length), 'archive') } };
  } catch (err) {
    return { json, archive: { error: (err as Error).message } };
  }
}

/** True when a location hash is a share link (well formed or not). */
export function isShareHash(hash: string): boolean {
  return hash.startsWith(PREFIX);
}

/** The graph text of a share hash; throws an Error saying what is wrong with it. */
export function decodeShare(hash: string): string {
  return decodeShareLink(hash).json;
}
