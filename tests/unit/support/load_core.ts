// Loads the same wasm module the browser uses, in Node, from web/core/generated/.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { loadCoreModule, type CoreModule } from '../../../web/core/wasm_module';

let cached: Promise<CoreModule> | undefined;

export function loadCoreForTests(): Promise<CoreModule> {
  const wasmPath = fileURLToPath(new URL('../../../web/core/generated/cagedeform_core.wasm', import.meta.url));
  cached ??= loadCoreModule({ wasmBinary: readFileSync(wasmPath) });
  return cached;
}

export function fixturePath(name: string): string {
  return fileURLToPath(new URL('../../fixtures/' + name, import.meta.url));
}
