// Types for the Emscripten output of wasm/build.sh (web/core/generated/, not committed).
declare module '*/generated/cagedeform_core.mjs' {
  const createCoreModule: (options?: Record<string, unknown>) => Promise<unknown>;
  export default createCoreModule;
}
