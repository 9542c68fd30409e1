// A pool of core workers (the page's and the CLI's): request-id → promise map per worker, binding in chunks over all of them,
// cancellation by terminating (a wasm call cannot be interrupted), and replacement of a worker
// that died so the next request finds a fresh one.
import type { CoordinateKind } from './coordinate_kind';
import type { WeightStore } from './weight_store';
import { transferablesOf, type BlockOrder, type BlockOutput, type CoreReply, type CoreRequest, type ProgressInfo, type RequestType, type ResultOf } from './worker_protocol';

type Payload<T extends RequestType> = Omit<Extract<CoreRequest, { type: T }>, 'type' | 'id'>;

/** The request was dropped because the user started something else (or asked to stop). */
export class CancelledError extends Error {
  constructor(reason: string) {
    super(reason);
    this.name = 'CancelledError';
  }
}

/** The worker running the request died (wasm abort, out of memory, uncaught exception). */
export class WorkerCrashError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'WorkerCrashError';
  }
}

interface Pending {
  resolve(value: unknown): void;
  reject(error: Error): void;
  onProgress?: (progress: ProgressInfo) => void;
  /** Stop the worker once it is idle after this reply (CoreWorkerPool.request). */
  release?: boolean;
}

/** Whether `buffer` was transferred away (Node 20 has no ArrayBuffer.prototype.detached). */
function isDetached(buffer: ArrayBuffer): boolean {
  try {
    new Uint8Array(buffer);
    return false;
  } catch {
    return true;
  }
}

/** A handler whose event parameter is checked both ways, so a DOM Worker's handlers fit. */
type Handler<E> = { bivarianceHack(event: E): void }['bivarianceHack'];

/**
 * What the pool needs of a worker. A browser Worker is one; another runtime (Node's
 * worker_threads) needs a small adapter. Declared here because web/core is compiled without the
 * DOM library.
 */
export interface CoreEndpoint {
  postMessage(message: CoreRequest, transfer: ArrayBuffer[]): void;
  onmessage: Handler<{ data: CoreReply }> | null;
  onerror: Handler<{ message?: string; preventDefault(): void }> | null;
  onmessageerror: Handler<unknown> | null;
  terminate(): void;
}

interface Slot {
  worker: CoreEndpoint;
  pending: Map<number, Pending>;
  /** The worker's wasm heap as its last reply gave it (0 before its first reply). */
  heapBytes: number;
  /** A request with `release` was answered: the worker is stopped once idle. */
  releaseWhenIdle?: boolean;
}

/** A bind block's values: float32, the float16 store's codes, or a chunk of the fixed16 store (weight_store.ts). */
export type BlockValues = Float32Array | Uint16Array | Int16Array;

export interface BindBlock<W extends BlockValues = Float32Array> {
  firstPoint: number;
  pointCount: number;
  /**
   * Row-major by cage element (coordinate_kind.ts): weights[row * pointCount + p], unless a
   * point-major order was asked for; the float16 store's codes when `store: 'float16'` was.
   */
  weights: W;
}

export interface ChunkedBindOptions<W extends BlockValues = Float32Array> {
  kind?: CoordinateKind;
  order?: BlockOrder;
  /**
   * 'float16' (MVC) or 'fixed16': the workers send blocks in that store (half the bytes,
   * converted or quantized there; fixed16 chunks must start scale blocks). W is the type this
   * gives: Uint16Array for float16, Int16Array for fixed16.
   */
  store?: WeightStore;
  /** fixed16: the store's row order (row_pairing.ts), which the workers quantize in. */
  rowOrder?: Int32Array;
  /** Points per request. */
  chunkPoints: number;
  /**
   * Where the worker writes the chunk starting at `firstPoint` itself (worker_protocol.ts
   * BlockOutput); the chunks passed to consume are then empty.
   */
  output?: (firstPoint: number) => BlockOutput;
  /** Gets every chunk once, one at a time, in the order they finish; awaited (at most 4 × workers chunks are out ahead of it). */
  consume?(chunk: BindBlock<W>): Promise<void> | void;
  /**
   * consume copies what it keeps of a block (an interpolator copies it into its heap): each
   * block's buffer then goes back to a worker with a later chunk, which lays its block in it,
   * so after the first few chunks no new memory is touched on either side.
   */
  reuseBlocks?: boolean;
  onProgress?: (fraction: number) => void;
}

