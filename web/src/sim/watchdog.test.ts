import { describe, expect, it } from 'vitest';
import { Watchdog } from './watchdog';

function setup() {
  let t = 0;
  const pings: number[] = [];
  const hangs: number[] = [];
  const w = new Watchdog((id) => pings.push(id), (ms) => hangs.push(ms), 5000, () => t);
  return { w, pings, hangs, at: (ms: number) => (t = ms) };
}

describe('the worker watchdog', () => {
  it('sends no ping while nothing was sent', () => {
    const { w, pings, at } = setup();
    for (let i = 1; i < 20; i++) {
      at(i * 1000);
      w.check();
    }
    expect(pings).toEqual([]);
  });

  it('a worker that answers its pings is never called hung', () => {
    const { w, pings, hangs, at } = setup();
    for (let i = 1; i < 60; i++) {
      w.sent();
      at(i * 1000);
      w.check();
      w.pong(pings[pings.length - 1]);
    }
    expect(pings.length).toBe(59);
    expect(hangs).toEqual([]);
  });

  it('a ping unanswered for more than 5 s is a hang, reported once', () => {
    const { w, pings, hangs, at } = setup();
    w.sent();
    at(1000);
    w.check();
    expect(pings).toEqual([1]);
    for (const ms of [2000, 4000, 6000]) {
      at(ms);
      w.check();
    }
    expect(hangs).toEqual([]);
    at(6001);
    w.check();
    at(9000);
    w.check();
    expect(hangs).toEqual([5001]);
  });

  it('an old pong does not answer a newer ping', () => {
    const { w, pings, hangs, at } = setup();
    w.sent();
    w.check();
    w.pong(1);
    w.sent();
    at(100);
    w.check();
    w.pong(1);
    at(5200);
    w.check();
    expect(pings).toEqual([1, 2]);
    expect(hangs.length).toBe(1);
  });
});
