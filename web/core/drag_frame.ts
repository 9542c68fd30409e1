// The bookkeeping the interpolators' frames share (Interpolator, GreenFixed16Interpolator):
// which cage the out block holds, the cage a drag began from (the base block's, `snapshot`),
// and the distinct vertices of a moved() frame. Allocates once (three C-sized arrays); frames
// allocate nothing.
import { sameValues } from './same_values';

export class DragFrame {
  /** The cage the out block holds (when `showsOut`): after a moved() frame, the snapshot with the moved vertices moved. */
  readonly outCage: Float64Array;
  /** The cage at beginMoved. */
  readonly snapshot: Float64Array;
  /** This moved() frame's distinct vertices, in the order first given (the first `count` of collect). */
  readonly moved: Int32Array;
  private readonly seen: Uint8Array;
  private outValid = false;
  private snapshotValid = false;

  constructor(readonly cageVertexCount: number) {
    this.outCage = new Float64Array(3 * cageVertexCount);
    this.snapshot = new Float64Array(3 * cageVertexCount);
    this.moved = new Int32Array(cageVertexCount);
    this.seen = new Uint8Array(cageVertexCount);
  }

  /** New coordinates arrived: neither the out block nor a drag's base is current. */
  invalidate(): void {
    this.outValid = false;
    this.snapshotValid = false;
  }

  /** The out block now holds the positions for `cage` (a full frame). */
  shown(cage: Float64Array): void {
    this.outCage.set(cage);
    this.outValid = true;
  }

  /** Whether the out block holds exactly the positions for `cage`. */
  shows(cage: Float64Array): boolean {
    return this.outValid && sameValues(this.outCage, cage);
  }

  /** A drag begins from `cage` (the out block, for that cage, became the base). */
  began(cage: Float64Array): void {
    this.snapshot.set(cage);
    this.snapshotValid = true;
  }

  get dragging(): boolean {
    return this.snapshotValid;
  }

  /**
   * Starts a moved() frame: every index is checked before anything changes, the distinct ones
   * go to `moved` (repeats count once), and outCage becomes the snapshot with them where `cage`
   * has them — what the out block holds once the frame is computed.
   * @returns how many distinct vertices moved
   * @throws RangeError for an index outside 0..C−1 (the frame and the state stay as they were)
   */
  collect(indices: Int32Array, cage: Float64Array): number {
    const c = this.cageVertexCount;
    for (let j = 0; j < indices.length; j++) {
      const v = indices[j];
      if (!(v >= 0 && v < c)) throw new RangeError(`cage vertex index ${v} is outside 0..${c - 1}`);
    }
    this.outCage.set(this.snapshot);
    let count = 0;
    for (let j = 0; j < indices.length; j++) {
      const v = indices[j];
      if (this.seen[v]) continue;
      this.seen[v] = 1;
      this.moved[count++] = v;
      for (let k = 0; k < 3; k++) this.outCage[3 * v + k] = cage[3 * v + k];
    }
    for (let j = 0; j < count; j++) this.seen[this.moved[j]] = 0;
    this.outValid = true;
    return count;
  }
}
