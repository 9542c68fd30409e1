// Which world axis points up when a mesh is shown. Only the view turns (camera up and the framing
// direction); the mesh's coordinates, exports and links are untouched. OBJ, PLY and OFF carry no
// convention, so the guess is geometric: a figure much taller along z than it is wide and deep
// (a standing man scanned Z-up) is shown Z-up; everything else Y-up, the common convention and
// glTF's rule. The user's choice is remembered per mesh (localStorage).
export type UpAxis = 'x' | 'y' | 'z';

export const UP_AXES: readonly UpAxis[] = ['y', 'z', 'x'];

/** How much taller than wide and deep along z a mesh must be to be shown Z-up. */
const UPRIGHT_RATIO = 1.5;

/** The up axis to show a mesh with, from its positions (#V by 3) and file name. */
export function guessUpAxis(positions: Float64Array, name: string): UpAxis {
  if (/\.(gltf|glb)$/i.test(name)) return 'y';
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const x = positions[i + k];
      if (x < lo[k]) lo[k] = x;
      if (x > hi[k]) hi[k] = x;
    }
  }
  const [ex, ey, ez] = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
  return ez > UPRIGHT_RATIO * ex && ez > UPRIGHT_RATIO * ey ? 'z' : 'y';
}

/** Unit vector of an axis. */
export function axisVector(axis: UpAxis): [number, number, number] {
  return axis === 'x' ? [1, 0, 0] : axis === 'y' ? [0, 1, 0] : [0, 0, 1];
}

/** The axis closest to a (non-zero) up vector, e.g. a link's camera up. */
export function nearestAxis(up: readonly number[]): UpAxis {
  const a = up.map(Math.abs);
  return a[2] > a[1] && a[2] >= a[0] ? 'z' : a[0] > a[1] ? 'x' : 'y';
}

/** A user's up-axis choices, by mesh key (see meshKey in app.ts). */
export class UpAxisMemory {
  private static readonly PREFIX = 'cagedeform.upAxis.';

  constructor(private readonly storage: Pick<Storage, 'getItem' | 'setItem'> | null) {}

  recall(key: string): UpAxis | null {
    let value: string | null = null;
    try {
      value = this.storage?.getItem(UpAxisMemory.PREFIX + key) ?? null;
    } catch {
      // Storage refused (private mode): nothing remembered.
    }
    return UP_AXES.includes(value as UpAxis) ? (value as UpAxis) : null;
  }

  remember(key: string, axis: UpAxis): void {
    try {
      this.storage?.setItem(UpAxisMemory.PREFIX + key, axis);
    } catch {
      // Storage refused: the choice holds until the page is closed.
    }
  }
}
