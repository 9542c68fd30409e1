// Which cage vertices one edit moves, and how the edit's own result is spread to them (pure).
// An edit (a drag, a gizmo drag, a modal G/R/S) computes T(p_v) for the selection and, with soft
// selection, for the vertices within the radius (soft_selection.ts: p'_v = p_v + w(v)(T(p_v) − p_v));
// with mirror editing on, the partners of all of those follow by the mirrored displacement
// (mirror.ts). The order of `indices`: selection, soft neighbours, mirror partners.
import { applyMirror, mirrorSpread, type MirrorPairs, type MirrorSpread } from './mirror';
import { blendByWeight, softWeights, type Falloff } from './soft_selection';

export interface SpreadOptions {
  /** Soft-selection radius; 0 = off. */
  radius: number;
  falloff: Falloff;
  /** Mirror pairs of the cage, or null (mirror off). */
  pairs: MirrorPairs | null;
}

export class EditSpread {
  /** Every vertex the edit writes, in out's order. */
  readonly indices: Int32Array;
  /** The first part of `indices`: the vertices the edit's transform is applied to. */
  readonly transformed: Int32Array;
  readonly weights: Float64Array;
  /** Scratch for the results: out[3i..3i+2] for indices[i]. */
  readonly out: Float64Array;
  private readonly mirror: MirrorSpread;
  private readonly axis: 0 | 1 | 2;
  /** Distinct selected vertices (the first of `indices`). */
  readonly selectedCount: number;

  /**
   * @param source  #V×3 displayed positions at the start of the edit
   * @param selection  the vertices the user edits (weight 1)
   */
  constructor(source: ArrayLike<number>, selection: ArrayLike<number>, readonly options: SpreadOptions) {
    const soft = softWeights(source, selection, options.radius, options.falloff);
    this.weights = soft.weights;
    this.selectedCount = soft.selected;
    this.mirror = mirrorSpread(soft.indices, options.pairs);
    this.axis = options.pairs?.axis ?? 0;
    this.indices = this.mirror.indices;
    this.transformed = this.indices.subarray(0, soft.indices.length);
    this.out = new Float64Array(3 * this.indices.length);
  }

  /** How many vertices mirror editing added. */
  get mirrored(): number {
    return this.indices.length - this.transformed.length;
  }

  /** How many soft-selection neighbours the edit moves besides the selection. */
  get softCount(): number {
    return this.transformed.length - this.selectedCount;
  }

  /**
   * out[0 .. 3·transformed.length) holds T(p_v); weights and mirrors it into the rest of out.
   * Allocates nothing.
   */
  finish(source: ArrayLike<number>): Float64Array {
    blendByWeight(source, this.transformed, this.weights, this.out);
    if (this.options.pairs) applyMirror(source, this.mirror, this.axis, this.out);
    return this.out;
  }
}
