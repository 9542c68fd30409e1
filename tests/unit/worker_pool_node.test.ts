// The one core worker pool on Node worker_threads through the endpoint adapter (what the CLI
// uses): chunked binding against the kernel called directly, the point-major layout as the
// transpose of the element-major one, and a worker failure injected from the test (a dying
// endpoint) rejecting with WorkerCrashError while the next request gets a fresh worker. Then
// the chunk scheduling on in-process endpoints whose replies the test holds back: a worker busy
// with another request gets no chunks (and a bind waiting for busy workers is stopped by a
// cancel), and workers get new chunks while the consumer is busy.
// A request whose arrays an earlier one transferred is refused instead of hanging.
import { afterAll, describe, expect, it } from 'vitest';
import { BIND_QUEUE_DEPTH, CoreWorkerPool, WorkerCrashError, type CoreEndpoint } from '../../web/core/worker_pool';
import { handleRequest } from '../../web/core/core_handlers';
import type { CoreReply, CoreRequest } from '../../web/core/worker_protocol';
import { nodeCoreEndpoint, nodeCorePool } from '../../web/cli/node_endpoint';
import { computeWeights, computeWeights16 } from '../../web/core/mvc';
import { computeGreenCoordinates } from '../../web/core/green';
import { Interpolator } from '../../web/core/interpolator';
import { GreenInterpolator } from '../../web/core/green_interpolator';
import { pairedRowOrder } from '../../web/core/row_pairing';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

const mesh = readMeshFile(fixturePath('spot.obj'));
const cage = readMeshFile(fixturePath('spot_cage200.obj'));
const n = mesh.positions.length / 3;
const c = cage.positions.length / 3;

describe('CoreWorkerPool over Node worker_threads', () => {
  const pool = nodeCorePool(2);
  afterAll(() => pool.dispose());

  it('delivers every chunk once, one at a time; assembled, bit for bit the kernel run on the whole mesh in one call', async () => {
    const core = await loadCoreForTests();
    const expected = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    const firsts: number[] = [];
    const assembled = new Float32Array(n * c);
    const progress: number[] = [];
    let inside = 0;
    await pool.bindChunks(mesh.positions, cage.positions, cage.triangles, {
      chunkPoints: 97, // 31 chunks, the last one short
      consume: async (chunk) => {
        expect(inside++).toBe(0); // never two at once
        firsts.push(chunk.firstPoint);
        expect(chunk.pointCount).toBe(Math.min(97, n - chunk.firstPoint));
        await new Promise((r) => setTimeout(r, 2)); // a slow consumer
        for (let v = 0; v < c; v++) assembled.set(chunk.weights.subarray(v * chunk.pointCount, (v + 1) * chunk.pointCount), v * n + chunk.firstPoint);
        inside--;
      },
      onProgress: (f) => progress.push(f),
    });
    expect([...firsts].sort((a, b) => a - b)).toEqual(Array.from({ length: Math.ceil(n / 97) }, (_, i) => 97 * i));
    expect(progress).toEqual(firsts.map((_, i) => (i + 1) / firsts.length));
    expect(assembled).toEqual(expected);
  });

  it('with reuseBlocks, lays later blocks in the buffers of consumed ones (the short last one in a larger buffer), the same values as without', async () => {
    const core = await loadCoreForTests();
    const expected = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    const expected16 = computeWeights16(core, mesh.positions, cage.positions, cage.triangles);
    for (const store of ['float32', 'float16'] as const) {
      const assembled = store === 'float16' ? new Uint16Array(n * c) : new Float32Array(n * c);
      let larger = 0;
      await pool.bindChunks<Float32Array | Uint16Array>(mesh.positions, cage.positions, cage.triangles, {
        chunkPoints: 97,
        store,
        reuseBlocks: true,
        consume: (chunk) => {
          expect(chunk.weights.length).toBe(chunk.pointCount * c);
          if (chunk.weights.buffer.byteLength > chunk.weights.byteLength) larger++;
          for (let v = 0; v < c; v++) assembled.set(chunk.weights.subarray(v * chunk.pointCount, (v + 1) * chunk.pointCount), v * n + chunk.firstPoint);
          chunk.weights.fill(7); // what consume leaves in a buffer must not reach a later block
        },
      });
      expect(assembled).toEqual(store === 'float16' ? expected16 : expected);
      expect(larger).toBe(1); // only the short last chunk, and it came in a reused buffer
    }
  });

  it('binds fixed16 chunks quantized in the workers into the same store as float32 blocks quantized in place (MVC and Green)', async () => {
    const core = await loadCoreForTests();
    const posed = cage.positions.map((x, i) => x * (1 + 0.05 * (i % 3)) + 0.01 * (i % 7));
    // Spot's 2,930 points in chunks of 1,024 (whole scale blocks) and a short last one, buffers reused.
    const mvcInPlace = new Interpolator(core, mesh.positions, cage.positions, { store: 'fixed16' });
    mvcInPlace.setCoordinateColumns(0, computeWeights(core, mesh.positions, cage.positions, cage.triangles), n);
    const mvc = new Interpolator(core, mesh.positions, cage.positions, { store: 'fixed16', filledByBlocks: true });
    await pool.bindChunks<Int16Array>(mesh.positions, cage.positions, cage.triangles, {
      chunkPoints: 1024,
      store: 'fixed16',
      reuseBlocks: true,
      consume: (chunk) => {
        expect(chunk.weights).toBeInstanceOf(Int16Array);
        mvc.setCoordinateColumns(chunk.firstPoint, chunk.weights, chunk.pointCount);
        chunk.weights.fill(7); // what consume leaves in a buffer must not reach a later block
      },
    });
    expect(mvc.full(posed)).toEqual(mvcInPlace.full(posed).slice());
    const greenInPlace = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store: 'fixed16' });
    greenInPlace.setCoordinateColumns(0, computeGreenCoordinates(core, mesh.positions, cage.positions, cage.triangles), n);
    const green = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store: 'fixed16', filledByBlocks: true });
    await pool.bindChunks<Int16Array>(mesh.positions, cage.positions, cage.triangles, {
      kind: 'green',
      chunkPoints: 1024,
      store: 'fixed16',
      reuseBlocks: true,
      consume: (chunk) => green.setCoordinateColumns(chunk.firstPoint, chunk.weights, chunk.pointCount),
    });
    expect(green.full(posed)).toEqual(greenInPlace.full(posed).slice());
    // Rows in the page's paired order (row_pairing.ts): the workers quantize in it.
    const rowOrder = pairedRowOrder(c, cage.triangles, true);
    const pairedInPlace = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store: 'fixed16', rowOrder });
    pairedInPlace.setCoordinateColumns(0, computeGreenCoordinates(core, mesh.positions, cage.positions, cage.triangles), n);
    const paired = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store: 'fixed16', filledByBlocks: true, rowOrder });
    await pool.bindChunks<Int16Array>(mesh.positions, cage.positions, cage.triangles, {
      kind: 'green',
      chunkPoints: 1024,
      store: 'fixed16',
      rowOrder,
      reuseBlocks: true,
      consume: (chunk) => paired.setCoordinateColumns(chunk.firstPoint, chunk.weights, chunk.pointCount),
    });
    expect(paired.full(posed)).toEqual(pairedInPlace.full(posed).slice());
    for (const i of [mvcInPlace, mvc, greenInPlace, green, pairedInPlace, paired]) i.dispose();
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

