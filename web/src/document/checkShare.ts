/**
 * Checks a share link in a worker of its own (readShare.ts) so neither unpacking nor the
 * core's validation of a pathological graph can block the page. A check that has not
 * answered within SHARE_CHECK_TIMEOUT_MS is given up: the worker is terminated and the
 * link refused.
 */
import type { ShareRead } from './readShare';

/** Loading the core in the worker plus reading the largest link allowed takes well under a
 *  second here; 10 s leaves room for a slow machine, not for a graph made to hang. */
export const SHARE_CHECK_TIMEOUT_MS = 10_000;

const makeWorker = (): Worker => new Worker(new URL('./shareCheck.worker.ts', import.meta.url), { type: 'module', name: 'share-check' });

export function checkShare(hash: string, timeoutMs = SHARE_CHECK_TIMEOUT_MS, spawn: () => Worker = makeWorker): Promise<ShareRead> {
  return new Promise((resolve) => {
    let worker: Worker;
    try {
      worker = spawn();
    } catch (err) {
      resolve({ error: `This share link could not be checked (no worker: ${String(err)}). Your current graph is kept.` });
      return;
    }
    const done = (r: ShareRead) => {
      clearTimeout(timer);
      worker.terminate();
      resolve(r);
    };
    const timer = setTimeout(
      () => done({ error: `This share link could not be opened: checking it took longer than ${timeoutMs / 1000} s. Your current graph is kept.` }),
      timeoutMs,
    );
    worker.onmessage = (e: MessageEvent<ShareRead>) => done(e.data);
    worker.onerror = (e) => {
      e.preventDefault();
      done({ error: `This share link could not be checked (${e.message || 'the checking worker failed'}). Your current graph is kept.` });
    };
    worker.postMessage({ hash });
  });
}
