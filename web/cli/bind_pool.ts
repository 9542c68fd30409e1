// Mean value coordinates over Node worker_threads for the CLI: the mesh is cut into chunks
// that are handed to the workers in turn and delivered back in order, so the caller can stream
// them to disk without ever holding the whole matrix.
import { Worker } from 'node:worker_threads';
import { fileURLToPath } from 'node:url';
import type { CoordinateKind } from '../core/coordinate_kind';

export interface Chunk {
  firstPoint: number;
  pointCount: number;
  /** Row-major by cage element: weights[row * pointCount + p] (coordinate_kind.ts for the rows). */
  weights: Float32Array;
}

const WORKER_URL = new URL('./bind_worker_entry.mjs', import.meta.url);

/**
 * Computes the weights of all points, `chunkPoints` at a time over `workerCount` threads, and
 * calls `consume` for each chunk in point order (awaited, so writing applies back-pressure).
 */
export async function bindInChunks(
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
  workerCount: number,
  chunkPoints: number,
  consume: (chunk: Chunk) => Promise<void> | void,
  /** Called once every worker has loaded the core, when the computing starts. */
  onReady?: () => void,
  kind: CoordinateKind = 'mvc',
): Promise<void> {
  const pointCount = points.length / 3;
  const chunkCount = Math.ceil(pointCount / chunkPoints);
  const workers = Array.from(
    { length: Math.min(workerCount, Math.max(1, chunkCount)) },
    () => new Worker(fileURLToPath(WORKER_URL)),
  );
  try {
    await Promise.all(
      workers.map(
        (worker) =>
          new Promise<void>((resolve, reject) => {
            worker.once('message', () => resolve());
            worker.once('error', reject);
          }),
      ),
    );
    onReady?.();
    // Each worker owns chunks w, w + n, w + 2n, ...; results wait in `ready` until their turn.
    const ready = new Map<number, Chunk>();
    let nextToConsume = 0;
    let failure: Error | null = null;
    let wake: (() => void) | null = null;
    const jobs = workers.map(async (worker, w) => {
      for (let chunk = w; chunk < chunkCount && !failure; chunk += workers.length) {
        const first = chunk * chunkPoints;
        const count = Math.min(chunkPoints, pointCount - first);
        const weights = await new Promise<Float32Array>((resolve, reject) => {
          // Each handler removes the other: a lingering 'error' listener would keep every
          // chunk's promise, and so its weights, alive until the pool ends.
          const onError = (error: Error) => {
            worker.off('message', onMessage);
            reject(error);
          };
          const onMessage = (m: { weights?: Float32Array; error?: string }) => {
            worker.off('error', onError);
            if (m.error) reject(new Error(m.error));
            else resolve(m.weights!);
          };
          worker.once('message', onMessage);
          worker.once('error', onError);
          // slice, not subarray: postMessage would copy the whole underlying points buffer.
          worker.postMessage({ points: points.slice(3 * first, 3 * (first + count)), cageVertices, cageTriangles, kind });
        });
        ready.set(chunk, { firstPoint: first, pointCount: count, weights });
        wake?.();
        // Keep at most a couple of chunks per worker waiting, so memory stays bounded.
        while (!failure && chunk - nextToConsume >= 2 * workers.length) await new Promise<void>((r) => setTimeout(r, 5));
      }
    });
    const all = Promise.all(jobs).catch((error) => {
      failure = error instanceof Error ? error : new Error(String(error));
      wake?.();
    });
    while (nextToConsume < chunkCount) {
      if (failure) throw failure;
      const chunk = ready.get(nextToConsume);
      if (!chunk) {
        await new Promise<void>((resolve) => (wake = resolve));
        wake = null;
        continue;
      }
      ready.delete(nextToConsume);
      await consume(chunk);
      nextToConsume++;
    }
    await all;
    if (failure) throw failure;
  } finally {
    await Promise.all(workers.map((w) => w.terminate()));
  }
}
