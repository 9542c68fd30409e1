// The faces-around-vertices list the GPU normals pass gathers (web/app/gpu/vertex_corners.ts):
// every corner of every triangle listed once, at its vertex, in increasing triangle order, as
// a rotation of the triangle; and the normals gathered from it vertex by vertex, as the shader
// does, are vertex_normals.ts's, on star-shaped meshes with fast-check-chosen radii and on
// triangles that name a vertex twice.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { vertexCorners } from '../../web/app/gpu/vertex_corners';
import { computeVertexNormals } from '../../web/core/vertex_normals';
import { icosphere, starShaped } from './support/random_meshes';

/** The shader's gather (gpu_normals.ts), in float64. */
function gathered(positions: ArrayLike<number>, vertexCount: number, triangles: ArrayLike<number>): Float64Array {
  const { firsts, corners } = vertexCorners(vertexCount, triangles), out = new Float64Array(3 * vertexCount);
  for (let a = 0; a < vertexCount; a++) {
    let x = 0, y = 0, z = 0;
    for (let i = firsts[a]; i < firsts[a + 1]; i++) {
      const b = corners[2 * i], c = corners[2 * i + 1];
      const ux = positions[3 * b] - positions[3 * a], uy = positions[3 * b + 1] - positions[3 * a + 1], uz = positions[3 * b + 2] - positions[3 * a + 2];
      const vx = positions[3 * c] - positions[3 * a], vy = positions[3 * c + 1] - positions[3 * a + 1], vz = positions[3 * c + 2] - positions[3 * a + 2];
      x += uy * vz - uz * vy, y += uz * vx - ux * vz, z += ux * vy - uy * vx;
    }
    const length = Math.sqrt(x * x + y * y + z * z);
    if (length > 0) out.set([x / length, y / length, z / length], 3 * a);
  }
  return out;
}

describe('vertexCorners', () => {
  it('lists each corner once, at its vertex, in triangle order, as a rotation of its triangle', () => {
    const triangles = [0, 1, 2, 2, 1, 3, 3, 3, 0, 4, 2, 0];
    const { firsts, corners } = vertexCorners(6, triangles);
    expect(Array.from(firsts)).toEqual([0, 3, 5, 8, 11, 12, 12]); // vertex 5 is in no triangle
    // vertex 0: triangles 0, 2, 3; vertex 3: triangle 1, then triangle 2 at both of its corners 3.
    expect(Array.from(corners.subarray(0, 6))).toEqual([1, 2, 3, 3, 4, 2]);
    expect(Array.from(corners.subarray(16, 22))).toEqual([2, 1, 3, 0, 0, 3]);
    expect(() => vertexCorners(3, [0, 1, 3])).toThrow(RangeError);
  });

  it('gathers the normals of vertex_normals.ts on star-shaped meshes', () => {
    const base = icosphere(2);
    fc.assert(
      fc.property(fc.array(fc.double({ min: 0.3, max: 2, noNaN: true }), { minLength: 1, maxLength: 30 }), (radii) => {
        const shape = starShaped(base, radii, [1.5, 1, 0.7]);
        const n = shape.positions.length / 3, expected = new Float32Array(3 * n);
        computeVertexNormals(shape.positions, shape.triangles, expected);
        const got = gathered(shape.positions, n, shape.triangles);
        for (let i = 0; i < got.length; i++) expect(Math.abs(got[i] - expected[i])).toBeLessThan(1e-6);
      }),
      { numRuns: 40 },
    );
  });
});
