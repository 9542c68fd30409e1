import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { EditSpread } from '../../web/app/interaction/edit_spread';
import { mirrorPairs } from '../../web/app/interaction/mirror';
import { falloffWeight } from '../../web/app/interaction/soft_selection';
import { PoseTools, pivotPoint, radiusAfterWheel } from '../../web/app/interaction/pose_tools';

const coord = fc.integer({ min: 1, max: 1000 }).map((i) => i / 97);

/** Points mirrored across x = 0: point 2i has x > 0, point 2i + 1 is its reflection. */
const mirroredCloud = fc.array(fc.tuple(coord, coord, coord), { minLength: 2, maxLength: 12 }).map((half) => half.flatMap(([x, y, z]) => [[x, y, z], [-x, y, z]]));

describe('EditSpread', () => {
  it('a move of one vertex: soft neighbours by w·t, every partner by the mirrored displacement, nothing else', () => {
    fc.assert(
      fc.property(mirroredCloud, fc.double({ min: 0.05, max: 5, noNaN: true }), fc.tuple(coord, coord, coord), (pts, r, t) => {
        fc.pre(new Set(pts.map((p) => p.join())).size === pts.length);
        const source = new Float64Array(pts.flat());
        const pairs = mirrorPairs(source, 0, [0, 0, 0], 1e-9);
        const spread = new EditSpread(source, [0], { radius: r, falloff: 'linear', pairs });
        spread.transformed.forEach((v, i) => { for (let k = 0; k < 3; k++) spread.out[3 * i + k] = source[3 * v + k] + t[k]; });
        const out = spread.finish(source);
        const moved = new Map<number, number[]>();
        spread.indices.forEach((v, i) => moved.set(v, [0, 1, 2].map((k) => out[3 * i + k] - source[3 * v + k])));
        expect(moved.size).toBe(spread.indices.length);
        // Reference: weights on the positive side; their partners mirrored.
        for (let v = 0; v < pts.length; v++) {
          const d = Math.hypot(...[0, 1, 2].map((k) => source[3 * v + k] - source[k]));
          const w = d <= r ? falloffWeight('linear', 1 - d / r) : 0;
          const own = moved.get(v);
          const partner = v ^ 1;
          const dPartner = Math.hypot(...[0, 1, 2].map((k) => source[3 * partner + k] - source[k]));
          const wPartner = dPartner <= r ? falloffWeight('linear', 1 - dPartner / r) : 0;
          if (w > 0) for (let k = 0; k < 3; k++) expect(own![k]).toBeCloseTo(w * t[k], 9);
          else if (wPartner > 0) {
            expect(own![0]).toBeCloseTo(-wPartner * t[0], 9);
            expect(own![1]).toBeCloseTo(wPartner * t[1], 9);
          } else expect(own).toBeUndefined();
        }
        expect(spread.selectedCount).toBe(1);
      }),
    );
  });
});

describe('pivotPoint', () => {
  const display = [0, 0, 0, 2, 0, 0, 0, 4, 0, 9, 9, 9];
  it('is the selection centre, the joint or the active vertex; the centre when the chosen one is unset', () => {
    expect(pivotPoint('centre', display, [0, 1, 2], 3, 3)).toEqual([2 / 3, 4 / 3, 0]);
    expect(pivotPoint('joint', display, [0, 1, 2], 3, null)).toEqual([9, 9, 9]);
    expect(pivotPoint('joint', display, [0, 1], null, 2)).toEqual([1, 0, 0]);
    expect(pivotPoint('active', display, [0, 1], 3, 1)).toEqual([2, 0, 0]);
  });
});

describe('radiusAfterWheel and the mirror summary', () => {
  it('grows and shrinks by the same factor and never reaches 0', () => {
    expect(radiusAfterWheel(radiusAfterWheel(0.5, 1, 0.01), -1, 0.01)).toBeCloseTo(0.5, 12);
    expect(radiusAfterWheel(0, 1, 0.01)).toBeGreaterThan(0.01);
    let r = 1;
    for (let i = 0; i < 200; i++) r = radiusAfterWheel(r, -1, 0.01);
    expect(r).toBe(0.01);
  });

  it('counts paired and unpaired vertices', () => {
    const tools = new PoseTools();
    // A square (two triangles) with x from −1 to 1, and one extra vertex with no mirror image.
    const rest = new Float64Array([-1, 0, 0, 1, 0, 0, 1, 1, 0, -1, 1, 0, 0.5, 3, 0]);
    const scene = { rest, triangles: [0, 1, 2, 0, 2, 3, 2, 4, 3], meshCentre: [0, 0, 0] as const };
    expect(tools.mirrorSummary(scene)).toBe('Mirror off.');
    tools.settings.mirror = 'x';
    expect(tools.mirrorSummary(scene)).toBe('Mirror X: 4 of 5 cage vertices paired, 1 unpaired.');
  });
});
