// The endpoint adapter that lets the core worker pool (web/core/worker_pool.ts) drive a Node
// worker_threads Worker as it drives a browser Worker: message, error and exit events become
// the onmessage / onerror / onmessageerror handlers the pool sets.
import { Worker } from 'node:worker_threads';
import { fileURLToPath } from 'node:url';
import { CoreWorkerPool, type CoreEndpoint } from '../core/worker_pool';
import type { CoreReply } from '../core/worker_protocol';

const ENTRY = fileURLToPath(new URL('./core_worker_entry.mjs', import.meta.url));

export function nodeCoreEndpoint(): CoreEndpoint {
  const worker = new Worker(ENTRY);
  let terminated = false;
  const endpoint: CoreEndpoint = {
    postMessage: (message, transfer) => worker.postMessage(message, transfer),
    onmessage: null,
    onerror: null,
    onmessageerror: null,
    terminate: () => {
      terminated = true;
      void worker.terminate();
    },
  };
  const fail = (message: string) => endpoint.onerror?.({ message, preventDefault() {} });
  worker.on('message', (data: CoreReply) => endpoint.onmessage?.({ data }));
  worker.on('error', (error: Error) => fail(error.message));
  worker.on('messageerror', (error) => endpoint.onmessageerror?.(error));
  worker.on('exit', (code) => {
    if (!terminated) fail(`the worker exited with code ${code}`);
  });
  return endpoint;
}

/** The core worker pool on `size` Node worker threads; dispose() it to let the process exit. */
export function nodeCorePool(size: number): CoreWorkerPool {
  return new CoreWorkerPool(nodeCoreEndpoint, size);
}
