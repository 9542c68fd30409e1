// The copy a GPU evaluates from (web/core/store_copy.ts), for MVC and Green in every store:
// rest + Σ_r value_r(p) · factor · vector_r(cage), decoded here in JavaScript as the shaders of
// web/app/gpu/gpu_rows.ts decode it (fixed16 code · scale through the row order; float16 by the
// bit layout of wasm/src/mvc/float16_weights.h), must give the CPU's full frame for a cage
// stretched and moved by a random offset per vertex. A wrong row order, factor, ψ vector or
// decoding moves points by a good part of the cage's motion; float rounding stays far below.
import { describe, expect, it } from 'vitest';
import { Interpolator } from '../../web/core/interpolator';
import { GreenInterpolator } from '../../web/core/green_interpolator';
import { computeWeights } from '../../web/core/mvc';
import { computeGreenCoordinates } from '../../web/core/green';
import { pairedRowOrder } from '../../web/core/row_pairing';
import { ALL_WEIGHT_STORES, FIXED16_BLOCK_POINTS } from '../../web/core/weight_store';
import type { StoreCopy } from '../../web/core/store_copy';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';
import { diagonal } from './support/random_meshes';

const core = await loadCoreForTests();
const mesh = readMeshFile(fixturePath('spot.obj'));
const cage = readMeshFile(fixturePath('spot_cage200.obj'));
const n = mesh.positions.length / 3;
const cageTriangles = Int32Array.from(cage.triangles);

/** float16_weights.h: code (s, e, m) → (−1)^s 2^(e − 25) (1 + m/1024), by its float32 bits as the shader builds them. */
function decode16(code: number): number {
  const bits = ((code & 0x8000) << 16) | ((((code >> 10) & 31) + 102) << 23) | ((code & 1023) << 13);
  return new Float32Array(new Uint32Array([bits >>> 0]).buffer)[0];
}

/** value_r(p) for every row and point, as the GPU reads it (owner's rows), times the row's factor. */
function decodedRows(copy: StoreCopy): Float64Array {
  const rows = copy.rowCount, out = new Float64Array(rows * n), stored = copy.rows;
  if (stored.kind === 'fixed16') {
    for (let j = 0; j < rows; j++) {
      const owner = stored.order ? stored.order[j] : j, q = j >> 1;
      for (let p = 0; p < n; p++) out[owner * n + p] = stored.codes[q * 2 * n + 2 * p + (j & 1)] * stored.scales[Math.floor(p / FIXED16_BLOCK_POINTS) * rows + j];
    }
    return out;
  }
  let row = 0;
  for (const block of stored.blocks) {
    for (let i = 0; i < block.rows * n; i++) out[row * n + i] = (block.values instanceof Uint16Array ? decode16(block.values[i]) : block.values[i]) * block.factor;
    row += block.rows;
  }
  expect(row).toBe(rows);
  return out;
}

function posedCage(seed: number): Float64Array {
  const out = Float64Array.from(cage.positions);
  let s = seed;
  const random = () => ((s = (s * 1103515245 + 12345) % 2 ** 31) / 2 ** 31 - 0.5);
  const d = diagonal(cage.positions);
  for (let i = 0; i < out.length; i++) out[i] = (i % 3 === 0 ? 1.3 : 1) * out[i] + 0.02 * d * random();
  return out;
}

function largestGap(copy: StoreCopy, posed: Float64Array, cpu: Float32Array): number {
  const values = decodedRows(copy), vectors = new Float64Array(3 * copy.rowCount);
  copy.rowVectors(posed, vectors);
  let worst = 0;
  for (let p = 0; p < n; p++) {
    for (let k = 0; k < 3; k++) {
      let x = copy.rest[3 * p + k];
      for (let r = 0; r < copy.rowCount; r++) x += values[r * n + p] * vectors[3 * r + k];
      worst = Math.max(worst, Math.abs(x - cpu[3 * p + k]));
    }
  }
  return worst;
}

describe('storeForCopy', () => {
  const diag = diagonal(mesh.positions);
  const W = computeWeights(core, mesh.positions, cage.positions, cageTriangles);
  const G = computeGreenCoordinates(core, mesh.positions, cage.positions, cageTriangles);
  for (const store of ALL_WEIGHT_STORES) {
    it(`MVC in ${store}: rest + Σ value · vector is the CPU frame`, () => {
      const c = cage.positions.length / 3;
      const interpolator = new Interpolator(core, mesh.positions, cage.positions, { store, rowOrder: store === 'fixed16' ? pairedRowOrder(c, cageTriangles, false) : undefined });
      interpolator.setCoordinateColumns(0, W, n);
      const posed = posedCage(7), copy = interpolator.storeForCopy();
      expect(copy.rowCount).toBe(c);
      expect(Array.from(copy.rest)).toEqual(Array.from(Float32Array.from(mesh.positions)));
      const gap = largestGap(copy, posed, interpolator.full(posed).slice());
      expect(gap).toBeLessThan(2e-5 * diag);
      interpolator.dispose();
    });
    it(`Green in ${store}: φ and ψ rows with their vectors give the CPU frame`, () => {
      const rows = cage.positions.length / 3 + cageTriangles.length / 3;
      const interpolator = new GreenInterpolator(core, mesh.positions, cage.positions, cageTriangles, { store, rowOrder: store === 'fixed16' ? pairedRowOrder(cage.positions.length / 3, cageTriangles, true) : undefined });
      interpolator.setCoordinateColumns(0, G, n);
      const posed = posedCage(11), copy = interpolator.storeForCopy();
      expect(copy.rowCount).toBe(rows);
      const gap = largestGap(copy, posed, interpolator.full(posed).slice());
      expect(gap).toBeLessThan(2e-5 * diag);
      interpolator.dispose();
    });
  }
});
