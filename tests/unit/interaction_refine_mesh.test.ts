import { describe, expect, it } from 'vitest';
import { refine, refinedVertexCount, toObj } from '../../bench/support/refine_mesh';

// A closed tetrahedron, outward.
const P = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
const T = [0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2];

describe('refine (benchmark meshes)', () => {
  it('splits each triangle into k² and keeps the mesh closed, with shared edge vertices', () => {
    for (const k of [1, 2, 5]) {
      const r = refine(P, T, k);
      expect(r.triangles.length / 3).toBe(4 * k * k);
      expect(r.positions.length / 3).toBe(refinedVertexCount(4, 4, k));
      // Closed and consistently oriented: every directed edge appears once, its reverse once.
      const directed = new Set<string>();
      for (let t = 0; t < r.triangles.length; t += 3)
        for (let e = 0; e < 3; e++) directed.add(r.triangles[t + e] + '>' + r.triangles[t + ((e + 1) % 3)]);
      expect(directed.size).toBe(r.triangles.length);
      for (const d of directed) {
        const [a, b] = d.split('>');
        expect(directed.has(b + '>' + a)).toBe(true);
      }
      // New vertices lie on the original faces (here: inside the unit simplex's surface).
      for (let v = 0; v < r.positions.length / 3; v++) {
        const [x, y, z] = r.positions.slice(3 * v, 3 * v + 3);
        const onFace = Math.abs(x) < 1e-12 || Math.abs(y) < 1e-12 || Math.abs(z) < 1e-12 || Math.abs(x + y + z - 1) < 1e-12;
        expect(onFace).toBe(true);
      }
    }
  });

  it('writes a 1-based OBJ', () => {
    expect(toObj({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], triangles: [0, 1, 2] })).toBe('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
  });
});
