// The cage displacement: current minus rest per coordinate in steps of the rest diagonal / 2^20,
// written as runs of unmoved and moved vertices (see share_link.ts), and its application to the
// receiver's rest cage.
import { damaged, fail } from './errors';
import type { ByteReader, ByteWriter } from './bytes';
import { MAX_SHARE_CAGE_VERTICES, SHARE_STEPS_PER_DIAGONAL } from './formats';
import type { CageDisplacement } from './types';

/**
 * Quantisation step for a rest cage: its bounding-box diagonal / SHARE_STEPS_PER_DIAGONAL.
 * @param[in] rest  #V by 3 rest cage positions
 */
export function quantizationStep(rest: Float64Array): number {
  if (rest.length === 0 || rest.length % 3 !== 0) fail('the rest cage must have at least one vertex (3 numbers each)');
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = 0; i < rest.length; i += 3) {
    const x = rest[i], y = rest[i + 1], z = rest[i + 2];
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) fail(`rest cage vertex ${i / 3 + 1} is not finite`);
    if (x < x0) x0 = x; if (x > x1) x1 = x;
    if (y < y0) y0 = y; if (y > y1) y1 = y;
    if (z < z0) z0 = z; if (z > z1) z1 = z;
  }
  const diagonal = Math.hypot(x1 - x0, y1 - y0, z1 - z0);
  if (!(diagonal > 0) || !Number.isFinite(diagonal)) fail('the rest cage has zero size (all vertices at one point)');
  return diagonal / SHARE_STEPS_PER_DIAGONAL;
}

export function writeDisplacement(w: ByteWriter, d: CageDisplacement): void {
  w.varint(d.vertexCount);
  w.f64(d.step);
  writeRuns(w, d.steps, d.vertexCount);
}

/** Runs of unmoved / moved vertices, moved ones as zigzag differences from the previous moved one. */
export function writeRuns(w: ByteWriter, steps: Int32Array, n: number): void {
  const moved = (v: number): boolean => steps[3 * v] !== 0 || steps[3 * v + 1] !== 0 || steps[3 * v + 2] !== 0;
  let px = 0, py = 0, pz = 0;
  for (let v = 0; v < n;) {
    let still = 0;
    while (v + still < n && !moved(v + still)) still++;
    w.varint(still);
    v += still;
    if (v === n) break;
    let run = 0;
    while (v + run < n && moved(v + run)) run++;
    w.varint(run);
    for (let k = v; k < v + run; k++) {
      const x = steps[3 * k], y = steps[3 * k + 1], z = steps[3 * k + 2];
      w.zigzag(x - px); w.zigzag(y - py); w.zigzag(z - pz);
      px = x; py = y; pz = z;
    }
    v += run;
  }
}

export function readDisplacement(r: ByteReader): CageDisplacement {
  const n = r.varint();
  if (n === 0 || n > MAX_SHARE_CAGE_VERTICES) fail(`the link moves ${n} cage vertices (the limit is 1 to ${MAX_SHARE_CAGE_VERTICES.toLocaleString('en-US')})`);
  const step = r.f64();
  if (!(Number.isFinite(step) && step > 0)) damaged('the quantisation step is not a positive number');
  return { vertexCount: n, step, steps: readRuns(r, n) };
}

export function readRuns(r: ByteReader, n: number): Int32Array {
  const steps = new Int32Array(3 * n);
  let px = 0, py = 0, pz = 0;
  const int32 = (x: number): number => (Math.abs(x) <= 0x7fffffff ? x : damaged('a displacement is out of range'));
  for (let v = 0; v < n;) {
    const still = r.varint();
    if (v + still > n) damaged('the vertex runs do not add up to the vertex count');
    v += still;
    if (v === n) break;
    const run = r.varint();
    if (run === 0 || v + run > n) damaged('the vertex runs do not add up to the vertex count');
    for (let k = v; k < v + run; k++) {
      px = int32(px + r.zigzag()); py = int32(py + r.zigzag()); pz = int32(pz + r.zigzag());
      steps[3 * k] = px; steps[3 * k + 1] = py; steps[3 * k + 2] = pz;
    }
    v += run;
  }
  return steps;
}

/** Steps of `pose` from `rest` (see quantizationStep), refusing what cannot be encoded. */
export function quantize(rest: Float64Array, pose: Float64Array, step: number, what: string): Int32Array {
  const steps = new Int32Array(rest.length);
  for (let i = 0; i < rest.length; i++) {
    const q = Math.round((pose[i] - rest[i]) / step);
    if (!Number.isFinite(q)) fail(`${what}: cage vertex ${Math.floor(i / 3) + 1} is not finite`);
    if (Math.abs(q) > 0x7fffffff) fail(`${what}: cage vertex ${Math.floor(i / 3) + 1} moved more than 2,000 cage sizes away`);
    steps[i] = q;
  }
  return steps;
}

/** Vertices whose steps differ between a and b. */
export function movedBetween(a: Int32Array, b: Int32Array): number {
  let count = 0;
  for (let v = 0; v < a.length; v += 3) if (a[v] !== b[v] || a[v + 1] !== b[v + 1] || a[v + 2] !== b[v + 2]) count++;
  return count;
}

/**
 * Applies a decoded displacement to the receiver's rest cage.
 * @param[in] rest     #V by 3 rest cage positions, rebuilt by the receiver
 * @param[in] encoded  the displacement from decodeShareLink()
 * @returns #V by 3 current cage positions (within step/2 of the encoder's, per coordinate)
 * @throws ShareLinkError when the cage does not match the one the link was made with
 */
export function applyDisplacement(rest: Float64Array, encoded: CageDisplacement): Float64Array {
  if (rest.length !== 3 * encoded.vertexCount) {
    fail(`the link moves a cage of ${encoded.vertexCount} vertices, but this cage has ${rest.length / 3}`);
  }
  if (encoded.steps.length !== rest.length) fail('the displacement does not hold 3 numbers per vertex');
  const step = quantizationStep(rest);
  if (Math.abs(step - encoded.step) > 1e-6 * step) {
    fail(`the cage is not the one the link was made with (its size differs by ${((encoded.step / step - 1) * 100).toPrecision(3)}%)`);
  }
  const out = new Float64Array(rest.length);
  for (let i = 0; i < rest.length; i++) out[i] = rest[i] + encoded.steps[i] * encoded.step;
  return out;
}
