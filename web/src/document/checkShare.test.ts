/** The page's side of the link check: a worker that answers, and one that does not. */
import { describe, expect, it, vi } from 'vitest';
import { checkShare } from './checkShare';

class FakeWorker {
  onmessage: ((e: MessageEvent) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  posted: unknown[] = [];
  terminated = false;
  postMessage(m: unknown) {
    this.posted.push(m);
  }
  terminate() {
    this.terminated = true;
  }
}

describe('checkShare', () => {
  it('hands the hash to its worker and ends the worker once it answered', async () => {
    const w = new FakeWorker();
    const result = checkShare('#g=abc.1', 1000, () => w as unknown as Worker);
    expect(w.posted).toEqual([{ hash: '#g=abc.1' }]);
    w.onmessage?.({ data: { error: 'This share link could not be opened: it is damaged.' } } as MessageEvent);
    await expect(result).resolves.toEqual({ error: 'This share link could not be opened: it is damaged.' });
    expect(w.terminated).toBe(true);
  });

  it('gives up on a worker that does not answer in time, and ends it', async () => {
    vi.useFakeTimers();
    try {
      const w = new FakeWorker();
      const result = checkShare('#g=abc.1', 10_000, () => w as unknown as Worker);
      vi.advanceTimersByTime(9_999);
      expect(w.terminated).toBe(false);
      vi.advanceTimersByTime(2);
      await expect(result).resolves.toEqual({ error: expect.stringMatching(/checking it took longer than 10 s\. Your current graph is kept\.$/) });
      expect(w.terminated).toBe(true);
    } finally {
      vi.useRealTimers();
    }
  });

  it('a worker that fails says so', async () => {
    const w = new FakeWorker();
    const result = checkShare('#g=abc.1', 1000, () => w as unknown as Worker);
    w.onerror?.({ message: 'boom', preventDefault() {} } as ErrorEvent);
    await expect(result).resolves.toEqual({ error: expect.stringMatching(/could not be checked \(boom\)/) });
  });
});
