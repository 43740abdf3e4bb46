import { describe, expect, it } from 'vitest';
import { Pacer, RateMeter, stepWithinBudget } from './pacing';

const dt = 1 / 60;

function run(p: Pacer, ticks: number, wallDt: number, speed: number): number {
  let frames = 0;
  for (let i = 0; i < ticks; i++) frames += p.tick(wallDt, speed).frames;
  return frames;
}

describe('Pacer', () => {
  it('steps one frame per 60 Hz display frame at 1x', () => {
    const p = new Pacer({ frameDt: dt });
    expect(run(p, 60, 1 / 60, 1)).toBe(60);
  });

  it('at 1/16x releases one frame about every 16 display frames', () => {
    const p = new Pacer({ frameDt: dt });
    const released: number[] = [];
    for (let i = 0; i < 64; i++) if (p.tick(1 / 60, 1 / 16).frames) released.push(i);
    expect(released).toEqual([15, 31, 47, 63]);
  });

  it('at 4x steps four frames per display frame', () => {
    const p = new Pacer({ frameDt: dt });
    for (let i = 0; i < 10; i++) expect(p.tick(1 / 60, 4).frames).toBe(4);
  });

  it('keeps fractional frames between ticks (144 Hz display, 1x)', () => {
    const p = new Pacer({ frameDt: dt });
    expect(run(p, 144, 1 / 144, 1)).toBe(60);
    expect(p.pending).toBeLessThan(dt);
  });

  it('sim time tracks speed x wall time for irregular ticks', () => {
    const p = new Pacer({ frameDt: dt });
    let wall = 0;
    let frames = 0;
    for (let i = 0; i < 500; i++) {
      const w = 0.005 + ((i * 7919) % 13) / 1000; // 5..17 ms, deterministic jitter
      wall += w;
      frames += p.tick(w, 0.5).frames;
    }
    expect(Math.abs(frames * dt - 0.5 * wall)).toBeLessThanOrEqual(dt);
  });

  it('caps the frames per tick and reports the dropped backlog', () => {
    const p = new Pacer({ frameDt: dt, maxFramesPerTick: 8, maxWallDt: 1 });
    const r = p.tick(0.5, 4); // 2 s of sim time = 120 frames owed
    expect(r.frames).toBe(8);
    expect(r.dropped).toBe(112);
    expect(p.pending).toBeLessThan(dt); // the backlog does not carry over into a spiral
  });

  it('clamps a long wall gap (hidden tab) to maxWallDt', () => {
    const p = new Pacer({ frameDt: dt, maxFramesPerTick: 1000, maxWallDt: 0.25 });
    expect(p.tick(30, 1).frames).toBe(15);
  });

  it('ignores zero, negative and NaN inputs', () => {
    const p = new Pacer({ frameDt: dt });
    expect(p.tick(0, 1).frames).toBe(0);
    expect(p.tick(-1, 1).frames).toBe(0);
    expect(p.tick(NaN, 1).frames).toBe(0);
    expect(p.tick(0.1, 0).frames).toBe(0);
    expect(p.pending).toBe(0);
  });

  it('reset forgets the partial frame', () => {
    const p = new Pacer({ frameDt: dt });
    p.tick(dt * 0.9, 1);
    p.reset();
    expect(p.tick(dt * 0.5, 1).frames).toBe(0);
  });

  it('rejects a non-positive frame duration', () => {
    expect(() => new Pacer({ frameDt: 0 })).toThrow(/frameDt/);
  });
});

describe('stepWithinBudget', () => {
  it('steps all frames when they are cheap', () => {
    let n = 0;
    expect(stepWithinBudget(5, () => n++, () => 0, 10)).toBe(5);
    expect(n).toBe(5);
  });

  it('stops once the budget is spent', () => {
    let clock = 0;
    const done = stepWithinBudget(10, () => (clock += 4), () => clock, 10);
    expect(done).toBe(3); // 4, 8, 12 ms -> stop after the third
  });

  it('propagates an error from a step', () => {
    let n = 0;
    expect(() =>
      stepWithinBudget(5, () => {
        if (++n === 2) throw new Error('NaN');
      }, () => 0, 10),
    ).toThrow('NaN');
    expect(n).toBe(2);
  });
});

describe('RateMeter', () => {
  it('reports sim seconds per wall second', () => {
    const m = new RateMeter(1);
    expect(m.rate).toBeNull();
    for (let i = 0; i <= 60; i++) m.add(i / 60, (i / 60) * 0.5);
    expect(m.rate).toBeCloseTo(0.5, 5);
  });

  it('starts over when sim time goes backwards (reset)', () => {
    const m = new RateMeter(1);
    for (let i = 0; i <= 60; i++) m.add(i / 60, i / 60);
    m.add(1.02, 0);
    expect(m.rate).toBeNull();
  });
});
