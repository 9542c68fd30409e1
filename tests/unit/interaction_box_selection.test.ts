import { describe, expect, it } from 'vitest';
import { normalizeRect, toggled, united, verticesInRect, verticesNear, type ScreenPoints } from '../../web/app/interaction/box_selection';

const points: ScreenPoints = {
  xy: new Float64Array([10, 10, 50, 50, 100, 20, 49, 51, 30, 30]),
  visible: new Uint8Array([1, 1, 1, 1, 0]),
};

describe('box selection', () => {
  it('selects the visible projections inside the rectangle, corners in any order', () => {
    expect(verticesInRect(points, { x0: 0, y0: 0, x1: 60, y1: 60 })).toEqual([0, 1, 3]);
    expect(verticesInRect(points, { x0: 60, y0: 60, x1: 0, y1: 0 })).toEqual([0, 1, 3]);
    expect(verticesInRect(points, { x0: 50, y0: 50, x1: 100, y1: 20 })).toEqual([1, 2]);
    expect(normalizeRect({ x0: 5, y0: 1, x1: 2, y1: 3 })).toEqual({ x0: 2, y0: 1, x1: 5, y1: 3 });
  });

  it('finds the projections within a radius, nearest first, skipping hidden ones', () => {
    expect(verticesNear(points, 50, 50, 3)).toEqual([1, 3]);
    expect(verticesNear(points, 49.2, 50.9, 3)).toEqual([3, 1]);
    expect(verticesNear(points, 30, 30, 5)).toEqual([]);
  });

  it('toggles and unites selections as sorted sets', () => {
    expect(toggled([1, 5], 3)).toEqual([1, 3, 5]);
    expect(toggled([1, 3, 5], 3)).toEqual([1, 5]);
    expect(united([4, 1], [1, 2, 9])).toEqual([1, 2, 4, 9]);
  });
});
