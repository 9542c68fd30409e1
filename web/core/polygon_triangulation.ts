// Triangulation of one mesh face (a polygon given by vertex indices into a position array).
//
// - Triangles are copied.
// - A convex polygon (every corner turns the same way in its plane and the boundary winds once)
//   becomes a fan from its first corner: (c0,c1,c2), (c0,c2,c3), ...
// - Any other polygon is ear-clipped in its best-fit plane: the plane's normal is the Newell
//   normal (the area vector of the polygon), and the polygon is projected along the normal's
//   largest component, which is an affine map of that plane (it keeps convexity and containment).
//   An ear is a strictly convex corner whose triangle holds no other corner; only non-convex
//   corners are tested (a convex corner inside the triangle implies a reflex one), and corners
//   that coincide with the triangle's own vertices are ignored so that polygons with holes joined
//   by a bridge edge (a "keyhole", corners repeated twice, as LightWave writes) triangulate too.
// - Degenerate input (zero area, self-intersections, no ear left) never fails: the polygon is
//   then fanned, or the most convex corner is clipped, so every n-gon yields exactly n-2
//   triangles, all with the polygon's orientation where the polygon allows it.

/**
 * Triangulates the face corners[start .. start+count) into out[outOffset ..], 3 indices per triangle.
 * @param[in] P        #V by 3 vertex positions
 * @param[in] corners  vertex indices of the faces (0-based)
 * @param[in] start    first corner of this face
 * @param[in] count    number of corners (>= 3)
 * @param[out] out     receives count-2 triangles at outOffset
 * @returns the number of triangles written (count-2)
 */
export function triangulatePolygon(
  P: ArrayLike<number>,
  corners: ArrayLike<number>,
  start: number,
  count: number,
  out: Int32Array,
  outOffset: number,
): number {
  if (count === 3) {
    out[outOffset] = corners[start];
    out[outOffset + 1] = corners[start + 1];
    out[outOffset + 2] = corners[start + 2];
    return 1;
  }
  // Newell normal: twice the vector area of the polygon.
  let nx = 0, ny = 0, nz = 0;
  for (let k = 0; k < count; k++) {
    const a = 3 * corners[start + k];
    const b = 3 * corners[start + (k + 1 === count ? 0 : k + 1)];
    nx += (P[a + 1] - P[b + 1]) * (P[a + 2] + P[b + 2]);
    ny += (P[a + 2] - P[b + 2]) * (P[a] + P[b]);
    nz += (P[a] - P[b]) * (P[a + 1] + P[b + 1]);
  }
  const ax = Math.abs(nx), ay = Math.abs(ny), az = Math.abs(nz);
  if (!(ax + ay + az > 0)) return fan(corners, start, count, out, outOffset);
  // Drop the dominant axis k; axes (k+1, k+2) keep the orientation when N_k > 0.
  const k = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  const sign = (k === 0 ? nx : k === 1 ? ny : nz) > 0 ? 1 : -1;
  const u = (k + 1) % 3, v = (k + 2) % 3;
  const xs = new Float64Array(count), ys = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    const c = 3 * corners[start + i];
    xs[i] = P[c + u];
    ys[i] = sign * P[c + v]; // mirrored when needed so the polygon runs counter-clockwise
  }
  if (isConvex(xs, ys)) return fan(corners, start, count, out, outOffset);
  return clipEars(xs, ys, corners, start, count, out, outOffset);
}

function fan(corners: ArrayLike<number>, start: number, count: number, out: Int32Array, o: number): number {
  const c0 = corners[start];
  for (let i = 1; i + 1 < count; i++, o += 3) {
    out[o] = c0;
    out[o + 1] = corners[start + i];
    out[o + 2] = corners[start + i + 1];
  }
  return count - 2;
}

/** Twice the signed area of triangle (a, b, c) in the projected plane. */
function cross(xs: Float64Array, ys: Float64Array, a: number, b: number, c: number): number {
  return (xs[b] - xs[a]) * (ys[c] - ys[a]) - (ys[b] - ys[a]) * (xs[c] - xs[a]);
}

