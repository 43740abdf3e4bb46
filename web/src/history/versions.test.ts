import { describe, expect, it } from 'vitest';
import { append, behaviourKey, describePush, describeRun, fallStarts, MERGE_MS, overLimit, pushSummary, type Version } from './versions';

const v = (id: number, json = `{"n":${id}}`, extra: Partial<Version> = {}): Version => ({ id, at: id * 10_000, json, graph: 'walk', ...extra });

describe('append', () => {
  it('adds a version per save, and none for the same text again', () => {
    let r = append([], { json: 'a', graph: 'walk', at: 0 }, 1);
    expect(r.added?.id).toBe(1);
    r = append(r.list, { json: 'b', graph: 'walk', at: 5000 }, 2);
    expect(r.list.map((x) => x.json)).toEqual(['a', 'b']);
    const again = append(r.list, { json: 'b', graph: 'walk', at: 9000 }, 3);
    expect(again.added).toBeNull();
    expect(again.list).toBe(r.list);
  });

  it('merges a quick save into an unnamed latest version, never into a named one', () => {
    const first = append([], { json: 'a', graph: 'walk', at: 0 }, 1);
    const quick = append(first.list, { json: 'ab', graph: 'walk', at: MERGE_MS - 1 }, 2);
    expect(quick.list.map((x) => x.id)).toEqual([2]);
    expect(quick.replaced?.id).toBe(1);
    const named = [{ ...quick.list[0], label: 'good gait' }];
    const after = append(named, { json: 'abc', graph: 'walk', at: MERGE_MS }, 3);
    expect(after.list.map((x) => x.id)).toEqual([2, 3]);
    expect(after.replaced).toBeNull();
  });

  it('never merges into the version the page opened with', () => {
    const opened = append([], { json: 'a', graph: 'walk', at: 0 }, 1);
    const quick = append(opened.list, { json: 'ab', graph: 'walk', at: 10 }, 2, 1);
    expect(quick.list.map((x) => x.id)).toEqual([1, 2]);
    expect(quick.replaced).toBeNull();
    // the burst after it still merges
    const burst = append(quick.list, { json: 'abc', graph: 'walk', at: 20 }, 3, 1);
    expect(burst.list.map((x) => x.id)).toEqual([1, 3]);
  });

  it('keeps a restore as a version of its own', () => {
    const first = append([], { json: 'a', graph: 'walk', at: 0 }, 1);
    const r = append(first.list, { json: 'b', graph: 'walk', at: 10, restoredFrom: 7 }, 2);
    expect(r.list.map((x) => [x.id, x.restoredFrom])).toEqual([[1, undefined], [2, 7]]);
  });
});

describe('overLimit', () => {
  it('keeps the last 100 versions, dropping the oldest unnamed first', () => {
    const list = Array.from({ length: 103 }, (_, i) => v(i + 1, 'x', i === 0 ? { label: 'first' } : {}));
    expect(overLimit(list)).toEqual([2, 3, 4]);
  });

  it('bounds the text too, and drops named versions only when no unnamed one is left', () => {
    const list = [v(1, 'x'.repeat(40), { label: 'a' }), v(2, 'x'.repeat(40)), v(3, 'x'.repeat(40), { label: 'b' }), v(4, 'x'.repeat(40))];
    expect(overLimit(list, { count: 100, chars: 100 })).toEqual([2, 1]);
    expect(overLimit(list, { count: 1, chars: 1e9 })).toEqual([2, 1, 3]);
  });

  it('never drops the newest, even when it alone is over', () => {
    expect(overLimit([v(1, 'x'.repeat(10))], { count: 100, chars: 5 })).toEqual([]);
  });
});

describe('behaviourKey', () => {
  it('is the same for a move or a relabel and differs for a parameter', () => {
    const a = JSON.stringify({ format: 'f', nodes: [{ id: 'k', type: 'constant', params: { value: 1 }, position: [0, 0] }] });
    const moved = JSON.stringify({ format: 'f', nodes: [{ id: 'k', type: 'constant', params: { value: 1 }, position: [50, 9], label: 'Knee' }] });
    const edited = JSON.stringify({ format: 'f', nodes: [{ id: 'k', type: 'constant', params: { value: 2 }, position: [0, 0] }] });
    expect(behaviourKey(a)).toBe(behaviourKey(moved));
    expect(behaviourKey(a)).not.toBe(behaviourKey(edited));
  });
});

describe('fallStarts', () => {
  it('marks the versions whose run fell after one that did not', () => {
    const run = (fell: boolean) => ({ ok: true as const, value: { seconds: 10, distance_m: 3, fell, fall_time: fell ? 2 : null } });
    const list = [v(1, 'a', { run: run(false) }), v(2, 'b'), v(3, 'c', { run: run(true) }), v(4, 'd', { run: run(true) }), v(5, 'e', { run: run(false) }), v(6, 'f', { run: run(true) })];
    expect([...fallStarts(list)]).toEqual([3, 6]);
  });
});

describe('descriptions', () => {
  it('says what a run and a push test found', () => {
    expect(describeRun({ seconds: 10, distance_m: 9.84, fell: false, fall_time: null })).toBe('walked 9.8 m in 10 s');
    expect(describeRun({ seconds: 3.2, distance_m: 1.04, fell: true, fall_time: 3.2 })).toBe('fell at 3.2 s (1.0 m)');
    expect(describeRun({ seconds: 10, distance_m: 0.08, fell: false, fall_time: null })).toBe('stood 10 s (moved 0.1 m)');
    const p = pushSummary({
      weakest_n: 230,
      config: { directions: 4, phases: 2, step: 50 },
      directions: [
        { name: 'front', limit_n: 370, reached_max: false },
        { name: 'back-right', limit_n: 230, reached_max: false },
      ],
    });
    expect(describePush(p)).toBe('weakest push 230 N (back-right)');
  });
});
