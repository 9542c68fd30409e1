// The browser's core worker: the shared request loop (core_worker_loop.ts) on the dedicated
// worker's own scope; the wasm is fetched next to the module.
import { loadCoreModule } from './wasm_module';
import { serveCoreRequests, type WorkerScope } from './core_worker_loop';

serveCoreRequests(globalThis as unknown as WorkerScope, () => loadCoreModule());
