// Before any weights arrive the interpolator's weights are zero (unbound points stay at rest;
// in float16, which has no zero, code 0 is 2^-25, so within 8 · 2^-25 · |move| of rest),
// whether its block is fresh memory from a heap growth (not written, zero by WebAssembly's
// rules) or memory another block used before (written) — and float16 blocks made in a worker
// (encodeWeights16) land as the interpolator's own conversion would. With filledByBlocks (a
// chunked bind) nothing is zeroed: frames are refused until every point's block was given,
// then the mesh is the same as from zeroed memory, whatever the reused memory held.
import { describe, expect, it } from 'vitest';
import { Interpolator } from '../../web/core/interpolator';
import { encodeWeights16 } from '../../web/core/weight_store';
import { bindPoints } from '../../web/core/core_handlers';
import { loadCoreModule } from '../../web/core/wasm_module';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const wasm = readFileSync(fileURLToPath(new URL('../../web/core/generated/cagedeform_core.wasm', import.meta.url)));

function cube(): { positions: Float64Array; triangles: Int32Array } {
  const positions = new Float64Array([-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1]);
  const quads = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]];
  return { positions, triangles: new Int32Array(quads.flatMap(([a, b, c, d]) => [a, b, c, a, c, d])) };
}

function randomPoints(n: number, seed: number): Float64Array {
  let s = seed;
  const next = () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32) * 1.8 - 0.9;
  return Float64Array.from({ length: 3 * n }, next);
}

describe('Interpolator before its weights arrive', () => {
  for (const store of ['float32', 'float16'] as const) {
    it(`${store}: unbound points stay at rest, in fresh and in reused memory`, async () => {
      const core = await loadCoreModule({ wasmBinary: wasm }); // a heap of its own
      const n = 1_500_000, cage = cube(); // 24–48 MB of weights: more than the initial heap
      const rest = randomPoints(n, 7);
      const moved = cage.positions.map((x, i) => x + (i % 3 === 0 ? 0.3 : -0.2));
      const slack = store === 'float16' ? 8 * 2 ** -25 * 0.3 + 2 ** -23 : 0;
      let firstOut: Float32Array | null = null;
      const expectRest = (interpolator: Interpolator) => {
        const out = interpolator.full(moved);
        for (let i = 0; i < out.length; i++) {
          if (!(Math.abs(out[i] - Math.fround(rest[i])) <= slack)) throw new Error(`point ${Math.floor(i / 3)} moved`);
        }
        if (!firstOut) firstOut = out.slice();
        else for (let i = 0; i < out.length; i++) if (out[i] !== firstOut[i]) throw new Error(`fresh and reused memory differ at ${i}`);
      };
      // 1. The heap grows for the weights: the block is fresh memory.
      const before = core.HEAPU8.byteLength;
      const fresh = new Interpolator(core, rest, cage.positions, { store });
      expect(core.HEAPU8.byteLength).toBeGreaterThan(before);
      expectRest(fresh);
      // 2. Dirty the weights' block, free it: the next interpolator reuses written memory.
      const weights = (fresh as unknown as { weights: number }).weights;
      core.HEAPU8.fill(0x3c, weights, weights + (store === 'float16' ? 2 : 4) * n * 8);
      fresh.dispose();
      const reused = new Interpolator(core, rest, cage.positions, { store });
      expect((reused as unknown as { weights: number }).weights).toBe(weights);
      expectRest(reused);
      reused.dispose();
    });
  }

  it('float16 blocks encoded in a worker give the same mesh as float32 blocks converted by the interpolator', async () => {
    const core = await loadCoreModule({ wasmBinary: wasm });
    const cage = cube(), n = 3000;
    const points = randomPoints(n, 11);
    const f32 = (await bindPoints(core, points, cage.positions, cage.triangles, () => {}, 'mvc')) as Float32Array;
    // Sliced as a large request is, and in one call as a chunk is: the same codes.
    const f16Sliced = await bindPoints(core, points, cage.positions, cage.triangles, () => {}, 'mvc', 'element-major', 256, 'float16');
    const f16 = await bindPoints(core, points, cage.positions, cage.triangles, () => {}, 'mvc', 'element-major', undefined, 'float16');
    expect(f16).toBeInstanceOf(Uint16Array);
    expect(f16).toEqual(encodeWeights16(core, f32));
    expect(f16Sliced).toEqual(f16);
    const a = new Interpolator(core, points, cage.positions, { store: 'float16' });
    const b = new Interpolator(core, points, cage.positions, { store: 'float16' });
    a.setCoordinateColumns(0, f32, n);
    b.setCoordinateColumns(0, f16, n);
    const moved = cage.positions.map((x, i) => x * (1 + 0.1 * (i % 3)));
    expect(b.full(moved).slice()).toEqual(a.full(moved).slice());
    await expect(bindPoints(core, points, cage.positions, cage.triangles, () => {}, 'green', 'element-major', undefined, 'float16')).rejects.toThrow(/MVC/);
  });

  for (const store of ['float32', 'float16'] as const) {
    it(`${store}, filledByBlocks: refuses frames until every point's block was given, then the same mesh as a zeroed interpolator, in dirty reused memory`, async () => {
      const core = await loadCoreModule({ wasmBinary: wasm });
      const cage = cube(), n = 3000, chunk = 700;
      const points = randomPoints(n, 5);
      const weights = (await bindPoints(core, points, cage.positions, cage.triangles, () => {}, 'mvc')) as Float32Array;
      const moved = cage.positions.map((x, i) => x + 0.05 * ((i % 5) - 2));
      const reference = new Interpolator(core, points, cage.positions, { store });
      reference.setCoordinateColumns(0, weights, n);
      const expected = reference.full(moved).slice();
      reference.dispose();
      // Memory a dirty block left: the next interpolator's weights land on it.
      const dirty = core._malloc(4 * n * 8) >>> 0;
      core.HEAPU8.fill(0x3c, dirty, dirty + 4 * n * 8);
      core._free(dirty);
      const interpolator = new Interpolator(core, points, cage.positions, { store, filledByBlocks: true });
      expect((interpolator as unknown as { weights: number }).weights).toBe(dirty);
      for (let first = 0; first < n; first += chunk) {
        expect(() => interpolator.full(moved)).toThrow(/before the weights of \d+ of its 3000 points/);
        const count = Math.min(chunk, n - first);
        const block = new Float32Array(8 * count);
        for (let v = 0; v < 8; v++) block.set(weights.subarray(v * n + first, v * n + first + count), v * count);
        interpolator.setCoordinateColumns(first, block, count);
      }
      expect(interpolator.full(moved).slice()).toEqual(expected);
      interpolator.dispose();
    });
  }
});