describe('a request whose arrays were already transferred', () => {
  it('is refused at once, naming the array (Node would drop the message and the request wait forever); the pool still works', async () => {
    const pool = nodeCorePool(1);
    try {
      const args = { points: mesh.positions.slice(0, 30), cageVertices: cage.positions.slice(), cageTriangles: cage.triangles.slice() };
      expect((await pool.request('mvc', args)).length).toBe(10 * c);
      expect(args.points.length).toBe(0); // transferred with the first request
      const again = await Promise.race([
        pool.request('mvc', args).then(() => 'resolved', (e: Error) => e.message),
        new Promise((resolve) => setTimeout(() => resolve('still waiting after 5 s'), 5000)),
      ]);
      expect(again).toMatch(/cannot send the mvc request: its points was already transferred to a worker/);
      expect(pool.busy).toBe(0);
      // An empty array is not a transferred one.
      expect((await pool.request('mvc', { points: new Float64Array(0), cageVertices: cage.positions.slice(), cageTriangles: cage.triangles.slice() })).length).toBe(0);
    } finally {
      pool.dispose();
    }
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

/**
 * A worker stand-in on this thread: answers requests with the real handlers on a later task,
 * except the types in `held`, whose replies wait for release(). Counts what it was sent.
 */
function inProcessEndpoint(held: string[] = []) {
  const received: CoreRequest[] = [];
  let inFlight = 0, mostInFlight = 0;
  const waiting: (() => void)[] = [];
  const endpoint: CoreEndpoint & { received: CoreRequest[]; mostInFlight(): number; release(): void } = {
    received,
    onmessage: null,
    onerror: null,
    onmessageerror: null,
    terminate() {},
    mostInFlight: () => mostInFlight,
    release: () => waiting.splice(0).forEach((go) => go()),
    postMessage(message: CoreRequest) {
      received.push(message);
      mostInFlight = Math.max(mostInFlight, ++inFlight);
      const answer = async () => {
        const value = await handleRequest(await loadCoreForTests(), message, () => {});
        inFlight--;
        endpoint.onmessage?.({ data: { type: 'result', id: message.id, value } as CoreReply });
      };
      if (held.includes(message.type)) waiting.push(() => void answer());
      else setTimeout(() => void answer());
    },
  };
  return endpoint;
}

describe('chunk scheduling', () => {
  const points = mesh.positions.subarray(0, 3 * 1200);
  const chunks = (e: { received: CoreRequest[] }) => e.received.filter((r) => r.type === 'mvc').length;

  it('gives no chunks to a worker busy with another request; the bind finishes on the others', async () => {
    const endpoints = [inProcessEndpoint(['evaluateCage']), inProcessEndpoint()];
    const pool = new CoreWorkerPool(() => endpoints.shift()!, 2);
    const [busy, free] = [...endpoints];
    const check = pool.request('evaluateCage', { meshPositions: mesh.positions.slice(), meshTriangles: mesh.triangles.slice(), cagePositions: cage.positions.slice(), cageTriangles: cage.triangles.slice() }, { slot: 0 });
    let consumed = 0;
    await pool.bindChunks(points, cage.positions, cage.triangles, { chunkPoints: 100, consume: () => void consumed++ });
    expect(consumed).toBe(12);
    expect(chunks(busy)).toBe(0);
    expect(chunks(free)).toBe(12);
    expect(free.mostInFlight()).toBe(BIND_QUEUE_DEPTH);
    busy.release(); // the check was still running all along
    expect((await check).closed).toBe(true);
    pool.dispose();
  });

  it('stops a bind that waits for workers busy with other requests when everything is cancelled (it had no chunk out)', async () => {
    const endpoints = [inProcessEndpoint(['evaluateCage']), inProcessEndpoint(['evaluateCage']), inProcessEndpoint(), inProcessEndpoint()];
    const pool = new CoreWorkerPool(() => endpoints.shift()!, 2);
    const checkOf = (slot: number) =>
      pool.request('evaluateCage', { meshPositions: mesh.positions.slice(), meshTriangles: mesh.triangles.slice(), cagePositions: cage.positions.slice(), cageTriangles: cage.triangles.slice() }, { slot });
    const checks = [checkOf(0), checkOf(1)];
    let consumed = 0;
    const bind = pool.bindChunks(points, cage.positions, cage.triangles, { chunkPoints: 100, consume: () => void consumed++ });
    await new Promise((r) => setTimeout(r, 20));
    pool.cancelAll('cancelled by the user');
    await expect(bind).rejects.toThrow('cancelled by the user');
    for (const check of checks) await expect(check).rejects.toThrow('cancelled by the user');
    expect(consumed).toBe(0);
    pool.dispose();
  });

  it('stops a worker whose request asked for release once it is idle; the next request gets a fresh one', async () => {
    const made: ReturnType<typeof inProcessEndpoint>[] = [];
    let terminated = 0;
    const pool = new CoreWorkerPool(() => {
      const endpoint = inProcessEndpoint();
      endpoint.terminate = () => void terminated++;
      made.push(endpoint);
      return endpoint;
    }, 1);
    const prepare = () => pool.request('prepareCage', { name: 'cage', positions: cage.positions.slice(), triangles: cage.triangles.slice() });
    await prepare();
    expect([made.length, terminated]).toEqual([1, 0]); // a small heap is kept
    const released = pool.request('prepareCage', { name: 'cage', positions: cage.positions.slice(), triangles: cage.triangles.slice() }, { release: true });
    const queued = prepare(); // behind it on the same worker: the worker is stopped only after both
    await released;
    expect(terminated).toBe(0);
    await queued;
    expect([made.length, terminated]).toEqual([1, 1]);
    expect((await prepare()).unusedVertices).toBe(0);
    expect(made.length).toBe(2);
    expect(made[1].received.map((r) => r.type)).toEqual(['prepareCage']);
    pool.dispose();
  });

  it('sends workers their next chunks while the consumer is still busy, up to 4 × workers ahead of it', async () => {
    const endpoints = [inProcessEndpoint(), inProcessEndpoint()];
    const all = [...endpoints];
    const pool = new CoreWorkerPool(() => endpoints.shift()!, 2);
    let unblock!: () => void;
    const blocked = new Promise<void>((r) => (unblock = r));
    let consumed = 0;
    const bind = pool.bindChunks(points, cage.positions, cage.triangles, {
      chunkPoints: 100,
      consume: async () => {
        if (consumed++ === 0) await blocked; // the first chunk taken holds the consumer
      },
    });
    // Wait until the workers have nothing left to do while the consumer is held.
    for (let i = 0; i < 200 && !(chunks(all[0]) + chunks(all[1]) === 8 && pool.busy === 0); i++) await new Promise((r) => setTimeout(r, 5));
    expect(chunks(all[0]) + chunks(all[1])).toBe(8); // more than the 2 × 2 queued at the start: results freed room
    expect(pool.busy).toBe(0);
    expect(consumed).toBe(1);
    unblock();
    await bind;
    expect(consumed).toBe(12);
    for (const e of all) expect(e.mostInFlight()).toBeLessThanOrEqual(BIND_QUEUE_DEPTH);
    pool.dispose();
  });
});
