// The influence view's colour map: viridis over [0, max], its own scale for negative values.
import { describe, expect, it } from 'vitest';
import { VIRIDIS_SRGB, influenceColors, viridis } from '../../web/app/influence';

const toSrgb = (linear: number) => Math.round(255 * (linear <= 0.0031308 ? 12.92 * linear : 1.055 * linear ** (1 / 2.4) - 0.055));

describe('influenceColors', () => {
  it('maps 0 and the maximum to viridis ends, in linear RGB', () => {
    const colors = new Float32Array(9);
    const range = influenceColors(new Float32Array([0, 0.25, 0.5]), colors);
    expect(range).toEqual({ min: 0, max: 0.5 });
    expect([0, 1, 2].map((k) => toSrgb(colors[k]))).toEqual([...VIRIDIS_SRGB[0]]);
    expect([6, 7, 8].map((k) => toSrgb(colors[k]))).toEqual([...VIRIDIS_SRGB[10]]);
    const middle = new Float32Array(3);
    viridis(0.5, middle, 0);
    expect(Array.from(colors.subarray(3, 6))).toEqual(Array.from(middle));
  });

  it('gives negative values a colour no positive value has, scaled to the minimum', () => {
    const colors = new Float32Array(12);
    const range = influenceColors(new Float32Array([-0.2, -0.05, 0.1, 1]), colors);
    expect(range).toEqual({ min: expect.closeTo(-0.2, 6), max: 1 });
    const positives = new Float32Array(3 * 101);
    for (let i = 0; i <= 100; i++) viridis(i / 100, positives, 3 * i);
    for (const p of [0, 1]) {
      let nearest = Infinity;
      for (let i = 0; i <= 100; i++)
        nearest = Math.min(nearest, Math.hypot(...[0, 1, 2].map((k) => colors[3 * p + k] - positives[3 * i + k])));
      expect(nearest).toBeGreaterThan(0.1);
    }
    // The most negative value is the most saturated magenta: more red than blue, little green.
    expect(colors[0]).toBeGreaterThan(colors[2]);
    expect(colors[1]).toBeLessThan(colors[4]);
  });

  it('colours an all-zero selection (nothing selected) uniformly', () => {
    const colors = new Float32Array(6);
    expect(influenceColors(new Float32Array(2), colors)).toEqual({ min: 0, max: 0 });
    expect(Array.from(colors.subarray(0, 3))).toEqual(Array.from(colors.subarray(3, 6)));
  });
});