/** Every corner a strict left turn and the boundary winding once (total turning 2*pi). */
function isConvex(xs: Float64Array, ys: Float64Array): boolean {
  const n = xs.length;
  for (let i = 0; i < n; i++) {
    if (!(cross(xs, ys, i === 0 ? n - 1 : i - 1, i, i + 1 === n ? 0 : i + 1) > 0)) return false;
  }
  if (n === 4) return true; // four left turns cannot wind twice
  let turning = 0;
  for (let i = 0; i < n; i++) {
    const a = i === 0 ? n - 1 : i - 1, c = i + 1 === n ? 0 : i + 1;
    const ex = xs[i] - xs[a], ey = ys[i] - ys[a], fx = xs[c] - xs[i], fy = ys[c] - ys[i];
    turning += Math.atan2(ex * fy - ey * fx, ex * fx + ey * fy);
  }
  return turning < 3 * Math.PI; // 2*pi for a simple convex polygon, >= 4*pi for a star
}

function clipEars(
  xs: Float64Array, ys: Float64Array,
  corners: ArrayLike<number>, start: number, count: number,
  out: Int32Array, o: number,
): number {
  const prev = new Int32Array(count), next = new Int32Array(count);
  for (let i = 0; i < count; i++) {
    prev[i] = i === 0 ? count - 1 : i - 1;
    next[i] = i + 1 === count ? 0 : i + 1;
  }
  const emit = (a: number, b: number, c: number): void => {
    out[o] = corners[start + a];
    out[o + 1] = corners[start + b];
    out[o + 2] = corners[start + c];
    o += 3;
    next[a] = c;
    prev[c] = a;
  };
  let remaining = count;
  let i = 0;
  let misses = 0;
  while (remaining > 3) {
    const a = prev[i], c = next[i];
    if (isEar(xs, ys, prev, next, a, i, c)) {
      emit(a, i, c);
      remaining--;
      i = c;
      misses = 0;
    } else if (++misses >= remaining) {
      // A full pass without an ear: degenerate or self-intersecting input. Clip the most convex corner.
      let best = i, bestCross = -Infinity;
      let j = i;
      for (let s = 0; s < remaining; s++, j = next[j]) {
        const cr = cross(xs, ys, prev[j], j, next[j]);
        if (cr > bestCross) { bestCross = cr; best = j; }
      }
      const nextI = next[best];
      emit(prev[best], best, next[best]);
      remaining--;
      i = nextI;
      misses = 0;
    } else {
      i = c;
    }
  }
  emit(prev[i], i, next[i]);
  return count - 2;
}

function isEar(
  xs: Float64Array, ys: Float64Array, prev: Int32Array, next: Int32Array,
  a: number, b: number, c: number,
): boolean {
  if (!(cross(xs, ys, a, b, c) > 0)) return false;
  const ax = xs[a], ay = ys[a], bx = xs[b], by = ys[b], cx = xs[c], cy = ys[c];
  for (let p = next[c]; p !== a; p = next[p]) {
    const px = xs[p], py = ys[p];
    if ((px === ax && py === ay) || (px === bx && py === by) || (px === cx && py === cy)) continue;
    if (cross(xs, ys, prev[p], p, next[p]) > 0) continue; // convex corners cannot be the first blocker
    // Inside or on the boundary of the counter-clockwise triangle (a, b, c).
    if (
      (bx - ax) * (py - ay) - (by - ay) * (px - ax) >= 0 &&
      (cx - bx) * (py - by) - (cy - by) * (px - bx) >= 0 &&
      (ax - cx) * (py - cy) - (ay - cy) * (px - cx) >= 0
    ) return false;
  }
  return true;
}

/**
 * The vertex a polygon visits more than twice, or -1. Twice is allowed: a keyhole polygon (a
 * polygon with a hole joined by a bridge edge) repeats the bridge's ends once.
 * @param[in] corners  vertex indices
 * @param[in] start    first corner of the face
 * @param[in] count    number of corners
 */
export function overusedVertex(corners: ArrayLike<number>, start: number, count: number): number {
  if (count < 4) return -1; // degenerate triangles are kept as they are
  if (count <= 16) {
    for (let i = 0; i < count; i++) {
      let seen = 0;
      for (let j = 0; j < count; j++) if (corners[start + j] === corners[start + i]) seen++;
      if (seen > 2) return corners[start + i];
    }
    return -1;
  }
  const sorted = new Int32Array(count);
  for (let k = 0; k < count; k++) sorted[k] = corners[start + k];
  sorted.sort();
  for (let k = 2; k < count; k++) if (sorted[k] === sorted[k - 2]) return sorted[k];
  return -1;
}
