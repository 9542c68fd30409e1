// The one message protocol between the page and the core workers (web/core/core.worker.ts).
// Requests carry `type` and `id`; every reply names the same id. Large arrays are
// transferred, never copied.
import type { ParsedMesh } from './mesh_types';
import type { CageCheckOptions, CageQuality, CageSettings, GeneratedCageResult } from './cage';
import type { PreparedCage } from './cage_checks';
import type { WeightStore } from './weight_store';
import type { CageContactReport } from './cage_edit/cage_contacts';
import type { ShrinkRegionRequest, ShrinkRegionResult } from './cage_edit/shrink_region';

/** What a cage check reports and a generated cage carries (one definition, in cage.ts). */
export type CageQualityReport = CageQuality;
export type GeneratedCage = GeneratedCageResult;

/**
 * How a bind result block is laid out: 'element-major' (block[row * pointCount + p], one row
 * per cage vertex, then per cage face for Green: what the interpolators take) or 'point-major'
 * (block[p * rows + row]: what the CLI writes to disk), so no transposing on the caller's thread.
 */
export type BlockOrder = 'element-major' | 'point-major';

/**
 * Where a worker writes a bind result itself instead of sending it back: `byteOffset` in the
 * output the runtime knows as `handle` (in Node, an open file descriptor). The reply is then an
 * empty block, so the caller's thread neither receives nor copies the rows. A worker whose
 * scope cannot write outputs (the browser's) answers with an error.
 */
export interface BlockOutput {
  handle: number;
  byteOffset: number;
}

export type CoreRequest =
  | { type: 'parse'; id: number; name: string; bytes: ArrayBuffer }
  /**
   * `store: 'float16'` (MVC, element-major) answers with the float16 store's codes instead of float32, `store: 'fixed16'`
   * (element-major, the points starting a scale block) with a chunk of the fixed16 store (weight_store.ts fixed16ChunkLayout),
   * its rows in `rowOrder` when given (the store's order, row_pairing.ts).
   * `into`: a buffer the caller is done with (an earlier block's, sent back), in which the block is laid and returned
   * when it is large enough, so no new memory is touched for it (the answer is then a view of its first bytes).
   */
  | { type: 'mvc'; id: number; points: Float64Array; cageVertices: Float64Array; cageTriangles: Int32Array; order?: BlockOrder; output?: BlockOutput; store?: WeightStore; rowOrder?: Int32Array; into?: ArrayBuffer }
  | { type: 'green'; id: number; points: Float64Array; cageVertices: Float64Array; cageTriangles: Int32Array; order?: BlockOrder; output?: BlockOutput; store?: 'float32' | 'fixed16'; rowOrder?: Int32Array; into?: ArrayBuffer }
  | { type: 'generateCage'; id: number; positions: Float64Array; triangles: Int32Array; settings: CageSettings; rateCageSide?: boolean }
  | {
      type: 'evaluateCage';
      id: number;
      meshPositions: Float64Array;
      meshTriangles: Int32Array;
      cagePositions: Float64Array;
      cageTriangles: Int32Array;
      /** Which half, and whether the generator's guarantees hold (cage.ts CageCheckOptions); absent: the whole check. */
      options?: CageCheckOptions;
    }
  /**
   * The live check of a cage being edited (cage_edit/cage_contacts.ts): the worker keeps the mesh
   * named `meshId`; send the mesh arrays when it answers MESH_NEEDED.
   */
  | { type: 'cageContacts'; id: number; meshId: number; meshPositions?: Float64Array; meshTriangles?: Int32Array; cagePositions: Float64Array; cageTriangles: Int32Array }
  /** Regenerate region's shrink-wrap of the movable vertices of an edited cage (cage_edit/shrink_region.ts). */
  | ({ type: 'shrinkRegion'; id: number } & ShrinkRegionRequest)
  /** A user's cage: checked (refused with the reason) and oriented outward. */
  | { type: 'prepareCage'; id: number; name: string; positions: Float64Array; triangles: Int32Array };

export type RequestType = CoreRequest['type'];

/** What each request type resolves to. */
export interface ResultOf {
  parse: ParsedMesh;
  /** MVC weights of the request's points, C rows, laid out as the request's `order` says (empty when written to an `output`). */
  mvc: Float32Array | Uint16Array | Int16Array;
  /** Green coordinates of the request's points, (C + T) rows: φ then ψ, laid out as `order` says (empty when written to an `output`). */
  green: Float32Array | Int16Array;
  generateCage: GeneratedCage;
  evaluateCage: CageQualityReport;
  prepareCage: PreparedCage;
  cageContacts: CageContactReport;
  shrinkRegion: ShrinkRegionResult;
}

export interface ProgressInfo {
  /** 0..1 */
  fraction: number;
  /** What is being done, e.g. 'voxelize'. */
  step?: string;
}

/**
 * Progress and result replies carry `heapBytes`, the size of the worker's wasm heap at that
 * moment: it only grows while the worker lives, and it is most of a worker's footprint, so the
 * page can report what its workers hold (web/app/memory_meter.ts).
 */
export type CoreReply =
  | { type: 'progress'; id: number; progress: ProgressInfo; heapBytes?: number }
  | { type: 'result'; id: number; value: unknown; heapBytes?: number }
  | { type: 'error'; id: number; name: string; message: string; fatal: boolean };

/** Buffers to transfer with a value, so large arrays move instead of being copied. */
export function transferablesOf(value: unknown): ArrayBuffer[] {
  const out = new Set<ArrayBuffer>();
  const visit = (v: unknown, depth: number) => {
    if (depth > 3 || v === null || typeof v !== 'object') return;
    if (ArrayBuffer.isView(v)) {
      if (v.buffer instanceof ArrayBuffer) out.add(v.buffer);
      return;
    }
    if (v instanceof ArrayBuffer) {
      out.add(v);
      return;
    }
    for (const item of Object.values(v)) visit(item, depth + 1);
  };
  visit(value, 0);
  return [...out];
}
