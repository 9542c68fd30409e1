// The one bind path (web/core/bind.ts), as the page and the CLI take it: over Node worker
// threads, every kind and store gives the Deformation that the kernel's whole-mesh result set in
// place gives (bit for bit, in the same store and row order); a stop asked for through the
// signal rejects and leaves the pool usable; and the chunk rule's properties over a table of
// mesh sizes and worker counts.
import { afterAll, describe, expect, it } from 'vitest';
import { BIND_MEASURE, MAX_BIND_CHUNK_POINTS, MIN_BIND_CHUNK_POINTS, BIND_CHUNKS_PER_WORKER, bindChunkPoints, bindDeformation, bindStore, createDeformation } from '../../web/core/bind';
import { nodeCorePool } from '../../web/cli/node_endpoint';
import { computeWeights } from '../../web/core/mvc';
import { computeGreenCoordinates } from '../../web/core/green';
import { pairedRowOrder } from '../../web/core/row_pairing';
import { ALL_WEIGHT_STORES, AUTO_WEIGHT_STORE, FIXED16_BLOCK_POINTS } from '../../web/core/weight_store';
import { COORDINATE_KINDS, type CoordinateKind } from '../../web/core/coordinate_kind';
import { CancelledError, defaultPoolSize, MAX_DEFAULT_WORKERS } from '../../web/core/worker_pool';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

const mesh = readMeshFile(fixturePath('spot.obj'));
const cage = readMeshFile(fixturePath('spot_cage200.obj'));
const n = mesh.positions.length / 3;
const c = cage.positions.length / 3;
const posed = cage.positions.map((x, i) => x * (1 + 0.05 * (i % 3)) + 0.01 * (i % 7));
const kernelResults = new Map<CoordinateKind, Float32Array>();
/** The kernel run on the whole mesh in one call on this thread (computed once per kind). */
async function whole(kind: CoordinateKind): Promise<Float32Array> {
  const core = await loadCoreForTests();
  if (!kernelResults.has(kind)) {
    const compute = kind === 'green' ? computeGreenCoordinates : computeWeights;
    kernelResults.set(kind, compute(core, mesh.positions, cage.positions, cage.triangles));
  }
  return kernelResults.get(kind)!;
}

describe('bindDeformation over Node worker threads', () => {
  const pool = nodeCorePool(2);
  afterAll(() => pool.dispose());

  for (const kind of COORDINATE_KINDS) {
    it(`binds ${kind} in every store to what the kernel's whole-mesh coordinates give in place, bit for bit`, async () => {
      const core = await loadCoreForTests();
      for (const weightStore of ALL_WEIGHT_STORES) {
        const progress: number[] = [];
        performance.clearMeasures(BIND_MEASURE);
        const bound = await bindDeformation(core, pool, mesh.positions, cage, { kind, weightStore, onProgress: (f) => progress.push(f) });
        const rowOrder = weightStore === 'fixed16' ? pairedRowOrder(c, cage.triangles, kind === 'green') : undefined;
        const inPlace = createDeformation(core, kind, mesh.positions, cage, { weightStore, rowOrder });
        try {
          inPlace.setCoordinateColumns(0, await whole(kind), n);
          expect(bound.store).toBe(weightStore);
          expect(bound.pointCount).toBe(n);
          expect(bound.full(posed)).toEqual(inPlace.full(posed).slice());
          expect(bound.copyCoordinates()).toEqual(inPlace.copyCoordinates());
          expect(progress.at(-1)).toBe(1);
          expect(progress).toEqual([...progress].sort((a, b) => a - b));
          expect(performance.getEntriesByName(BIND_MEASURE)).toHaveLength(1);
        } finally {
          bound.dispose();
          inPlace.dispose();
        }
      }
    });
  }

  it('copyCoordinates gives the rows of the kernel result (MVC: C weight rows; Green: C + T rows)', async () => {
    const core = await loadCoreForTests();
    const mvc = await bindDeformation(core, pool, mesh.positions, cage, { weightStore: 'float32' });
    const green = await bindDeformation(core, pool, mesh.positions, cage, { kind: 'green', weightStore: 'float32' });
    try {
      expect(mvc.copyCoordinates()).toEqual(await whole('mvc'));
      expect(green.copyCoordinates()).toEqual(await whole('green'));
      expect(green.copyCoordinates().length / n).toBe(c + cage.triangles.length / 3);
    } finally {
      mvc.dispose();
      green.dispose();
    }
  });

  it('stops when the signal says so, rejecting with its error, and the pool binds again afterwards', async () => {
    const core = await loadCoreForTests();
    const controller = new AbortController();
    const stop = new CancelledError('stopped by the test');
    let chunks = 0;
    const signal = {
      throwIfAborted: () => {
        if (++chunks === 2) controller.abort(stop);
        controller.signal.throwIfAborted();
      },
    };
    await expect(bindDeformation(core, pool, mesh.positions, cage, { signal })).rejects.toBe(stop);
    const again = await bindDeformation(core, pool, mesh.positions, cage, { signal: new AbortController().signal });
    again.dispose();
  });

  it("takes AUTO_WEIGHT_STORE as the size's store", () => {
    expect(bindStore('mvc', n, cage)).toBe(bindStore('mvc', n, cage, AUTO_WEIGHT_STORE));
    expect(bindStore('mvc', n, cage)).toBe('float32');
    expect(bindStore('green', 2_000_000, cage)).toBe('fixed16');
  });
});

