import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { applyMirror, meanEdgeLength, mirrorPairs, mirrorSpread } from '../../web/app/interaction/mirror';

const coord = fc.integer({ min: -1000, max: 1000 }).map((i) => i / 97);
const vec = fc.tuple(coord, coord, coord);

/** A cloud symmetric across x_axis = c: each point with its mirror image, plus points on the plane. */
function symmetric(half: [number, number, number][], onPlane: [number, number, number][], axis: 0 | 1 | 2, c: number): number[][] {
  const out: number[][] = [];
  for (const p of half) {
    if (Math.abs(p[axis] - c) < 0.5) continue;
    const q = [...p];
    q[axis] = 2 * c - p[axis];
    out.push([...p], q);
  }
  for (const p of onPlane) {
    const q = [...p];
    q[axis] = c;
    out.push(q);
  }
  return out;
}

describe('mirrorPairs', () => {
  it('pairs each point with its exact reflection, mutually; points on the plane with themselves', () => {
    fc.assert(
      fc.property(fc.array(vec, { maxLength: 12 }), fc.array(vec, { maxLength: 3 }), fc.constantFrom<0 | 1 | 2>(0, 1, 2), coord, (half, plane, axis, c) => {
        const pts = symmetric(half, plane, axis, c);
        // Distinct points only (a duplicate would have two equally near partners).
        const keys = new Set(pts.map((p) => p.join()));
        fc.pre(keys.size === pts.length && pts.length > 0);
        const centre: [number, number, number] = [0, 0, 0];
        centre[axis] = c;
        const pairs = mirrorPairs(new Float64Array(pts.flat()), axis, centre, 1e-6);
        expect(pairs.unpaired).toBe(0);
        pts.forEach((p, v) => {
          const m = pairs.partner[v];
          expect(pairs.partner[m]).toBe(v);
          const r = [...p];
          r[axis] = 2 * c - p[axis];
          for (let k = 0; k < 3; k++) expect(pts[m][k]).toBeCloseTo(r[k], 9);
        });
      }),
      { numRuns: 300 },
    );
  });

  it('pairs a vertex exactly when its reflection is within the tolerance of another vertex (brute force reference)', () => {
    fc.assert(
      fc.property(fc.array(vec, { minLength: 1, maxLength: 25 }), fc.double({ min: 0.01, max: 5, noNaN: true }), (pts, tol) => {
        const positions = new Float64Array(pts.flat());
        const pairs = mirrorPairs(positions, 0, [0.3, 0, 0], tol);
        let unpaired = 0;
        pts.forEach((p, v) => {
          const d = pts.map((q) => Math.hypot(q[0] - (0.6 - p[0]), q[1] - p[1], q[2] - p[2]));
          const best = Math.min(...d);
          if (best <= tol) expect(d[pairs.partner[v]]).toBe(best);
          else expect(pairs.partner[v]).toBe(-1), unpaired++;
        });
        expect(pairs.unpaired).toBe(unpaired);
      }),
    );
  });
});

describe('mirror spread', () => {
  it('moves each partner outside the edit by the reflected displacement and keeps on-plane vertices on the plane', () => {
    fc.assert(
      fc.property(fc.array(vec, { minLength: 1, maxLength: 10 }), fc.array(vec, { minLength: 1, maxLength: 2 }), fc.array(vec, { minLength: 20, maxLength: 20 }), fc.nat(), (half, plane, moves, pick) => {
        const pts = symmetric(half, plane, 2, 0.5);
        fc.pre(new Set(pts.map((p) => p.join())).size === pts.length);
        const source = new Float64Array(pts.flat());
        const pairs = mirrorPairs(source, 2, [0, 0, 0.5], 1e-6);
        // Edit a few vertices (every third one, starting from pick).
        const edited = pts.map((_, v) => v).filter((v) => (v + pick) % 3 === 0);
        fc.pre(edited.length > 0);
        const spread = mirrorSpread(edited, pairs);
        const out = new Float64Array(3 * spread.indices.length);
        edited.forEach((v, i) => { for (let k = 0; k < 3; k++) out[3 * i + k] = source[3 * v + k] + moves[i][k]; });
        applyMirror(source, spread, 2, out);
        const slot = new Map<number, number>();
        spread.indices.forEach((v, i) => slot.set(v, i));
        expect(slot.size).toBe(spread.indices.length);
        edited.forEach((v, i) => {
          const m = pairs.partner[v];
          const d = [0, 1, 2].map((k) => out[3 * i + k] - source[3 * v + k]);
          if (m === v) {
            expect(out[3 * i + 2]).toBe(source[3 * v + 2]);
            expect(d[0]).toBeCloseTo(moves[i][0], 9);
          } else if (!edited.includes(m)) {
            const j = slot.get(m)!;
            const e = [0, 1, 2].map((k) => out[3 * j + k] - source[3 * m + k]);
            expect(e[0]).toBeCloseTo(d[0], 9);
            expect(e[1]).toBeCloseTo(d[1], 9);
            expect(e[2]).toBeCloseTo(-d[2], 9);
          } else {
            for (let k = 0; k < 3; k++) expect(d[k]).toBeCloseTo(moves[i][k], 9);
          }
        });
      }),
      { numRuns: 300 },
    );
  });

  it('without pairs the spread is the edit itself', () => {
    const s = mirrorSpread([4, 2], null);
    expect([...s.indices]).toEqual([4, 2]);
    expect(s.from.length).toBe(0);
  });
});

describe('meanEdgeLength', () => {
  it('counts each edge once', () => {
    // Two triangles sharing the edge 0–1 of a unit square: 4 sides of 1 and a diagonal of √2.
    expect(meanEdgeLength(new Float64Array([0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0]), [0, 2, 1, 0, 1, 3])).toBeCloseTo((4 + Math.SQRT2) / 5, 12);
  });
});
