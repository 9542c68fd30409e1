// The influence view's colours: the summed weight (MVC) or φ (Green) of the selected cage
// vertices at each mesh vertex, mapped to viridis (perceptually uniform, colour-blind safe)
// over [0, max]; negative values (Green's φ, and MVC outside convex regions, can be
// negative) get their own magenta scale over [min, 0), so they never read as small positives.
// Colours are written in linear RGB, as three.js expects vertex colours.

/** viridis at t = 0, 0.1, …, 1 (matplotlib's 11-stop sRGB values). */
export const VIRIDIS_SRGB: readonly (readonly [number, number, number])[] = [
  [68, 1, 84], [72, 36, 117], [65, 68, 135], [53, 95, 141], [42, 120, 142], [33, 145, 140],
  [34, 168, 132], [68, 191, 112], [122, 209, 81], [189, 223, 38], [253, 231, 37],
];
/** Negative values: from a pale pink near 0 to full magenta at the minimum (sRGB). */
export const NEGATIVE_SRGB = { near: [245, 200, 225] as const, far: [200, 0, 120] as const };

function toLinear(c: number): number {
  const s = c / 255;
  return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
}
const VIRIDIS_LINEAR = VIRIDIS_SRGB.map((rgb) => rgb.map(toLinear));
const NEAR = NEGATIVE_SRGB.near.map(toLinear);
const FAR = NEGATIVE_SRGB.far.map(toLinear);

export interface InfluenceRange {
  min: number;
  max: number;
}

/** Linear RGB of viridis at t in [0, 1] (clamped), into out[offset..offset+2]. */
export function viridis(t: number, out: Float32Array, offset: number): void {
  const x = Math.min(1, Math.max(0, t)) * (VIRIDIS_LINEAR.length - 1);
  const i = Math.min(VIRIDIS_LINEAR.length - 2, Math.floor(x));
  const f = x - i;
  const a = VIRIDIS_LINEAR[i], b = VIRIDIS_LINEAR[i + 1];
  for (let k = 0; k < 3; k++) out[offset + k] = a[k] + f * (b[k] - a[k]);
}

/**
 * Colours for `values` (one per mesh vertex) into `colors` (3 per vertex): viridis over
 * [0, max] for values ≥ 0, the magenta scale over [min, 0) for negative ones.
 * @returns the value range, for the legend
 */
export function influenceColors(values: Float32Array, colors: Float32Array): InfluenceRange {
  let min = 0, max = 0;
  for (let p = 0; p < values.length; p++) {
    const v = values[p];
    if (v < min) min = v;
    if (v > max) max = v;
  }
  const toUnit = max > 0 ? 1 / max : 0;
  const toNegative = min < 0 ? 1 / min : 0;
  for (let p = 0; p < values.length; p++) {
    const v = values[p];
    if (v >= 0 || !(v === v)) {
      viridis(v * toUnit, colors, 3 * p);
    } else {
      const t = v * toNegative; // in (0, 1]
      for (let k = 0; k < 3; k++) colors[3 * p + k] = NEAR[k] + t * (FAR[k] - NEAR[k]);
    }
  }
  return { min, max };
}

/** CSS gradient of the positive scale, left (0) to right (max), for the legend. */
export function viridisCss(): string {
  return `linear-gradient(to right, ${VIRIDIS_SRGB.map((c, i) => `rgb(${c.join(',')}) ${i * 10}%`).join(', ')})`;
}
export function negativeCss(): string {
  return `linear-gradient(to right, rgb(${NEGATIVE_SRGB.far.join(',')}), rgb(${NEGATIVE_SRGB.near.join(',')}))`;
}
