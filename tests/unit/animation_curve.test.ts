import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  CurveEvaluator, basisAt, basisSlopesAtKey, basisVector, segmentAt, type Interpolation,
} from '../../web/core/animation/cage_curve';

/** 1 to 8 strictly increasing times in [0, 10] with gaps of at least 0.01. */
const times = fc
  .array(fc.double({ min: 0.01, max: 3, noNaN: true }), { minLength: 1, maxLength: 8 })
  .chain((gaps) => fc.double({ min: 0, max: 1, noNaN: true }).map((start) => {
    const t: number[] = [];
    let x = start;
    for (const g of gaps) { t.push(x); x += g; }
    return t;
  }));
const interpolation = fc.constantFrom<Interpolation>('spline', 'linear');
const coordinate = fc.double({ min: -100, max: 100, noNaN: true });

/** Keys of `dim` numbers each, one per time. */
const keysFor = (count: number, dim: number) =>
  fc.array(fc.array(coordinate, { minLength: dim, maxLength: dim }).map((a) => Float64Array.from(a)), { minLength: count, maxLength: count });

const track = fc.tuple(times, interpolation).chain(([t, mode]) =>
  keysFor(t.length, 6).map((keys) => ({ t, mode, keys })));

function evaluate(t: number[], keys: Float64Array[], mode: Interpolation, at: number): Float64Array {
  const out = new Float64Array(keys[0].length);
  new CurveEvaluator().evaluate(t, keys, mode, at, out);
  return out;
}

/**
 * The glTF 2.0 specification's CUBICSPLINE formula (Appendix C), written out independently:
 * for keyframes k, k+1 with values v, in-tangents a, out-tangents b and td = t_{k+1} − t_k,
 *   p(t) = (2s³ − 3s² + 1) v_k + td (s³ − 2s² + s) b_k + (−2s³ + 3s²) v_{k+1} + td (s³ − s²) a_{k+1}.
 */
function gltfCubicSpline(input: number[], values: number[][], inT: number[][], outT: number[][], t: number): number[] {
  const n = input.length;
  if (t <= input[0]) return values[0];
  if (t >= input[n - 1]) return values[n - 1];
  let k = 0;
  while (input[k + 1] <= t) k++;
  const td = input[k + 1] - input[k];
  const s = (t - input[k]) / td;
  return values[k].map((_, j) =>
    (2 * s ** 3 - 3 * s ** 2 + 1) * values[k][j] + td * (s ** 3 - 2 * s ** 2 + s) * outT[k][j] +
    (-2 * s ** 3 + 3 * s ** 2) * values[k + 1][j] + td * (s ** 3 - s ** 2) * inT[k + 1][j]);
}

