// The CLI's core worker: the same request loop as the page's workers (web/core/core_worker_loop.ts),
// on a scope built from Node's worker_threads port, with the wasm read from disk. Outputs are
// file descriptors of this process (threads share them), so a worker writes its rows into the
// command's output file at their offset and the main thread never touches them.
import { write } from 'node:fs';
import { parentPort } from 'node:worker_threads';
import { serveCoreRequests, type WorkerScope } from '../core/core_worker_loop';
import type { CoreRequest } from '../core/worker_protocol';
import { loadNodeCore } from './node_core';

const port = parentPort!;
const scope: WorkerScope = {
  onmessage: null,
  postMessage: (message, transfer) => port.postMessage(message, transfer),
  close: () => process.exit(1),
  writeOutput: async (fd, bytes, byteOffset) => {
    for (let done = 0; done < bytes.length; ) done += await writeAt(fd, bytes.subarray(done), byteOffset + done);
  },
};

/** fs.write at a position, on libuv's thread pool; resolves to the bytes written. */
function writeAt(fd: number, bytes: Uint8Array, position: number): Promise<number> {
  return new Promise((resolve, reject) => write(fd, bytes, 0, bytes.length, position, (error, written) => (error ? reject(error) : resolve(written))));
}
port.on('message', (data: CoreRequest) => scope.onmessage?.({ data }));
serveCoreRequests(scope, loadNodeCore);
