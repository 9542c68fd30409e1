// Loads the Emscripten-built core. The browser and workers fetch the .wasm next to the
// module (Vite rewrites its URL); Node passes the bytes in, since emcc 3.1.6's own Node
// loading breaks on Node 20.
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
}

export async function loadCoreModule(options: LoadOptions = {}): Promise<CoreModule> {
  const settings: Record<string, unknown> = {};
  if (options.wasmBinary) settings.wasmBinary = options.wasmBinary;
  return (await createCoreModule(settings)) as CoreModule;
}
