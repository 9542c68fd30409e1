// One worker thread of the CLI's bind pool: loads the wasm core and computes weight chunks
// (MVC weights or Green coordinates, as each message asks).
import { parentPort } from 'node:worker_threads';
import { readFileSync } from 'node:fs';
import { loadCoreModule } from '../core/wasm_module';
import { computeWeights } from '../core/mvc';
import { computeGreenCoordinates } from '../core/green';
import type { CoordinateKind } from '../core/coordinate_kind';
import { WASM_PATH } from './node_core';

const core = await loadCoreModule({ wasmBinary: readFileSync(WASM_PATH) });
parentPort!.postMessage({ ready: true });

parentPort!.on('message', (m: { points: Float64Array; cageVertices: Float64Array; cageTriangles: Int32Array; kind: CoordinateKind }) => {
  try {
    const kernel = m.kind === 'green' ? computeGreenCoordinates : computeWeights;
    const weights = kernel(core, m.points, m.cageVertices, m.cageTriangles);
    parentPort!.postMessage({ weights }, [weights.buffer as ArrayBuffer]);
  } catch (error) {
    parentPort!.postMessage({ error: error instanceof Error ? error.message : String(error) });
  }
});
