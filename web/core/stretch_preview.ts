// Frames of a moving stretch slider as a scale of the mesh shown when the slider started.
//
// The stretch displays the cage as d(S) = b + S · (pose − b) (animation/cage_stretch.ts, S
// diagonal, b the rest cage's barycentre). With mean value coordinates the mesh is Σ_i w_i(x) d_i
// with Σ_i w_i = 1 (partition of unity, per point x), so for any two stretches S₀ and S
//     mesh(d(S)) = b + S S₀⁻¹ · (mesh(d(S₀)) − b),
// one multiply-add per coordinate instead of a pass over the weights. It needs exact weights: a
// compact store's rounding (weight_store.ts) makes the two sides differ by about that store's
// own error for the stretch's displacement (tests/unit/stretch_preview.test.ts measures it), and
// the slider's release runs the full frame, so every resting state is exactly W · cage. Green
// coordinates are not affine in the cage (their ψ terms follow the faces' normals): none of this.
//
// Memory: a copy of the mesh (12·N bytes) and the out positions (12·N), allocated on the first
// slider move of a scene and kept; frames allocate nothing.
import type { Stretch } from './animation/cage_stretch';

export class StretchPreview {
  private base: Float32Array | null = null;
  private out: Float32Array | null = null;
  private readonly from: Stretch = [1, 1, 1];
  private active = false;

  /** Whether a preview is under way (a base was taken since the last end()). */
  get started(): boolean {
    return this.active;
  }

  /**
   * Takes the mesh shown now as the base, with the stretch it was computed for.
   * @param mesh     N×3 positions (copied)
   * @param stretch  the stretch S₀ of that mesh
   */
  begin(mesh: Float32Array, stretch: ArrayLike<number>): void {
    if (!this.base || this.base.length !== mesh.length) {
      this.base = new Float32Array(mesh.length);
      this.out = new Float32Array(mesh.length);
    }
    this.base.set(mesh);
    for (let k = 0; k < 3; k++) this.from[k] = stretch[k];
    this.active = true;
  }

  /** The mesh for stretch S: b + S S₀⁻¹ (base − b), per axis (an axis with the base's factor is copied). Overwritten by the next call. */
  frame(stretch: Readonly<Stretch>, barycentre: Readonly<[number, number, number]>): Float32Array {
    const base = this.base, out = this.out;
    if (!this.active || !base || !out) throw new Error('StretchPreview.frame before begin');
    for (let k = 0; k < 3; k++) {
      const ratio = stretch[k] / this.from[k], b = barycentre[k];
      if (ratio === 1) for (let i = k; i < base.length; i += 3) out[i] = base[i];
      else for (let i = k; i < base.length; i += 3) out[i] = b + ratio * (base[i] - b);
    }
    return out;
  }

  /** The preview ended (the slider was released, or anything else changed). */
  end(): void {
    this.active = false;
  }
}
