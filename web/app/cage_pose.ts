// The cage's pose as the user edits it: free positions (drags) plus per-axis stretch factors
// about the rest cage's barycentre. What is displayed and deforms the mesh is
//   display = b + S · (pose − b),   S = diag(stretch), b = barycentre of the rest cage
// (the formula lives in web/core/animation/cage_stretch.ts, shared with keys, links and files).
// Keeping the two apart lets the sliders act on a posed cage and be set back to 1.
import { applyStretch, cageBarycentre, unstretchCoordinate, type Stretch } from '../core/animation/cage_stretch';

export type { Stretch };

export interface PoseSnapshot {
  pose: Float64Array;
  stretch: Stretch;
}

export class CagePose {
  readonly rest: Float64Array;
  readonly barycentre: [number, number, number];
  readonly pose: Float64Array;
  readonly display: Float64Array;
  stretch: Stretch = [1, 1, 1];

  constructor(rest: Float64Array) {
    this.rest = rest.slice();
    this.pose = rest.slice();
    this.display = rest.slice();
    this.barycentre = cageBarycentre(rest);
  }

  get vertexCount(): number {
    return this.rest.length / 3;
  }

  /** Recomputes every displayed position from pose and stretch. */
  updateDisplay(): void {
    applyStretch(this.pose, this.barycentre, this.stretch, this.display);
  }

  /**
   * Shows a displayed cage given as such (an animation frame): the stretch becomes `stretch`
   * and the pose the displayed positions unstretched. In place: allocates nothing.
   */
  showDisplayed(display: Float64Array, stretch: Readonly<Stretch>): void {
    for (let k = 0; k < 3; k++) this.stretch[k] = stretch[k];
    for (let i = 0; i < display.length; i++) this.pose[i] = unstretchCoordinate(display[i], i % 3, this.barycentre, this.stretch);
    this.updateDisplay();
  }

  /** Moves vertex `v` so that it is displayed at (x, y, z). */
  setDisplayed(v: number, x: number, y: number, z: number): void {
    this.display[3 * v] = x;
    this.display[3 * v + 1] = y;
    this.display[3 * v + 2] = z;
    this.pose[3 * v] = unstretchCoordinate(x, 0, this.barycentre, this.stretch);
    this.pose[3 * v + 1] = unstretchCoordinate(y, 1, this.barycentre, this.stretch);
    this.pose[3 * v + 2] = unstretchCoordinate(z, 2, this.barycentre, this.stretch);
  }

  /**
   * Moves vertex indices[i] to values[3i..3i+2] (displayed positions), for each i: the drag
   * path's setDisplayed. The coordinates stay in typed arrays, so none is boxed per pointer
   * event (a double passed to a call that is not inlined becomes a heap number).
   */
  setDisplayedMany(indices: ArrayLike<number>, values: Float64Array): void {
    const display = this.display, pose = this.pose;
    for (let i = 0; i < indices.length; i++) {
      const v = indices[i];
      for (let k = 0; k < 3; k++) {
        display[3 * v + k] = values[3 * i + k];
        pose[3 * v + k] = unstretchCoordinate(values[3 * i + k], k, this.barycentre, this.stretch);
      }
    }
  }

  snapshot(): PoseSnapshot {
    return { pose: this.pose.slice(), stretch: [...this.stretch] };
  }

  restore(snapshot: PoseSnapshot): void {
    this.pose.set(snapshot.pose);
    this.stretch = [...snapshot.stretch];
    this.updateDisplay();
  }

  /** True when nothing differs from the rest cage. */
  get atRest(): boolean {
    return this.stretch.every((s) => s === 1) && this.pose.every((x, i) => x === this.rest[i]);
  }
}

export function samePose(a: PoseSnapshot, b: PoseSnapshot): boolean {
  return a.stretch.every((s, k) => s === b.stretch[k]) && a.pose.every((x, i) => x === b.pose[i]);
}
