import { describe, expect, it } from 'vitest';
import { firstViewCorner } from './firstView';

const view = { width: 1000, height: 500 };
const bounds = { x: 0, y: 0, width: 4000, height: 3000 };

describe('firstViewCorner', () => {
  it('keeps the bounds corner when something is in view there', () => {
    const items = [
      { x: 900, y: 450, width: 200, height: 100 },
      { x: 3000, y: 2000, width: 200, height: 100 },
    ];
    expect(firstViewCorner(bounds, view, items)).toEqual({ x: 0, y: 0 });
  });

  it('moves to the item nearest the corner when the corner shows nothing', () => {
    const items = [
      { x: 0, y: 2600, width: 200, height: 100 }, // far down the left edge
      { x: 1500, y: 600, width: 200, height: 100 }, // just out of view: nearest in view sizes
      { x: 3000, y: 0, width: 200, height: 100 },
    ];
    expect(firstViewCorner(bounds, view, items)).toEqual({ x: 1460, y: 560 });
  });

  it('never goes above or left of the bounds', () => {
    const items = [{ x: 1010, y: 20, width: 200, height: 100 }];
    expect(firstViewCorner(bounds, view, items)).toEqual({ x: 970, y: 0 });
  });

  it('keeps the corner of an empty graph', () => {
    expect(firstViewCorner(bounds, view, [])).toEqual({ x: 0, y: 0 });
  });
});