describe('the cage curve', () => {
  it('passes through every key exactly, bit for bit', () => {
    fc.assert(fc.property(track, ({ t, mode, keys }) => {
      t.forEach((tk, k) => expect(Array.from(evaluate(t, keys, mode, tk))).toEqual(Array.from(keys[k])));
    }), { numRuns: 300 });
  });

  it('is a partition of unity at every time, with basis functions of the times alone', () => {
    fc.assert(fc.property(times, interpolation, fc.double({ min: -1, max: 1, noNaN: true }), (t, mode, u) => {
      const at = t[0] - 0.5 + u * (t[t.length - 1] - t[0] + 1);
      const b = new Float64Array(t.length);
      basisVector(t, t.length, mode, at, b);
      expect(Math.abs(b.reduce((s, x) => s + x, 0) - 1)).toBeLessThan(1e-12);
      // The curve is linear in the keys with these coefficients.
      fc.assert(fc.property(keysFor(t.length, 3), (keys) => {
        const P = evaluate(t, keys, mode, at);
        for (let i = 0; i < 3; i++) {
          const expected = keys.reduce((s, key, j) => s + b[j] * key[i], 0);
          expect(Math.abs(P[i] - expected)).toBeLessThan(1e-9 * (1 + Math.abs(expected)) * 100);
        }
      }), { numRuns: 5 });
    }), { numRuns: 200 });
  });

  it('is C¹ at every key for the spline, with the slopes basisSlopesAtKey gives (0 at both ends)', () => {
    fc.assert(fc.property(times.filter((t) => t.length >= 2), fc.integer({ min: 0, max: 7 }), (t, kk) => {
      const k = kk % t.length;
      const K = t.length;
      const slopes = new Float64Array(K);
      basisSlopesAtKey(t, K, k, 'spline', slopes);
      const gapLeft = k > 0 ? t[k] - t[k - 1] : 1, gapRight = k < K - 1 ? t[k + 1] - t[k] : 1;
      const eps = 1e-6 * Math.min(gapLeft, gapRight);
      const bm = new Float64Array(K), b0 = new Float64Array(K), bp = new Float64Array(K);
      basisVector(t, K, 'spline', t[k] - eps, bm);
      basisVector(t, K, 'spline', t[k], b0);
      basisVector(t, K, 'spline', t[k] + eps, bp);
      const scale = 1 / Math.min(gapLeft, gapRight);
      for (let j = 0; j < K; j++) {
        const left = (b0[j] - bm[j]) / eps, right = (bp[j] - b0[j]) / eps;
        // One-sided differences are O(eps · b'') from the true slope.
        expect(Math.abs(left - slopes[j])).toBeLessThan(1e-4 * scale * scale + 1e-6);
        expect(Math.abs(right - slopes[j])).toBeLessThan(1e-4 * scale * scale + 1e-6);
      }
      if (k === 0 || k === K - 1) expect(slopes.every((x) => x === 0)).toBe(true);
    }), { numRuns: 300 });
  });

  it('equals the glTF CUBICSPLINE sampler with values δ_jk and tangents b_j\'(t_k): export needs no baking', () => {
    fc.assert(fc.property(times, fc.double({ min: 0, max: 1, noNaN: true }), (t, u) => {
      const K = t.length;
      const values = t.map((_, k) => t.map((__, j) => (j === k ? 1 : 0)));
      const tangents = t.map((_, k) => { const s = new Float64Array(K); basisSlopesAtKey(t, K, k, 'spline', s); return Array.from(s); });
      const at = t[0] + u * (t[K - 1] - t[0]);
      const gltf = gltfCubicSpline(t, values, tangents, tangents, at);
      const b = new Float64Array(K);
      basisVector(t, K, 'spline', at, b);
      for (let j = 0; j < K; j++) expect(Math.abs(gltf[j] - b[j])).toBeLessThan(1e-12);
    }), { numRuns: 300 });
  });

  it('linear option: the straight blend of the two neighbouring keys, exact at keys, C⁰', () => {
    fc.assert(fc.property(times.filter((t) => t.length >= 2), fc.double({ min: 0, max: 1, noNaN: true }), (t, u) => {
      const K = t.length;
      const at = t[0] + u * (t[K - 1] - t[0]);
      const k = segmentAt(t, K, at);
      fc.assert(fc.property(keysFor(K, 3), (keys) => {
        const P = evaluate(t, keys, 'linear', at);
        const j = Math.min(k, K - 2);
        const s = (at - t[j]) / (t[j + 1] - t[j]);
        for (let i = 0; i < 3; i++) {
          const expected = (1 - s) * keys[j][i] + s * keys[j + 1][i];
          expect(Math.abs(P[i] - expected)).toBeLessThan(1e-12 * (1 + Math.abs(keys[j][i]) + Math.abs(keys[j + 1][i])));
        }
      }), { numRuns: 5 });
    }), { numRuns: 200 });
  });

  it('holds the first key before it and the last after it', () => {
    fc.assert(fc.property(track, fc.double({ min: 0.001, max: 50, noNaN: true }), ({ t, mode, keys }, d) => {
      expect(Array.from(evaluate(t, keys, mode, t[0] - d))).toEqual(Array.from(keys[0]));
      expect(Array.from(evaluate(t, keys, mode, t[t.length - 1] + d))).toEqual(Array.from(keys[keys.length - 1]));
    }), { numRuns: 200 });
  });

  it('segmentAt agrees with a linear scan, and basisAt touches at most 4 (spline) or 2 (linear) keys', () => {
    fc.assert(fc.property(times, interpolation, fc.double({ min: -2, max: 40, noNaN: true }), (t, mode, at) => {
      let scan = -1;
      for (let k = 0; k < t.length; k++) if (t[k] <= at) scan = k;
      expect(segmentAt(t, t.length, at)).toBe(scan);
      const index = new Int32Array(4), value = new Float64Array(4);
      const n = basisAt(t, t.length, mode, at, index, value);
      expect(n).toBeGreaterThanOrEqual(1);
      expect(n).toBeLessThanOrEqual(mode === 'spline' ? 4 : 2);
      for (let i = 1; i < n; i++) expect(index[i]).toBe(index[i - 1] + 1);
    }), { numRuns: 300 });
  });

  it('with no keys leaves the output alone; with one key holds it', () => {
    const out = Float64Array.of(7, 8, 9);
    expect(new CurveEvaluator().evaluate([], [], 'spline', 1, out)).toBe(0);
    expect(Array.from(out)).toEqual([7, 8, 9]);
    expect(Array.from(evaluate([2], [Float64Array.of(1, 2, 3)], 'spline', -5))).toEqual([1, 2, 3]);
  });

  it('CurveEvaluator.scalar blends per-key numbers with the same basis', () => {
    const t = [0, 1, 3];
    const e = new CurveEvaluator();
    expect(e.scalar(t, [2, 2, 2], 3, 'spline', 1.7)).toBeCloseTo(2, 14);
    expect(e.scalar(t, [0, 1, 3], 3, 'linear', 2)).toBeCloseTo(2, 14);
  });
});
