// One affine edit of the cage in progress (a modal G/R/S or a gizmo drag): from the positions at
// its start, each update writes v' = P + M (v − P) + t for the selection and its soft
// neighbours, spreads it (edit_spread.ts: falloff weights, mirror partners) and shows it; it ends
// committed (one undo step) or cancelled (the pose put back bit for bit from its snapshot).
import type { PoseSnapshot } from '../cage_pose';
import type { Deformer } from '../deformer';
import type { PoseEditor } from '../pose_editor';
import type { EditSpread } from './edit_spread';
import { applyAffine, type Affine } from './modal_transform';

export class AffineEdit {
  readonly source: Float64Array;
  readonly before: PoseSnapshot;
  readonly pivot: Float64Array;

  constructor(
    private readonly deformer: Deformer,
    public spread: EditSpread,
    pivot: ArrayLike<number>,
  ) {
    this.source = deformer.pose.display.slice();
    this.before = deformer.pose.snapshot();
    this.pivot = Float64Array.from(pivot);
    deformer.beginDrag(spread.indices);
  }

  /** Shows the edit with this map. Allocates nothing. */
  apply(affine: Affine): void {
    const spread = this.spread;
    applyAffine(this.source, spread.transformed, this.pivot, affine, spread.out);
    spread.finish(this.source);
    this.deformer.pose.setDisplayedMany(spread.indices, spread.out);
    this.deformer.dragged();
  }

  /** Another set of vertices (the soft radius changed): the old ones go back first. */
  respread(spread: EditSpread): void {
    this.deformer.pose.restore(this.before);
    this.deformer.endDrag();
    this.spread = spread;
    this.deformer.beginDrag(spread.indices);
  }

  /** Ends the edit as one undo step; false when nothing moved. */
  commit(editor: PoseEditor, label: string): boolean {
    this.deformer.endDrag();
    return editor.recordPose(label, this.before);
  }

  /** Ends the edit with the pose exactly as it was. */
  cancel(): void {
    this.deformer.pose.restore(this.before);
    this.deformer.endDrag();
  }
}
