// The request loop of a core worker, for any runtime: loads the wasm core once, then answers
// protocol requests in order. A failure inside wasm (abort, out of memory) leaves the module
// unusable, so such errors are reported as fatal and the worker closes; the pool replaces it.
// The browser's entry is core.worker.ts, Node's web/cli/core_worker_node.ts.
import type { CoreModule } from './wasm_module';
import { handleRequest } from './core_handlers';
import { transferablesOf, type CoreReply, type CoreRequest } from './worker_protocol';

/** Progress messages at least this far apart, so the page is not flooded. */
const PROGRESS_INTERVAL_MS = 50;

/** Buffers kept for blocks written to an output: one per request that can be in flight on a worker (worker_pool.ts BIND_QUEUE_DEPTH). */
const SPARE_OUTPUT_BUFFERS = 2;

/** The parts of a worker's global scope the loop uses (a dedicated worker's, or an adapter's). */
export interface WorkerScope {
  onmessage: ((event: { data: CoreRequest }) => void) | null;
  postMessage(message: CoreReply, transfer: ArrayBuffer[]): void;
  close(): void;
  /**
   * Writes all of `bytes` at `byteOffset` of the output `handle` (worker_protocol.ts BlockOutput);
   * only where the runtime has outputs (Node). Asynchronous, so the next request computes while
   * the bytes go out; the request is answered once they are written.
   */
  writeOutput?(handle: number, bytes: Uint8Array, byteOffset: number): Promise<void>;
}

export function serveCoreRequests(scope: WorkerScope, loadCore: () => Promise<CoreModule>): void {
  let corePromise: Promise<CoreModule> | undefined;
  const post = (reply: CoreReply, transfer: ArrayBuffer[] = []) => scope.postMessage(reply, transfer);
  // A block written to an output stays here: its buffer takes the next such block, so a worker
  // does not touch fresh memory for every chunk (readInto in wasm_heap.ts).
  const spareOutputs: ArrayBuffer[] = [];
  scope.onmessage = async (event) => {
    let request = event.data;
    let lastProgress = 0;
    try {
      corePromise ??= loadCore();
      const core = await corePromise;
      const output = 'output' in request ? request.output : undefined;
      if (output && !scope.writeOutput) throw new Error('this worker cannot write to an output; ask for the block instead');
      if (output && (request.type === 'mvc' || request.type === 'green') && !request.into) request = { ...request, into: spareOutputs.pop() };
      const value = await handleRequest(core, request, (progress) => {
        const now = performance.now();
        if (now - lastProgress < PROGRESS_INTERVAL_MS && progress.fraction < 1) return;
        lastProgress = now;
        post({ type: 'progress', id: request.id, progress, heapBytes: core.HEAPU8.byteLength });
      });
      if (output && scope.writeOutput && value instanceof Float32Array) {
        await scope.writeOutput(output.handle, new Uint8Array(value.buffer, value.byteOffset, value.byteLength), output.byteOffset);
        if (value.buffer instanceof ArrayBuffer && spareOutputs.length < SPARE_OUTPUT_BUFFERS) spareOutputs.push(value.buffer);
        post({ type: 'result', id: request.id, value: new Float32Array(0), heapBytes: core.HEAPU8.byteLength });
        return;
      }
      post({ type: 'result', id: request.id, value, heapBytes: core.HEAPU8.byteLength }, transferablesOf(value));
    } catch (error) {
      const e = error instanceof Error ? error : new Error(String(error));
      // WebAssembly.RuntimeError (a trap) is recognized by name: the type lives in the DOM library.
      const fatal = e.name === 'RuntimeError' || /out of memory|abort/i.test(e.message);
      post({ type: 'error', id: request.id, name: e.name, message: e.message, fatal });
      if (fatal) scope.close();
    }
  };
}
