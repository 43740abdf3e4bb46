/**
 * Checks hostile input in a worker of its own so neither unpacking nor the core's reading
 * and validation of a pathological graph can block the page: a share link (readShare.ts)
 * and a graph file opened or dropped (readGraph.ts). A check that has not answered within
 * SHARE_CHECK_TIMEOUT_MS is given up: the worker is terminated and the input refused.
 */
import type { Opened } from '../files/readGraph';
import type { ShareRead } from './readShare';

/** Loading the core in the worker plus reading the largest link allowed takes well under a
 *  second here; 10 s leaves room for a slow machine, not for a graph made to hang. */
export const SHARE_CHECK_TIMEOUT_MS = 10_000;
/** The largest graph file opened: the core's own limit for a graph file (16 MiB). */
export const GRAPH_FILE_LIMIT = 16 << 20;

/** What the checking worker is asked: one request, one reply. */
export type CheckRequest = { hash: string } | { file: File };
export type FileRead = Opened | { error: string };

const makeWorker = (): Worker => new Worker(new URL('./shareCheck.worker.ts', import.meta.url), { type: 'module', name: 'share-check' });

/** Sends `request` to a fresh worker; `refuse(why)` words a failure for the designer. */
function askWorker<T>(request: CheckRequest, timeoutMs: number, spawn: () => Worker, refuse: (why: string) => { error: string }): Promise<T | { error: string }> {
  return new Promise((resolve) => {
    let worker: Worker;
    try {
      worker = spawn();
    } catch (err) {
      resolve(refuse(`it could not be checked (no worker: ${String(err)})`));
      return;
    }
    const done = (r: T | { error: string }) => {
      clearTimeout(timer);
      worker.terminate();
      resolve(r);
    };
    const timer = setTimeout(() => done(refuse(`checking it took longer than ${timeoutMs / 1000} s`)), timeoutMs);
    worker.onmessage = (e: MessageEvent<T>) => done(e.data);
    worker.onerror = (e) => {
      e.preventDefault();
      done(refuse(`it could not be checked (${e.message || 'the checking worker failed'})`));
    };
    worker.postMessage(request);
  });
}

export function checkShare(hash: string, timeoutMs = SHARE_CHECK_TIMEOUT_MS, spawn: () => Worker = makeWorker): Promise<ShareRead> {
  return askWorker<ShareRead>({ hash }, timeoutMs, spawn, (why) => ({
    error: `This share link could not be opened: ${why}. Your current graph is kept.`,
  }));
}

/**
 * Reads and checks a graph file off the UI thread: a file over GRAPH_FILE_LIMIT is refused
 * from its size, before any of it is read; the worker reads the rest and the core checks it.
 */
export function checkGraphFile(file: File, timeoutMs = SHARE_CHECK_TIMEOUT_MS, spawn: () => Worker = makeWorker): Promise<FileRead> {
  const refuse = (why: string) => ({ error: `Could not open ${file.name}: ${why}. Your graph is kept.` });
  if (file.size > GRAPH_FILE_LIMIT) {
    const mib = (n: number) => `${(n / (1 << 20)).toFixed(1)} MiB`;
    return Promise.resolve(refuse(`it is ${mib(file.size)}, over the ${GRAPH_FILE_LIMIT >> 20} MiB a graph file may have`));
  }
  return askWorker<FileRead>({ file }, timeoutMs, spawn, refuse);
}