/** Chunk requests kept queued on each worker while binding. */
export const BIND_QUEUE_DEPTH = 2;

/** A worker whose wasm heap grew past this is replaced once it is idle (recycleIfLarge). */
export const RECYCLE_HEAP_BYTES = 256 * 2 ** 20;

export class CoreWorkerPool {
  private readonly slots: (Slot | null)[];
  private nextId = 1;
  private nextSlot = 0;
  /** Called after any request settles (bindChunks uses it to fill a slot that became free). */
  private readonly settledListeners = new Set<() => void>();
  /** How each bind in progress fails: cancelAll stops a bind also while it waits for a busy worker (none of its chunks out). */
  private readonly bindFailures = new Set<(error: Error) => void>();
  /** Called when a worker dies, with a readable reason; the pool has already replaced it. */
  onWorkerDied: ((reason: string) => void) | null = null;

  constructor(
    private readonly createWorker: () => CoreEndpoint,
    readonly size: number,
  ) {
    this.slots = new Array(size).fill(null);
  }

  /**
   * Sends one request to a worker (round robin unless `slot` is given). With `release`, the
   * worker is stopped once it has answered and is idle, whatever its heap (the next request
   * starts a fresh one): for a request whose memory must not be held through what follows.
   */
  request<T extends RequestType>(
    type: T,
    payload: Payload<T>,
    options: { onProgress?: (progress: ProgressInfo) => void; slot?: number; release?: boolean } = {},
  ): Promise<ResultOf[T]> {
    const transfer = transferablesOf(payload);
    if (transfer.some(isDetached)) {
      // Node's worker_threads drop such a message without a word: the request would wait forever.
      const field = Object.entries(payload).find(([, v]) => ArrayBuffer.isView(v) && v.buffer instanceof ArrayBuffer && isDetached(v.buffer))?.[0];
      return Promise.reject(new Error(`cannot send the ${type} request: ${field ? `its ${field}` : 'one of its arrays'} was already transferred to a worker by an earlier request (each request needs its own arrays: pass copies)`));
    }
    const index = options.slot ?? this.nextSlot++ % this.size;
    const slot = this.slot(index);
    const id = this.nextId++;
    const message = { ...payload, type, id } as Extract<CoreRequest, { type: T }>;
    return new Promise<ResultOf[T]>((resolve, reject) => {
      slot.pending.set(id, { resolve: resolve as (v: unknown) => void, reject, onProgress: options.onProgress, release: options.release });
      try {
        slot.worker.postMessage(message, transfer);
      } catch (error) {
        slot.pending.delete(id);
        reject(error instanceof Error ? error : new Error(String(error)));
      }
    });
  }

