// The per-axis stretch of a cage about its rest barycentre, the one place this formula lives
// (the page's pose, the key track, links and project files all apply it through here):
//   display = b + S · (pose − b),   S = diag(stretch),  b = barycentre of the rest cage.
// An axis with factor 1 is copied, not recomputed, so unstretched poses stay bit-exact.

export type Stretch = [number, number, number];

/** The identity stretch. */
export const NO_STRETCH: Readonly<Stretch> = [1, 1, 1];

/** Stretch factors accepted anywhere (the sliders span 0.25 to 4; files and links up to this). */
export const STRETCH_LIMITS = [1 / 64, 64] as const;

/** Mean of the rest cage's vertices. */
export function cageBarycentre(rest: ArrayLike<number>): [number, number, number] {
  const n = rest.length / 3;
  const b: [number, number, number] = [0, 0, 0];
  for (let v = 0; v < n; v++) for (let k = 0; k < 3; k++) b[k] += rest[3 * v + k] / n;
  return b;
}

/** display = b + S · (pose − b), written into `out` (may be `pose` itself). Allocates nothing. */
export function applyStretch(
  pose: ArrayLike<number>,
  barycentre: Readonly<[number, number, number]>,
  stretch: Readonly<Stretch>,
  out: Float64Array,
): void {
  for (let i = 0; i < pose.length; i++) {
    const k = i % 3;
    out[i] = stretch[k] === 1 ? pose[i] : barycentre[k] + stretch[k] * (pose[i] - barycentre[k]);
  }
}

/** The inverse: pose = b + (display − b) / S, for one coordinate of axis k. */
export function unstretchCoordinate(display: number, k: number, barycentre: Readonly<[number, number, number]>, stretch: Readonly<Stretch>): number {
  return stretch[k] === 1 ? display : barycentre[k] + (display - barycentre[k]) / stretch[k];
}

/** Whether `s` is three factors within STRETCH_LIMITS. */
export function isValidStretch(s: unknown): s is Stretch {
  return Array.isArray(s) && s.length === 3 &&
    s.every((x) => typeof x === 'number' && Number.isFinite(x) && x >= STRETCH_LIMITS[0] && x <= STRETCH_LIMITS[1]);
}
