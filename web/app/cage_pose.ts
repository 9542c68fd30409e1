// The cage's pose as the user edits it: free positions (drags) plus per-axis stretch factors
// about the rest cage's barycentre. What is displayed and deforms the mesh is
//   display = b + S · (pose − b),   S = diag(stretch), b = barycentre of the rest cage.
// Keeping the two apart lets the sliders act on a posed cage and be set back to 1.

export type Stretch = [number, number, number];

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
    const n = rest.length / 3;
    const b: [number, number, number] = [0, 0, 0];
    for (let v = 0; v < n; v++) for (let k = 0; k < 3; k++) b[k] += rest[3 * v + k] / n;
    this.barycentre = b;
  }

  get vertexCount(): number {
    return this.rest.length / 3;
  }

  /** Recomputes every displayed position from pose and stretch. */
  updateDisplay(): void {
    for (let i = 0; i < this.pose.length; i++) {
      const k = i % 3;
      // An unstretched axis is copied, not recomputed, so it is exact (undo compares bits).
      this.display[i] = this.stretch[k] === 1 ? this.pose[i] : this.barycentre[k] + this.stretch[k] * (this.pose[i] - this.barycentre[k]);
    }
  }

  /** Moves vertex `v` so that it is displayed at (x, y, z). */
  setDisplayed(v: number, x: number, y: number, z: number): void {
    const world = [x, y, z];
    for (let k = 0; k < 3; k++) {
      this.display[3 * v + k] = world[k];
      this.pose[3 * v + k] = this.stretch[k] === 1 ? world[k] : this.barycentre[k] + (world[k] - this.barycentre[k]) / this.stretch[k];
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