  /**
   * Binds in chunks of `chunkPoints` points over all the workers. Each worker is kept
   * `BIND_QUEUE_DEPTH` chunks deep, so when it finishes one the next is already in its queue
   * (no round trip through this thread), and it gets the next chunk as soon as a result
   * arrives, before the consumer has taken it. A worker busy with a request of another kind
   * (a cage check) is given no chunks until it is free, so nothing of the bind waits behind it.
   * Chunks are consumed one at a time in the order they finish (`firstPoint` says where each
   * goes); at most 4 × size of them are out ahead of the consumer, so memory stays bounded
   * whatever the mesh size. With `reuseBlocks` the buffers of consumed blocks go out again with
   * later chunks. On a failure the workers are stopped and it rethrows.
   */
  bindChunks<W extends BlockValues = Float32Array>(
    points: Float64Array,
    cageVertices: Float64Array,
    cageTriangles: Int32Array,
    options: ChunkedBindOptions<W>,
  ): Promise<void> {
    const { kind = 'mvc', order = 'element-major', store, rowOrder, chunkPoints, output, consume, onProgress, reuseBlocks = false } = options;
    const pointCount = points.length / 3;
    const chunkCount = Math.ceil(pointCount / chunkPoints);
    const ahead = 4 * this.size;
    const ours = new Array<number>(this.size).fill(0); // chunk requests in flight per slot
    let issued = 0;
    let consumed = 0;
    let failed = false;
    let consuming: Promise<void> = Promise.resolve();
    const spare: ArrayBuffer[] = []; // consumed blocks' buffers (reuseBlocks)
    return new Promise<void>((resolve, reject) => {
      const fail = (error: unknown) => {
        if (failed) return;
        failed = true;
        this.settledListeners.delete(pump);
        this.bindFailures.delete(fail);
        this.cancelAll('binding failed');
        reject(error);
      };
      this.bindFailures.add(fail);
      // Only this step of the chain refers to the block, so it is garbage once consumed (for
      // 1M × 200 holding every block would be 800 MB of float32).
      const take = (chunk: BindBlock<W>) => {
        consuming = consuming
          .then(async () => {
            if (failed) return;
            await consume?.(chunk);
            const buffer = chunk.weights.buffer;
            // Kept only for a chunk still to be issued, so no block outlives the binding here.
            if (reuseBlocks && buffer instanceof ArrayBuffer && buffer.byteLength > 0 && spare.length < chunkCount - issued) spare.push(buffer);
            consumed++;
            onProgress?.(consumed / chunkCount);
            if (consumed === chunkCount) {
              this.settledListeners.delete(pump);
              this.bindFailures.delete(fail);
              resolve();
            } else pump();
          })
          .catch(fail);
      };
      // Issues chunks to every slot that has room and runs nothing else.
      const pump = () => {
        for (let slot = 0; slot < this.size && !failed; slot++) {
          while (issued < chunkCount && issued - consumed < ahead && ours[slot] < BIND_QUEUE_DEPTH && this.pendingOn(slot) === ours[slot]) {
            const first = issued++ * chunkPoints;
            const count = Math.min(chunkPoints, pointCount - first);
            ours[slot]++;
            const into = spare.pop();
            const payload = { points: points.slice(3 * first, 3 * (first + count)), cageVertices: cageVertices.slice(), cageTriangles: cageTriangles.slice(), order, output: output?.(first), ...(store ? { store } : {}), ...(rowOrder ? { rowOrder: rowOrder.slice() } : {}), ...(into ? { into } : {}) };
            this.request(kind, payload, { slot }).then(
              (weights) => {
                ours[slot]--;
                pump();
                // The store asked for decides the block type (float16 → Uint16Array), which W states.
                take({ firstPoint: first, pointCount: count, weights: weights as W });
              },
              fail,
            );
          }
        }
      };
      if (chunkCount === 0) {
        this.bindFailures.delete(fail);
        return resolve();
      }
      this.settledListeners.add(pump); // a slot that was busy with something else may be free now
      pump();
    });
  }

  /** Loads the core in every worker and warms `kind`'s kernel there (an empty bind each), so later timings leave start-up out. */
  async warmUp(kind: CoordinateKind = 'mvc'): Promise<void> {
    // Arrays of its own for each request: the first one's are transferred as it is posted.
    const none = () => ({ points: new Float64Array(0), cageVertices: new Float64Array(0), cageTriangles: new Int32Array(0) });
    await Promise.all(Array.from({ length: this.size }, (_, slot) => this.request(kind, none(), { slot })));
  }

  /** Stops everything in flight: the workers are terminated and replaced on next use. */
  cancelAll(reason: string): void {
    for (let i = 0; i < this.size; i++) this.retire(i, new CancelledError(reason));
    for (const fail of [...this.bindFailures]) fail(new CancelledError(reason));
  }

