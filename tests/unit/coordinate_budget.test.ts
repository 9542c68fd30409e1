// The page's coordinate budget counts what binding will really hold: every row (φ and ψ for
// Green) in the store chosen for the mesh — float16 halves ψ as well as φ — and agrees with
// the interpolators' own accounting of their heap blocks.
import { describe, expect, it } from 'vitest';
import { coordinateBytes } from '../../web/core/coordinate_kind';
import { COMPACT_ABOVE_BYTES } from '../../web/core/weight_store';
import { GreenInterpolator } from '../../web/core/green_interpolator';
import { Interpolator } from '../../web/core/interpolator';
import { WEIGHT_BUDGET_BYTES, coordinateFootprint } from '../../web/app/scene_builder';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

describe('coordinate budget', () => {
  it('counts Green ψ in the float16 store at 2 bytes, so a mesh that fits is not refused', () => {
    // 800k × (200 + 396) in float16: 2·800k·596 = 909 MiB, under the 1 GiB budget. Counting ψ
    // at 4 bytes (the old figure) made it 1.48 GiB and refused it.
    const { store, bytes } = coordinateFootprint('green', 800_000, 200, 396);
    expect(store).toBe('float16');
    expect(bytes).toBe(2 * 800_000 * 596);
    expect(bytes).toBeLessThan(WEIGHT_BUDGET_BYTES);
    expect(2 * 800_000 * 200 + 4 * 800_000 * 396).toBeGreaterThan(WEIGHT_BUDGET_BYTES);
  });

  it('refuses what does not fit, with the true figure in the message', () => {
    expect(() => coordinateFootprint('green', 1_000_000, 200, 396)).toThrow(/1137 MiB of Green coordinates \(float16\), over the 1024 MiB budget/);
    expect(() => coordinateFootprint('mvc', 1_000_000, 200, 396)).not.toThrow();
  });

  it('counts float32 rows at 4 bytes and MVC weights only per cage vertex', () => {
    expect(coordinateFootprint('green', 30_000, 300, 596)).toEqual({ store: 'float32', bytes: 4 * 30_000 * 896 });
    expect(coordinateFootprint('mvc', 100_000, 300, 596)).toEqual({ store: 'float32', bytes: 4 * 100_000 * 300 });
  });

  it('chooses the store from all of Green\'s columns: 100k × (300 + 596) in float32 would be 342 MiB', () => {
    // MVC's 300 columns stay float32 (114 MiB, under the 128 MiB threshold); Green's 896 do not.
    expect(coordinateFootprint('green', 100_000, 300, 596)).toEqual({ store: 'float16', bytes: 2 * 100_000 * 896 });
  });

  it('matches the bytes the interpolators hold for their coordinate blocks, in both stores', async () => {
    const core = await loadCoreForTests();
    const mesh = readMeshFile(fixturePath('spot.obj'));
    const cage = readMeshFile(fixturePath('spot_cage200.obj'));
    const n = mesh.positions.length / 3, c = cage.positions.length / 3, t = cage.triangles.length / 3;
    for (const store of ['float32', 'float16'] as const) {
      const mvc = new Interpolator(core, mesh.positions, cage.positions, { store });
      const green = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store });
      // Besides the coordinates: positions 36·N and scratch 28·C (interpolator.ts), and for
      // Green its cage, face and vector blocks, 48·C + 40·T (green_interpolator.ts).
      expect(mvc.heapBytes - 36 * n - 28 * c).toBe(coordinateBytes('mvc', n, c, t, store));
      expect(green.heapBytes - 36 * n - 28 * c - 48 * c - 40 * t).toBe(coordinateBytes('green', n, c, t, store));
      mvc.dispose();
      green.dispose();
    }
  });

  it('lets GreenInterpolator choose its store in auto as the budget does, from φ and ψ together', async () => {
    const core = await loadCoreForTests();
    const cage = readMeshFile(fixturePath('spot_cage200.obj'));
    const c = cage.positions.length / 3, t = cage.triangles.length / 3;
    // Just enough points that C + T float32 columns pass the threshold while C alone does not.
    const n = Math.ceil((COMPACT_ABOVE_BYTES + 1) / (4 * (c + t)));
    expect(4 * n * c).toBeLessThan(COMPACT_ABOVE_BYTES);
    const rest = new Float64Array(3 * n); // at the origin, inside Spot's cage; weights stay unset
    const green = new GreenInterpolator(core, rest, cage.positions, cage.triangles);
    try {
      expect(coordinateFootprint('green', n, c, t).store).toBe('float16');
      expect(green.heapBytes - 36 * n - 28 * c - 48 * c - 40 * t).toBe(coordinateBytes('green', n, c, t, 'float16'));
    } finally {
      green.dispose();
    }
  });
});
