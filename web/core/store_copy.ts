// What a copy of a deformation elsewhere (the GPU, web/app/gpu_frames.ts) needs to evaluate its
// full frames the same way, for every coordinate type and store:
//
//     out_p = rest_p + Σ_r value_r(p) · vector_r(cage)
//
// over R rows (MVC: one per cage vertex, vector = v'_r − v_r; Green: φ rows the same, then one
// ψ row per cage face, vector = s_t n'_t − n_t, green_face_terms.ts). The rows lie in the
// store's own format (weight_store.ts): fixed16 codes and scales, or float rows (float32, or
// the 16-bit codes of wasm/src/mvc/float16_weights.h) in one or two blocks, each with a factor
// its decoded values are multiplied by (Green's float16 ψ rows: psiScale, else 1).
// The views are of the wasm heap: copy them before the next allocation in the core.

/** The rows as stored. */
export type StoredRows =
  | {
      kind: 'fixed16';
      /** codes[q · 2N + 2p + j] is store row 2q + j at point p (fixed16_rows.ts). */
      codes: Int16Array;
      /** scales[b · R + r]: store row r's scale in point block b. */
      scales: Float32Array;
      /** Store row → the owner's row (null: the same). */
      order: Int32Array | null;
    }
  | {
      kind: 'float32' | 'float16';
      /** Consecutive blocks of rows × N values (block row i, point p at values[i · N + p]), in row order. */
      blocks: { values: Float32Array | Uint16Array; rows: number; factor: number }[];
    };

export interface StoreCopy {
  /** N×3 rest positions as the CPU frames start from them (float32). */
  rest: Float32Array;
  /** R, the number of rows (vectors). */
  rowCount: number;
  rows: StoredRows;
  /** Writes row r's vector for `cage` (C×3) at into[3r..3r+2] (R×3, owner's row order); allocates nothing. */
  rowVectors(cage: Float64Array, into: Float64Array): void;
}

/** row r's vector for the MVC rows (and Green's φ rows): cage_r − restCage_r. */
export function cageDisplacements(cage: Float64Array, restCage: Float64Array, into: Float64Array): void {
  for (let i = 0; i < restCage.length; i++) into[i] = cage[i] - restCage[i];
}
