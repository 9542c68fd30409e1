// Worker-thread entry for the CLI's core workers: registers tsx's loader in this thread (loaders
// registered in the main thread do not reach workers on Node 20), then runs the TypeScript worker.
import { register } from 'tsx/esm/api';

register();
await import('./core_worker_node.ts');