describe('bindChunkPoints', () => {
  const table: [points: number, workers: number][] = [
    [1, 1], [500, 2], [2930, 2], [8192, 1], [8193, 3], [17_495, 2], [43_264, 2], [100_000, 3],
    [164_000, 2], [250_000, 2], [524_289, 8], [1_000_000, 8], [1_000_000, 1],
  ];

  it.each(table)('%i points over %i workers: equal chunks of 1,024 to 8,192, a multiple of the workers, 8 or more each', (points, workers) => {
    const size = bindChunkPoints(points, workers);
    const chunks = Math.ceil(points / size);
    expect(size).toBeGreaterThanOrEqual(MIN_BIND_CHUNK_POINTS);
    expect(size).toBeLessThanOrEqual(MAX_BIND_CHUNK_POINTS);
    if (size > MIN_BIND_CHUNK_POINTS) {
      // Equal but for the last (shorter by less than one point per chunk).
      expect(points - (chunks - 1) * size).toBeGreaterThan(size - chunks);
      expect(chunks % workers).toBe(0);
      expect(chunks).toBeGreaterThanOrEqual(BIND_CHUNKS_PER_WORKER * workers);
    } else expect(points).toBeLessThanOrEqual(MIN_BIND_CHUNK_POINTS * BIND_CHUNKS_PER_WORKER * workers);
  });

  it.each(table)('%i points over %i workers, fixed16: whole blocks of 1,024 to 8,192 points, 8 or more per worker where the mesh has them', (points, workers) => {
    const size = bindChunkPoints(points, workers, true);
    expect(size % FIXED16_BLOCK_POINTS).toBe(0);
    expect(size).toBeGreaterThanOrEqual(FIXED16_BLOCK_POINTS);
    expect(size).toBeLessThanOrEqual(MAX_BIND_CHUNK_POINTS);
    if (size > FIXED16_BLOCK_POINTS) expect(Math.ceil(points / size)).toBeGreaterThanOrEqual(BIND_CHUNKS_PER_WORKER * workers);
  });

  it('gives a pool one worker per core, 1 to MAX_DEFAULT_WORKERS', () => {
    expect([0, 1, 2, 7, 8, 9, 64].map((cores) => defaultPoolSize(cores))).toEqual([1, 1, 2, 7, 8, MAX_DEFAULT_WORKERS, MAX_DEFAULT_WORKERS]);
  });
});
