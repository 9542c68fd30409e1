import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { growGroup, nearestVertex, vertexAdjacency, type Vec3 } from '../../web/app/interaction/joint_group_selection';

// A unit cube, 8 vertices, 12 triangles.
const cube = new Float64Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]);
const cubeFaces = new Int32Array([
  0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7,
]);

function neighbours(adj: ReturnType<typeof vertexAdjacency>, v: number): number[] {
  return Array.from(adj.neighbours.subarray(adj.offsets[v], adj.offsets[v + 1]));
}

/** A strip of quads (two triangles each) along a polyline, as a cheap "limb" mesh. */
function strip(path: [number, number][]): { positions: Float64Array; triangles: Int32Array } {
  const positions: number[] = [];
  for (const [x, y] of path) positions.push(x, y, 0, x, y, 0.1);
  const triangles: number[] = [];
  for (let i = 0; i + 1 < path.length; i++) {
    const a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    triangles.push(a, c, b, b, c, d);
  }
  return { positions: new Float64Array(positions), triangles: new Int32Array(triangles) };
}

/** Reference: flood fill by repeated relaxation over the triangle list (no adjacency structure). */
function referenceGroup(positions: Float64Array, triangles: Int32Array, joint: number, c: Vec3): number[] {
  const n = positions.length / 3;
  const d = (v: number) => Math.hypot(positions[3 * v] - c[0], positions[3 * v + 1] - c[1], positions[3 * v + 2] - c[2]);
  const dMax = Math.hypot(positions[3 * joint] - c[0], positions[3 * joint + 1] - c[1], positions[3 * joint + 2] - c[2]);
  let start = 0;
  for (let v = 1; v < n; v++) if (d(v) < d(start)) start = v;
  const ok = (v: number) => v !== joint && d(v) < dMax;
  if (!ok(start)) return [];
  const inGroup = new Set([start]);
  for (let changed = true; changed; ) {
    changed = false;
    for (let t = 0; t < triangles.length; t += 3) {
      for (let k = 0; k < 3; k++) {
        const a = triangles[t + k], b = triangles[t + ((k + 1) % 3)];
        for (const [p, q] of [[a, b], [b, a]]) {
          if (inGroup.has(p) && !inGroup.has(q) && ok(q)) {
            inGroup.add(q);
            changed = true;
          }
        }
      }
    }
  }
  return [...inGroup].sort((x, y) => x - y);
}

describe('vertexAdjacency', () => {
  it('lists each cube edge once per endpoint, sorted', () => {
    const adj = vertexAdjacency(cubeFaces, 8);
    expect(adj.offsets[8]).toBe(2 * 18); // 12 cube edges + 6 face diagonals
    expect(neighbours(adj, 0)).toEqual([1, 2, 3, 4, 5]);
    for (let v = 0; v < 8; v++) for (const u of neighbours(adj, v)) expect(neighbours(adj, u)).toContain(v);
  });
});

describe('nearestVertex', () => {
  it('finds the closest vertex and the lowest index on ties', () => {
    expect(nearestVertex(cube, [0.9, 0.1, 0.95])).toBe(5);
    expect(nearestVertex(cube, [0.5, 0, 0])).toBe(0);
    expect(nearestVertex(new Float64Array(), [0, 0, 0])).toBe(-1);
  });
});

