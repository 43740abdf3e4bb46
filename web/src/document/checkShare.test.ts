/** The page's side of the link check: a worker that answers, and one that does not. */
import { describe, expect, it, vi } from 'vitest';
import { checkGraphFile, checkShare, GRAPH_FILE_LIMIT } from './checkShare';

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

  it('refuses a graph file over 16 MiB from its size, before reading it or starting a worker', async () => {
    const text = vi.fn();
    const spawn = vi.fn();
    const big = { name: 'big.json', size: 20 << 20, text } as unknown as File;
    await expect(checkGraphFile(big, 1000, spawn)).resolves.toEqual({
      error: 'Could not open big.json: it is 20.0 MiB, over the 16 MiB a graph file may have. Your graph is kept.',
    });
    const justOver = { name: 'over.json', size: GRAPH_FILE_LIMIT + 1, text } as unknown as File;
    await expect(checkGraphFile(justOver, 1000, spawn)).resolves.toEqual({ error: expect.stringMatching(/over the 16 MiB/) });
    expect(text).not.toHaveBeenCalled();
    expect(spawn).not.toHaveBeenCalled();
  });

  it('hands a graph file within the limit to the worker, which answers what the core read', async () => {
    const w = new FakeWorker();
    const file = new File(['{}'], 'g.json');
    const result = checkGraphFile(file, 1000, () => w as unknown as Worker);
    expect(w.posted).toEqual([{ file }]);
    w.onmessage?.({ data: { error: 'Could not open g.json: not a graph. Your graph is kept.' } } as MessageEvent);
    await expect(result).resolves.toEqual({ error: 'Could not open g.json: not a graph. Your graph is kept.' });
    expect(w.terminated).toBe(true);
  });
});
