// Loading for the CLI: the wasm core from disk (emcc 3.1.6 cannot fetch it itself in Node 20)
// and mesh files with readable one-line errors.
import { readFileSync, statSync } from 'node:fs';
import { basename } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadCoreModule, type CoreModule } from '../core/wasm_module';
import { readMeshFile } from '../core/parse_mesh';
import type { ParsedMesh } from '../core/mesh_types';

export const WASM_PATH = fileURLToPath(new URL('../core/generated/cagedeform_core.wasm', import.meta.url));

/** An error to print as one line, exiting with status 1. */
export class CliError extends Error {}

let loaded: Promise<CoreModule> | undefined;

/** The core, instantiated once per process. */
export function loadNodeCore(): Promise<CoreModule> {
  loaded ??= loadUncached();
  return loaded;
}

async function loadUncached(): Promise<CoreModule> {
  let bytes: Buffer;
  try {
    bytes = readFileSync(WASM_PATH);
  } catch {
    throw new CliError(`the wasm core is not built (${WASM_PATH} is missing): run npm run build:wasm`);
  }
  return loadCoreModule({ wasmBinary: bytes });
}

/** Reads bytes with a one-line error naming the file. */
export function readBytes(path: string): Uint8Array {
  let bytes: Buffer;
  try {
    if (statSync(path).isDirectory()) throw new CliError(`${path} is a directory, not a mesh file`);
    bytes = readFileSync(path);
  } catch (error) {
    if (error instanceof CliError) throw error;
    throw new CliError(`cannot read ${path}: ${(error as NodeJS.ErrnoException).code ?? String(error)}`);
  }
  return new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength);
}

/** Reads a mesh file of any supported format (glTF included) with a one-line error. */
export async function readMesh(path: string): Promise<ParsedMesh> {
  const bytes = readBytes(path);
  try {
    return await readMeshFile(basename(path), bytes);
  } catch (error) {
    throw new CliError(error instanceof Error ? error.message : String(error));
  }
}
