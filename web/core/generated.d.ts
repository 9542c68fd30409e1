// Types for the Emscripten output of wasm/build.sh (web/core/generated/, not committed).
declare module '*/generated/cagedeform_core.mjs' {
  const createCoreModule: (options?: Record<string, unknown>) => Promise<unknown>;
  export default createCoreModule;
}

// draco3dgltf ships no types; the reader uses its decoder module (gltf_io.ts).
declare module 'draco3dgltf' {
  export function createDecoderModule(options?: Record<string, unknown>): Promise<unknown>;
  export function createEncoderModule(options?: Record<string, unknown>): Promise<unknown>;
  const draco: { createDecoderModule: typeof createDecoderModule; createEncoderModule: typeof createEncoderModule };
  export default draco;
}
