import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { intersectRayPlane, translateVertices, viewPlaneOffset } from '../../web/app/interaction/vertex_drag';
import type { Vec3 } from '../../web/app/interaction/joint_group_selection';

// Spread-out values (fc.double favours tiny ones, which would make most rays degenerate).
const coord = fc.integer({ min: -1000, max: 1000 }).map((i) => i / 97);
const vec = fc.tuple(coord, coord, coord);

describe('intersectRayPlane', () => {
  it('hits the plane in front of the origin, never behind it or along it', () => {
    expect(intersectRayPlane([0, 0, 5], [0, 0, -1], [1, 2, 1], [0, 0, 1])).toEqual([0, 0, 1]);
    expect(intersectRayPlane([0, 0, 5], [0, 0, 1], [0, 0, 1], [0, 0, 1])).toBeNull();
    expect(intersectRayPlane([0, 0, 5], [1, 0, 0], [0, 0, 1], [0, 0, 1])).toBeNull();
  });

  it('returns a point on the plane and on the ray', () => {
    fc.assert(
      fc.property(vec, vec, vec, vec, (o, d, p, n) => {
        fc.pre(Math.hypot(...n) > 0.1 && Math.hypot(...d) > 0.1);
        const hit = intersectRayPlane(o, d, p, n);
        fc.pre(hit !== null);
        const h = hit as Vec3;
        const onPlane = (h[0] - p[0]) * n[0] + (h[1] - p[1]) * n[1] + (h[2] - p[2]) * n[2];
        const scale = 1 + Math.hypot(...h) + Math.hypot(...p);
        expect(Math.abs(onPlane) / Math.hypot(...n)).toBeLessThan(1e-9 * scale);
        // h − o is parallel to d and points the same way.
        const r: Vec3 = [h[0] - o[0], h[1] - o[1], h[2] - o[2]];
        const c = [r[1] * d[2] - r[2] * d[1], r[2] * d[0] - r[0] * d[2], r[0] * d[1] - r[1] * d[0]];
        expect(Math.hypot(...c)).toBeLessThan(1e-9 * scale * Math.hypot(...d) * 10);
        expect(r[0] * d[0] + r[1] * d[1] + r[2] * d[2]).toBeGreaterThanOrEqual(-1e-9 * scale);
      }),
      { numRuns: 300 },
    );
  });
});

describe('viewPlaneOffset and translateVertices', () => {
  it('moves the grabbed vertex onto the pointer ray within its view plane, the others by the same offset', () => {
    const n: Vec3 = [0, 0, -1];
    const grab: Vec3 = [1, 1, -4];
    // A ray from the eye at the origin through (2, 0, -4).
    const offset = viewPlaneOffset(grab, n, [0, 0, 0], [2, 0, -4]);
    expect(offset).toEqual([1, -1, 0]);
    const source = new Float64Array([9, 9, 9, 1, 1, -4, 0, 0, 0]);
    const out = new Float64Array(6);
    translateVertices(source, [1, 2], offset, out);
    expect(Array.from(out)).toEqual([2, 0, -4, 1, -1, 0]);
  });

  it('gives no offset when the pointer ray misses the plane', () => {
    expect(viewPlaneOffset([0, 0, -4], [0, 0, -1], [0, 0, 0], [0, 0, 1])).toEqual([0, 0, 0]);
  });
});
