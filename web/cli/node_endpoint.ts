// The endpoint adapter that lets the core worker pool (web/core/worker_pool.ts) drive a Node
// worker_threads Worker as it drives a browser Worker: message, error and exit events become
// the onmessage / onerror / onmessageerror handlers the pool sets. The worker runs the bundled
// module (worker_bundle.ts): started at once when the kept bundle is current, else a moment
// after the endpoint is made (messages posted before then are queued and sent in order).
import { Worker } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { CoreWorkerPool, defaultPoolSize, type CoreEndpoint } from '../core/worker_pool';
import type { CoreReply, CoreRequest } from '../core/worker_protocol';
import { coreWorkerModule, currentCoreWorkerModule } from './worker_bundle';

export function nodeCoreEndpoint(): CoreEndpoint {
  let worker: Worker | null = null;
  let terminated = false;
  const queued: [CoreRequest, ArrayBuffer[]][] = [];
  const endpoint: CoreEndpoint = {
    postMessage: (message, transfer) => {
      if (worker) worker.postMessage(message, transfer);
      else queued.push([message, transfer]);
    },
    onmessage: null,
    onerror: null,
    onmessageerror: null,
    terminate: () => {
      terminated = true;
      void worker?.terminate();
    },
  };
  const fail = (message: string) => endpoint.onerror?.({ message, preventDefault() {} });
  const start = (module: URL) => {
    if (terminated) return;
    const started = new Worker(module);
    started.on('message', (data: CoreReply) => endpoint.onmessage?.({ data }));
    started.on('error', (error: Error) => fail(error.message));
    started.on('messageerror', (error) => endpoint.onmessageerror?.(error));
    started.on('exit', (code) => {
      if (!terminated) fail(`the worker exited with code ${code}`);
    });
    worker = started;
    for (const [message, transfer] of queued.splice(0)) started.postMessage(message, transfer);
  };
  // Synchronously when possible: the caller may go on to a long synchronous step (parsing the
  // mesh), and the worker should start meanwhile, not after it.
  const current = currentCoreWorkerModule();
  if (current) start(current);
  else coreWorkerModule().then(start, (error: Error) => fail('the worker could not be built: ' + error.message));
  return endpoint;
}

/** The core worker pool on `size` Node worker threads (one per core by default); dispose() it to let the process exit. */
export function nodeCorePool(size = defaultPoolSize(availableParallelism())): CoreWorkerPool {
  return new CoreWorkerPool(nodeCoreEndpoint, size);
}
