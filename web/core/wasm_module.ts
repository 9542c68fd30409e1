// Loads the Emscripten-built core. The browser and workers fetch the .wasm next to the
// module (Vite rewrites its URL); Node passes the bytes in, since emcc 3.1.6's own Node
// loading breaks on Node 20.
//
// Two builds (wasm/build.sh): the one-thread core, and the threaded core (-pthread), whose
// heap is a shared WebAssembly.Memory and whose per-frame passes (common/parallel_for.h) split
// across Emscripten pthreads. `threads` > 1 asks for the threaded one; it is loaded only where
// the page is cross-origin isolated (SharedArrayBuffer exists), else the one-thread core is.
// With a shared heap, memory growth replaces HEAPU8's buffer without detaching the old one:
// code that caches heap views compares `view.buffer !== core.HEAPU8.buffer` (wasm_heap.ts
// heapViews), never `byteLength === 0`. TextDecoder and Blob refuse views of shared memory:
// copy (slice) first.
import createCoreModule from './generated/cagedeform_core.mjs';

/** The exported C functions (see wasm/bindings/*.cpp) plus the heap views. */
export interface CoreModule {
  HEAPU8: Uint8Array;
  HEAP32: Int32Array;
  HEAPF32: Float32Array;
  HEAPF64: Float64Array;
  _malloc(bytes: number): number;
  _free(pointer: number): void;
  [exported: `_cd_${string}`]: (...args: number[]) => number;
}

export interface LoadOptions {
  /** The .wasm bytes; required in Node, optional in the browser. */
  wasmBinary?: Uint8Array | ArrayBuffer;
  /** Threads for the per-frame passes, the caller's included (worker_pool.ts defaultPoolSize); default 1. */
  threads?: number;
}

export async function loadCoreModule(options: LoadOptions = {}): Promise<CoreModule> {
  const threads = Math.floor(options.threads ?? 1);
  if (threads > 1 && !options.wasmBinary && sharedMemoryAvailable()) {
    try {
      return await loadThreadedCore(threads);
    } catch (error) {
      console.warn('cagedeform: the threaded core did not load; using one thread', error);
    }
  }
  const settings: Record<string, unknown> = {};
  if (options.wasmBinary) settings.wasmBinary = options.wasmBinary;
  return (await createCoreModule(settings)) as CoreModule;
}

/** Threads the core's per-frame passes use (1 for the one-thread build). */
export function coreThreadCount(core: CoreModule): number {
  return core._cd_thread_count();
}

/** Whether this context may share memory with workers (cross-origin isolated, SharedArrayBuffer defined). */
export function sharedMemoryAvailable(): boolean {
  return (globalThis as { crossOriginIsolated?: boolean }).crossOriginIsolated === true && typeof SharedArrayBuffer === 'function';
}

// The threaded glue, its .wasm and its pthread worker script are copied as they are (Vite emits
// each `new URL(literal, import.meta.url)` as an asset; vite.config.ts never inlines them): the
// glue is imported by URL here and again by each pthread worker (mainScriptUrlOrBlob).
async function loadThreadedCore(threads: number): Promise<CoreModule> {
  const glue = new URL('./generated/cagedeform_core_threads.mjs', import.meta.url).href;
  const wasm = new URL('./generated/cagedeform_core_threads.wasm', import.meta.url).href;
  const worker = new URL('./generated/cagedeform_core_threads.worker.js', import.meta.url).href;
  const { default: create } = (await import(/* @vite-ignore */ glue)) as { default: (settings: object) => Promise<CoreModule> };
  const core = await create({
    threadWorkers: threads - 1,
    mainScriptUrlOrBlob: glue,
    locateFile: (file: string) => (file.endsWith('.wasm') ? wasm : worker),
  });
  core._cd_set_thread_count(threads);
  return core;
}