  dispose(): void {
    this.cancelAll('closed');
  }

  /** The wasm heap of each live worker, as its last reply reported it (a stopped worker's is gone). */
  workerHeapBytes(): number[] {
    return this.slots.flatMap((slot) => (slot ? [slot.heapBytes] : []));
  }

  /** How many requests are in flight. */
  get busy(): number {
    return this.slots.reduce((n, s) => n + (s?.pending.size ?? 0), 0);
  }

  /** Requests in flight on one slot. */
  private pendingOn(index: number): number {
    return this.slots[index]?.pending.size ?? 0;
  }

  private slot(index: number): Slot {
    const existing = this.slots[index];
    if (existing) return existing;
    const slot: Slot = { worker: this.createWorker(), pending: new Map(), heapBytes: 0 };
    slot.worker.onmessage = (event) => this.receive(index, slot, event.data);
    slot.worker.onerror = (event) => {
      event.preventDefault();
      this.died(index, slot, event.message || 'the worker stopped unexpectedly');
    };
    slot.worker.onmessageerror = () => this.died(index, slot, 'a message from the worker could not be read');
    this.slots[index] = slot;
    return slot;
  }

  private receive(index: number, slot: Slot, reply: CoreReply) {
    if (reply.type !== 'error' && reply.heapBytes !== undefined) slot.heapBytes = reply.heapBytes;
    const pending = slot.pending.get(reply.id);
    if (!pending) return;
    if (reply.type === 'progress') {
      pending.onProgress?.(reply.progress);
      return;
    }
    slot.pending.delete(reply.id);
    if (pending.release) slot.releaseWhenIdle = true;
    if (reply.type === 'result') {
      pending.resolve(reply.value);
      this.recycleIfLarge(index, slot);
    } else if (reply.fatal) {
      pending.reject(new WorkerCrashError(reply.message));
      this.died(index, slot, reply.message);
    } else {
      const error = new Error(reply.message);
      error.name = reply.name;
      pending.reject(error);
      this.recycleIfLarge(index, slot);
    }
    for (const listener of [...this.settledListeners]) listener();
  }

  /**
   * A wasm heap never shrinks: a worker that grew past RECYCLE_HEAP_BYTES (a cage generated or
   * checked for a million-vertex mesh takes 0.5–0.7 GB) is stopped once idle, and the next
   * request starts a fresh one, so the memory is not held through the binding that follows;
   * so is one that answered a request with `release` (Slot.releaseWhenIdle).
   */
  private recycleIfLarge(index: number, slot: Slot) {
    if ((!slot.releaseWhenIdle && slot.heapBytes <= RECYCLE_HEAP_BYTES) || slot.pending.size > 0 || this.slots[index] !== slot) return;
    this.slots[index] = null;
    slot.worker.terminate();
  }

  private died(index: number, slot: Slot, reason: string) {
    if (this.slots[index] !== slot) return;
    this.retire(index, new WorkerCrashError('the computation worker failed: ' + reason));
    this.onWorkerDied?.(reason);
  }

  private retire(index: number, error: Error) {
    const slot = this.slots[index];
    if (!slot) return;
    this.slots[index] = null;
    slot.worker.terminate();
    for (const pending of slot.pending.values()) pending.reject(error);
    slot.pending.clear();
  }
}

/** The most workers a pool is given by default (more cost memory and gain little: each holds a core heap). */
export const MAX_DEFAULT_WORKERS = 8;

/**
 * Workers for this machine: one per core, at least 1, at most MAX_DEFAULT_WORKERS. `cores`
 * defaults to the browser's navigator.hardwareConcurrency (2 where it is unknown); Node passes
 * os.availableParallelism().
 */
export function defaultPoolSize(cores?: number): number {
  cores ??= (globalThis as { navigator?: { hardwareConcurrency?: number } }).navigator?.hardwareConcurrency || 2;
  return Math.max(1, Math.min(MAX_DEFAULT_WORKERS, Math.floor(cores)));
}
