import { describe, expect, it } from 'vitest';
import { flattenReadouts, formatNumber } from './readouts';

describe('flattenReadouts', () => {
  it('flattens the core sensor report into labelled rows', () => {
    const rows = flattenReadouts({
      time: 1.5,
      com: [0, 1, 0.03],
      feet: [
        { in_contact: true, normal_force: 357.2, center_of_pressure: [0.09, 0, 0.03] },
        { in_contact: false, normal_force: 0, center_of_pressure: [] },
      ],
      bad_contact: false,
      note: null,
    });
    expect(rows.map((r) => r.label)).toEqual([
      'time',
      'com',
      'feet 1 · in contact',
      'feet 1 · normal force',
      'feet 1 · center of pressure',
      'feet 2 · in contact',
      'feet 2 · normal force',
      'bad contact',
      'note',
    ]);
    expect(rows[1].value).toEqual({ kind: 'vector', value: [0, 1, 0.03] });
    expect(rows[2].value).toEqual({ kind: 'bool', value: true });
    expect(rows[8].value).toEqual({ kind: 'text', value: '—' });
  });

  it('stops at maxRows', () => {
    const big = Object.fromEntries(Array.from({ length: 100 }, (_, i) => [`s${i}`, i]));
    expect(flattenReadouts(big, '', 10)).toHaveLength(10);
  });
});

describe('formatNumber', () => {
  it('rounds and never shows a negative zero', () => {
    expect(formatNumber(1.23456)).toBe('1.235');
    expect(formatNumber(-0.0001)).toBe('0.000');
    expect(formatNumber(-0.5, 1)).toBe('-0.5');
    expect(formatNumber(NaN)).toBe('NaN');
  });
});
