// One handler per request type of the worker protocol. Pure functions over a loaded core:
// the worker calls them, and so do Node tests and the CLI, without a worker.
import type { CoreModule } from './wasm_module';
import type { BlockOrder, CoreRequest, ProgressInfo, ResultOf } from './worker_protocol';
import { readMeshFile } from './parse_mesh';
import { computeWeights, computeWeights16, computeWeightsFixed16 } from './mvc';
import { computeGreenCoordinates, computeGreenCoordinatesFixed16 } from './green';
import { coordinateColumns, type CoordinateKind } from './coordinate_kind';
import { evaluateCage, generateCage } from './cage';
import { prepareCage } from './cage_checks';
import { checkCageContacts } from './cage_edit/cage_contacts';
import { shrinkRegion } from './cage_edit/shrink_region';
import { quantizeChunk } from './cage_kernel';
import type { WeightStore } from './weight_store';
import { warmUpKernel } from './kernel_warm_up';

/**
 * Points per wasm call when binding: at least the largest bind chunk (bind.ts MAX_BIND_CHUNK_POINTS), so a
 * chunk is one call whose element-major output is the block itself (no copy per cage row);
 * a larger request is sliced for progress.
 */
const BIND_SLICE_POINTS = 32768;

export type ProgressSink = (progress: ProgressInfo) => void;

/** How long a handler computes before yielding, so the worker still receives messages. */
const YIELD_INTERVAL_MS = 20;

export async function handleRequest(
  core: CoreModule,
  request: CoreRequest,
  progress: ProgressSink,
): Promise<ResultOf[CoreRequest['type']]> {
  switch (request.type) {
    case 'parse':
      return readMeshFile(request.name, new Uint8Array(request.bytes));
    // An empty request (CoreWorkerPool.warmUp) warms the kernel too: the CLI's workers then
    // have its optimized code while the command still reads the mesh, not in the first chunk.
    case 'mvc':
      warmUpKernel(core, 'mvc');
      return bindPoints(core, request.points, request.cageVertices, request.cageTriangles, progress, 'mvc', request.order, BIND_SLICE_POINTS, request.store, request.into, request.rowOrder);
    case 'green':
      warmUpKernel(core, 'green');
      return bindPoints(core, request.points, request.cageVertices, request.cageTriangles, progress, 'green', request.order, BIND_SLICE_POINTS, request.store, request.into, request.rowOrder);
    case 'generateCage':
      return generateCage(
        core, request.positions, request.triangles, request.settings,
        (step, fraction) => {
          progress({ step, fraction });
          return true;
        },
        request.rateCageSide,
      );
    case 'evaluateCage':
      return evaluateCage(core, request.meshPositions, request.meshTriangles, request.cagePositions, request.cageTriangles, request.options);
    case 'prepareCage':
      return prepareCage(core, request.name, request.positions, request.triangles);
    case 'cageContacts':
      return checkCageContacts(core, request);
    case 'shrinkRegion':
      return shrinkRegion(core, request, (fraction) => {
        progress({ step: 'shrink-wrap', fraction });
        return true;
      });
  }
}

/**
 * Weights of `points` against the cage, in slices so progress can be reported.
 * Returns the block for all the points, one row per cage vertex (MVC) or per cage vertex then
 * per cage face (Green, coordinate_kind.ts): block[row * pointCount + p] ('element-major') or
 * block[p * rows + row] ('point-major'). With `store` 'float16' (MVC, element-major) the block
 * holds the float16 store's codes, converted here in the worker, slice by slice; with 'fixed16'
 * (element-major, the points starting a scale block) it is a chunk of that store
 * (weight_store.ts fixed16ChunkLayout), quantized here. The block is laid in `into` when that
 * is large enough (a view of its start; wasm_heap.ts readInto).
 */
export async function bindPoints(
  core: CoreModule,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
  progress: ProgressSink,
  kind: CoordinateKind = 'mvc',
  order: BlockOrder = 'element-major',
  slicePoints = BIND_SLICE_POINTS,
  store: WeightStore = 'float32',
  into?: ArrayBuffer,
  rowOrder?: Int32Array,
): Promise<Float32Array | Uint16Array | Int16Array> {
  const pointCount = points.length / 3;
  const cageCount = coordinateColumns(kind, cageVertices.length / 3, cageTriangles.length / 3);
  const kernel = kind === 'green' ? computeGreenCoordinates : computeWeights;
  if (store === 'float16' && kind !== 'mvc') throw new RangeError('float16 blocks are made for MVC weights only');
  if (store !== 'float32' && order !== 'element-major') throw new RangeError(`${store} blocks are made element-major only`);
  if (rowOrder && store !== 'fixed16') throw new RangeError('a row order is for fixed16 chunks only');
  if (pointCount > 0 && pointCount <= slicePoints) {
    const block =
      store === 'float16' ? computeWeights16(core, points, cageVertices, cageTriangles, into)
      : store === 'fixed16' ? (kind === 'green' ? computeGreenCoordinatesFixed16 : computeWeightsFixed16)(core, points, cageVertices, cageTriangles, into, rowOrder)
      : kernel(core, points, cageVertices, cageTriangles, order, into);
    progress({ fraction: 1, step: 'bind' });
    return block;
  }
  if (store === 'fixed16') {
    // Slices in float32, quantized once at the end: a chunk's codes are row-major over all its points.
    const values = await bindPoints(core, points, cageVertices, cageTriangles, progress, kind, order, slicePoints, 'float32');
    return quantizeChunk(core, values as Float32Array, cageCount, pointCount, into, rowOrder);
  }
  const encode = store === 'float16';
  const values = pointCount * cageCount;
  const fits = into !== undefined && into.byteLength >= values * (encode ? 2 : 4);
  const block = encode ? (fits ? new Uint16Array(into, 0, values) : new Uint16Array(values)) : fits ? new Float32Array(into, 0, values) : new Float32Array(values);
  let lastYield = performance.now();
  for (let first = 0; first < pointCount; first += slicePoints) {
    if (performance.now() - lastYield > YIELD_INTERVAL_MS) {
      await nextTask();
      lastYield = performance.now();
    }
    const count = Math.min(slicePoints, pointCount - first);
    const part = points.subarray(3 * first, 3 * (first + count));
    const slice = encode ? computeWeights16(core, part, cageVertices, cageTriangles) : kernel(core, part, cageVertices, cageTriangles, order);
    if (order === 'point-major') {
      block.set(slice, first * cageCount); // the slice's rows are points first … first + count − 1
    } else {
      for (let c = 0; c < cageCount; c++) block.set(slice.subarray(c * count, (c + 1) * count), c * pointCount + first);
    }
    progress({ fraction: (first + count) / pointCount, step: 'bind' });
  }
  return block;
}

/**
 * Resolves on a later task (not a microtask), so queued messages and timers run first.
 * A MessageChannel round trip is used because nested setTimeout(0) is clamped to 4 ms.
 */
function nextTask(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    // onmessage works on browser and Node (>= 15) ports alike; Node's types only declare on().
    const port = channel.port1 as unknown as { onmessage: (() => void) | null; close(): void };
    port.onmessage = () => {
      port.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });
}
