import { describe, expect, it } from 'vitest';
import { errorsIn } from './errorsIn';

describe('errorsIn', () => {
  const report = {
    ok: false,
    warnings: [],
    errors: [
      { place: 'world.boxes[1].size[0]', message: 'a' },
      { place: 'worlds', message: 'not the world' },
      { place: 'character: body "head"', message: 'b' },
      { place: 'sequence.transitions[0].blend', message: 'c' },
      { place: 'sequence', message: 'd' },
      { message: 'no place' },
    ],
  };
  it('keeps the errors placed in one section, by its whole name', () => {
    expect(errorsIn(report, 'world').map((e) => e.message)).toEqual(['a']);
    expect(errorsIn(report, 'character').map((e) => e.message)).toEqual(['b']);
    expect(errorsIn(report, 'sequence').map((e) => e.message)).toEqual(['c', 'd']);
    expect(errorsIn(null, 'world')).toEqual([]);
  });
});
