// The CLI's core worker: the same request loop as the page's workers (web/core/core_worker_loop.ts),
// on a scope built from Node's worker_threads port, with the wasm read from disk.
import { parentPort } from 'node:worker_threads';
import { serveCoreRequests, type WorkerScope } from '../core/core_worker_loop';
import type { CoreRequest } from '../core/worker_protocol';
import { loadNodeCore } from './node_core';

const port = parentPort!;
const scope: WorkerScope = {
  onmessage: null,
  postMessage: (message, transfer) => port.postMessage(message, transfer),
  close: () => process.exit(1),
};
port.on('message', (data: CoreRequest) => scope.onmessage?.({ data }));
serveCoreRequests(scope, loadNodeCore);
