// The one core worker pool on Node worker_threads through the endpoint adapter (what the CLI
// uses): chunked binding in point order against the kernel called directly, the point-major
// layout as the transpose of the element-major one, and a worker failure injected from the
// test (a dying endpoint) rejecting with WorkerCrashError while the next request gets a fresh
// worker.
import { afterAll, describe, expect, it } from 'vitest';
import { CoreWorkerPool, WorkerCrashError, type CoreEndpoint } from '../../web/core/worker_pool';
import { nodeCoreEndpoint, nodeCorePool } from '../../web/cli/node_endpoint';
import { computeWeights } from '../../web/core/mvc';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

const mesh = readMeshFile(fixturePath('spot.obj'));
const cage = readMeshFile(fixturePath('spot_cage200.obj'));
const n = mesh.positions.length / 3;
const c = cage.positions.length / 3;

describe('CoreWorkerPool over Node worker_threads', () => {
  const pool = nodeCorePool(2);
  afterAll(() => pool.dispose());

  it('delivers chunks in point order, equal to the kernel run on the whole mesh', async () => {
    const core = await loadCoreForTests();
    const expected = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    const firsts: number[] = [];
    const assembled = new Float32Array(n * c);
    const progress: number[] = [];
    await pool.bindChunks(mesh.positions, cage.positions, cage.triangles, {
      chunkPoints: 700, // 5 chunks, the last one short
      consume: async (chunk) => {
        firsts.push(chunk.firstPoint);
        await new Promise((r) => setTimeout(r, 5)); // a slow consumer: the workers wait, order holds
        for (let v = 0; v < c; v++) assembled.set(chunk.weights.subarray(v * chunk.pointCount, (v + 1) * chunk.pointCount), v * n + chunk.firstPoint);
      },
      onProgress: (f) => progress.push(f),
    });
    expect(firsts).toEqual([0, 700, 1400, 2100, 2800]);
    expect(progress.at(-1)).toBe(1);
    expect(assembled).toEqual(expected);
  });

  it('lays a point-major chunk out as the transpose of the element-major one', async () => {
    const points = mesh.positions.subarray(0, 3 * 300);
    const blocks: Float32Array[] = [];
    for (const order of ['element-major', 'point-major'] as const) {
      await pool.bindChunks(points, cage.positions, cage.triangles, { order, chunkPoints: 300, consume: (chunk) => void blocks.push(chunk.weights) });
    }
    const [byElement, byPoint] = blocks;
    for (let p = 0; p < 300; p++) for (let v = 0; v < c; v++) expect(byPoint[p * c + v]).toBe(byElement[v * 300 + p]);
  });
});

describe('a dying worker', () => {
  it('rejects what it was running with WorkerCrashError; the next request gets a fresh worker', async () => {
    let created = 0;
    // The first endpoint dies as soon as it is sent anything: a fault injected here, not in the protocol.
    const create = (): CoreEndpoint => {
      const endpoint = nodeCoreEndpoint();
      if (created++ === 0) {
        const post = endpoint.postMessage.bind(endpoint);
        endpoint.postMessage = (message, transfer) => {
          post(message, transfer);
          setTimeout(() => endpoint.onerror?.({ message: 'injected failure', preventDefault() {} }));
        };
      }
      return endpoint;
    };
    const pool = new CoreWorkerPool(create, 1);
    const died: string[] = [];
    pool.onWorkerDied = (reason) => died.push(reason);
    try {
      // Fresh arrays per request: a request's arrays are transferred to the worker.
      const args = () => ({ points: mesh.positions.slice(0, 30), cageVertices: cage.positions.slice(), cageTriangles: cage.triangles.slice() });
      const failure = await pool.request('mvc', args()).then(() => null, (e: unknown) => e);
      expect(failure).toBeInstanceOf(WorkerCrashError);
      expect(died).toEqual(['injected failure']);
      const weights = await pool.request('mvc', args());
      expect(weights.length).toBe(10 * c);
      expect(created).toBe(2);
    } finally {
      pool.dispose();
    }
  });
});