describe('growGroup', () => {
  it('grows over edges within d_max and never takes the joint', () => {
    // A straight limb along x: joint at x = 0, click at x = 3 → d_max = 3: vertices with |x − 3| < 3 (and z offset).
    const { positions, triangles } = strip([[0, 0], [1, 0], [2, 0], [3, 0], [4, 0], [5, 0]]);
    const adj = vertexAdjacency(triangles, positions.length / 3);
    const r = growGroup(positions, adj, 0, [3, 0, 0]);
    expect(r.start).toBe(6);
    expect(r.dMax).toBeCloseTo(3, 12);
    // Vertex 1 (x = 0, z = 0.1) is at distance sqrt(9.01) > 3; x = 1..5 are inside.
    expect(r.vertices).toEqual([2, 3, 4, 5, 6, 7, 8, 9, 10, 11]);
    expect(r.vertices).not.toContain(0);
  });

  it('does not jump to a nearby limb that is not connected through the ball', () => {
    // A U shape; path point i gives vertices 2i (z = 0) and 2i + 1 (z = 0.1).
    const u = strip([[0, 4], [0, 3], [0, 2], [0, 1], [0, 0], [1, 0], [2, 0], [3, 0], [3, 1], [3, 2], [3, 3], [3, 4]]);
    const adj = vertexAdjacency(u.triangles, u.positions.length / 3);
    const joint = 2 * 2; // (0, 2, 0)
    const click: Vec3 = [1.4, 4, 0]; // d_max = |(1.4, 2)| ≈ 2.441
    const r = growGroup(u.positions, adj, joint, click);
    expect(r.start).toBe(0);
    // The top of the right arm, (3, 4) and (3, 3), is inside the ball but connected to the left
    // arm only through the bottom of the U, which is outside it.
    for (const v of [20, 21, 22, 23]) expect(Math.hypot(u.positions[3 * v] - 1.4, u.positions[3 * v + 1] - 4, u.positions[3 * v + 2])).toBeLessThan(r.dMax);
    expect(r.vertices).toEqual([0, 1, 2, 3]);
    expect(r.vertices).toEqual(referenceGroup(u.positions, u.triangles, joint, click));
  });

  it('is empty when the click is at the joint (d_max = 0)', () => {
    const adj = vertexAdjacency(cubeFaces, 8);
    expect(growGroup(cube, adj, 6, [1, 1, 1]).vertices).toEqual([]);
  });

  it('matches an independent flood fill on random cages and clicks', () => {
    const adj = vertexAdjacency(cubeFaces, 8);
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 24, maxLength: 24 }),
        fc.integer({ min: 0, max: 7 }),
        fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true })),
        (coords, joint, click) => {
          const positions = new Float64Array(coords);
          const got = growGroup(positions, adj, joint, click).vertices;
          expect(got).toEqual(referenceGroup(positions, cubeFaces, joint, click));
        },
      ),
      { numRuns: 300 },
    );
  });

  it('on a subdivided sphere-like cage, selects exactly the connected cap around the click', () => {
    // Latitude/longitude sphere: joint on the equator, click at the north pole.
    const rings = 8, segments = 12;
    const positions: number[] = [0, 0, 1];
    for (let i = 1; i < rings; i++) {
      const phi = (Math.PI * i) / rings;
      for (let j = 0; j < segments; j++) {
        const th = (2 * Math.PI * j) / segments;
        positions.push(Math.sin(phi) * Math.cos(th), Math.sin(phi) * Math.sin(th), Math.cos(phi));
      }
    }
    positions.push(0, 0, -1);
    const tri: number[] = [];
    const ring = (i: number, j: number) => 1 + (i - 1) * segments + (j % segments);
    for (let j = 0; j < segments; j++) tri.push(0, ring(1, j), ring(1, j + 1));
    for (let i = 1; i + 1 < rings; i++)
      for (let j = 0; j < segments; j++) tri.push(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    const south = positions.length / 3 - 1;
    for (let j = 0; j < segments; j++) tri.push(south, ring(rings - 1, j + 1), ring(rings - 1, j));
    const P = new Float64Array(positions), T = new Int32Array(tri);
    const adj = vertexAdjacency(T, P.length / 3);
    const joint = ring(4, 0); // on the equator
    const r = growGroup(P, adj, joint, [0, 0, 1]);
    // d_max = sqrt(2): everything strictly above the equator.
    const expected: number[] = [];
    for (let v = 0; v < P.length / 3; v++) if (P[3 * v + 2] > 1e-9) expected.push(v);
    expect(r.vertices).toEqual(expected);
  });
});
