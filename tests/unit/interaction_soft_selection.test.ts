import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { FALLOFFS, blendByWeight, falloffWeight, softWeights } from '../../web/app/interaction/soft_selection';
import { applyAffine, identityAffine } from '../../web/app/interaction/modal_transform';

const coord = fc.integer({ min: -1000, max: 1000 }).map((i) => i / 97);
const cloud = fc.array(fc.tuple(coord, coord, coord), { minLength: 2, maxLength: 30 });
const falloff = fc.constantFrom(...FALLOFFS);

describe('falloffWeight', () => {
  it('is 1 at the selection, 0 at the radius (except constant), and never grows with distance', () => {
    for (const f of FALLOFFS) {
      expect(falloffWeight(f, 1)).toBe(1);
      expect(falloffWeight(f, 0)).toBe(f === 'constant' ? 1 : 0);
      for (let i = 0; i < 100; i++) expect(falloffWeight(f, i / 100)).toBeLessThanOrEqual(falloffWeight(f, (i + 1) / 100));
    }
    expect(falloffWeight('smooth', 0.5)).toBeCloseTo(0.5, 15);
    expect(falloffWeight('sharp', 0.5)).toBe(0.25);
    expect(falloffWeight('linear', 0.3)).toBe(0.3);
  });
});

describe('softWeights', () => {
  it('weights each vertex within r by f(1 − d/r), d its distance to the nearest selected vertex, and none beyond r', () => {
    fc.assert(
      fc.property(cloud, fc.double({ min: 0.01, max: 20, noNaN: true }), falloff, fc.nat(), (points, r, f, seed) => {
        const positions = new Float64Array(points.flat());
        const selection = [seed % points.length];
        const { indices, weights } = softWeights(positions, selection, r, f);
        expect(indices[0]).toBe(selection[0]);
        expect(weights[0]).toBe(1);
        const got = new Map<number, number>();
        indices.forEach((v, i) => got.set(v, weights[i]));
        expect(got.size).toBe(indices.length);
        const s = points[selection[0]];
        points.forEach((p, v) => {
          if (v === selection[0]) return;
          const d = Math.hypot(p[0] - s[0], p[1] - s[1], p[2] - s[2]);
          const expected = d <= r ? falloffWeight(f, 1 - d / r) : 0;
          expect(got.get(v) ?? 0).toBeCloseTo(expected, 12);
        });
      }),
      { numRuns: 300 },
    );
  });

  it('radius 0 is just the selection', () => {
    const { indices, weights } = softWeights(new Float64Array([0, 0, 0, 1, 0, 0, 2, 0, 0]), [1, 1], 0, 'linear');
    expect([...indices]).toEqual([1]);
    expect([...weights]).toEqual([1]);
  });
});

describe('blendByWeight', () => {
  it('a translation by t moves each vertex by w·t', () => {
    fc.assert(
      fc.property(cloud, fc.tuple(coord, coord, coord), fc.double({ min: 0.01, max: 20, noNaN: true }), falloff, (points, t, r, f) => {
        const source = new Float64Array(points.flat());
        const { indices, weights } = softWeights(source, [0], r, f);
        const affine = identityAffine();
        affine.t.set(t);
        const out = new Float64Array(3 * indices.length);
        applyAffine(source, indices, [0, 0, 0], affine, out);
        blendByWeight(source, indices, weights, out);
        indices.forEach((v, i) => {
          for (let k = 0; k < 3; k++) expect(out[3 * i + k] - source[3 * v + k]).toBeCloseTo(weights[i] * t[k], 9);
        });
      }),
    );
  });
});
