// Closed test shapes for the property tests (property_mvc, property_cage): boxes, icospheres,
// and star-shaped meshes made from an icosphere by moving each vertex along its ray. Moving
// vertices radially keeps every triangle inside the cone of its three rays, so the mesh stays
// closed, outward and free of self-intersections, and every point s·q (q on the surface,
// 0 ≤ s < 1) is inside.

export type V3 = [number, number, number];

export interface Shape {
  positions: Float64Array;
  triangles: Int32Array;
}

/** The cube [-1, 1]³, 8 vertices, 12 outward triangles (two per side, so coplanar pairs). */
export function unitBox(): Shape {
  const positions = new Float64Array([-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1]);
  const triangles = new Int32Array([
    0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7,
  ]);
  return { positions, triangles };
}

/** Unit icosphere: 12, 42, 162 or 642 vertices for 0..3 subdivisions, outward triangles. */
export function icosphere(subdivisions: number): Shape {
  const t = (1 + Math.sqrt(5)) / 2;
  const points: V3[] = [
    [-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
    [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1],
  ].map((p) => normalize(p as V3));
  let faces: V3[] = [
    [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
    [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
  ];
  for (let s = 0; s < subdivisions; s++) {
    const midpoints = new Map<number, number>();
    const mid = (a: number, b: number) => {
      const key = Math.min(a, b) * 100000 + Math.max(a, b);
      let m = midpoints.get(key);
      if (m === undefined) {
        m = points.length;
        points.push(normalize([(points[a][0] + points[b][0]) / 2, (points[a][1] + points[b][1]) / 2, (points[a][2] + points[b][2]) / 2]));
        midpoints.set(key, m);
      }
      return m;
    };
    faces = faces.flatMap(([a, b, c]) => {
      const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      return [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]] as V3[];
    });
  }
  return { positions: new Float64Array(points.flat()), triangles: new Int32Array(faces.flat()) };
}

/**
 * A star-shaped closed mesh: vertex v of `base` (on the unit sphere) moved to radius
 * radii[v % radii.length] along its ray, then scaled per axis (a linear map keeps it star-shaped).
 */
export function starShaped(base: Shape, radii: readonly number[], axes: V3 = [1, 1, 1]): Shape {
  const positions = base.positions.slice();
  for (let v = 0; v < positions.length / 3; v++) {
    const r = radii.length ? radii[v % radii.length] : 1;
    for (let k = 0; k < 3; k++) positions[3 * v + k] *= r * axes[k];
  }
  return { positions, triangles: base.triangles.slice() };
}

/** Positions times `scale` plus `offset`. */
export function transformed(positions: Float64Array, scale: number, offset: V3): Float64Array {
  const out = new Float64Array(positions.length);
  for (let i = 0; i < positions.length; i++) out[i] = positions[i] * scale + offset[i % 3];
  return out;
}

export function at(positions: ArrayLike<number>, v: number): V3 {
  return [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]];
}

/** Bounding-box diagonal. */
export function diagonal(positions: ArrayLike<number>): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], positions[i]);
    hi[i % 3] = Math.max(hi[i % 3], positions[i]);
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

export function normalize(p: V3): V3 {
  const n = Math.hypot(p[0], p[1], p[2]);
  return [p[0] / n, p[1] / n, p[2] / n];
}

/** Appends a copy of `shape` moved by `offset` (a second, disconnected part). */
export function withPart(shape: Shape, part: Shape, offset: V3): Shape {
  const base = shape.positions.length / 3;
  const positions = new Float64Array(shape.positions.length + part.positions.length);
  positions.set(shape.positions);
  positions.set(transformed(part.positions, 1, offset), shape.positions.length);
  const triangles = new Int32Array(shape.triangles.length + part.triangles.length);
  triangles.set(shape.triangles);
  triangles.set(part.triangles.map((i) => i + base), shape.triangles.length);
  return { positions, triangles };
}
