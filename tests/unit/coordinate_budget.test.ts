// The page's coordinate budget counts what binding will really hold: every row (φ and ψ for
// Green) in the store chosen for the mesh — the compact stores halve ψ as well as φ, and
// fixed16 adds its per-block scales — and agrees with the interpolators' own accounting of
// their heap blocks, for MVC and Green in every store.
import { describe, expect, it } from 'vitest';
import { coordinateBytes } from '../../web/core/coordinate_kind';
import { COMPACT_ABOVE_BYTES, FIXED16_BLOCK_POINTS, fixed16Bytes } from '../../web/core/weight_store';
import { GreenInterpolator } from '../../web/core/green_interpolator';
import { Interpolator } from '../../web/core/interpolator';
import { WEIGHT_BUDGET_BYTES, coordinateFootprint } from '../../web/app/scene_builder';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

describe('coordinate budget', () => {
  it('counts Green ψ in the compact store at 2 bytes (plus fixed16 scales), so a mesh that fits is not refused', () => {
    // 800k × (200 + 396) in fixed16: 2·800k·596 bytes of codes (909 MiB) and one 4-byte scale
    // per 1024 points and row (1.8 MiB), under the 1 GiB budget. Counting ψ at 4 bytes (an old
    // figure) made it 1.48 GiB and refused it.
    const { store, bytes } = coordinateFootprint('green', 800_000, 200, 396);
    expect(store).toBe('fixed16');
    expect(bytes).toBe(2 * 800_000 * 596 + 4 * Math.ceil(800_000 / FIXED16_BLOCK_POINTS) * 596);
    expect(bytes).toBeLessThan(WEIGHT_BUDGET_BYTES);
    expect(2 * 800_000 * 200 + 4 * 800_000 * 396).toBeGreaterThan(WEIGHT_BUDGET_BYTES);
    // An odd row count stores one zero partner row: 199 + 394 = 593 rows take 297 row pairs.
    expect(fixed16Bytes(800_000, 593)).toBe(4 * 297 * 800_000 + 4 * 782 * 593);
  });

  it('refuses what does not fit, with the true figure in the message', () => {
    expect(() => coordinateFootprint('green', 1_000_000, 200, 396)).toThrow(/1139 MiB of Green coordinates \(fixed16\), over the 1024 MiB budget/);
    expect(coordinateFootprint('mvc', 1_000_000, 200, 396)).toEqual({ store: 'fixed16', bytes: 2 * 1_000_000 * 200 + 4 * 977 * 200 });
  });

  it('counts the store asked for (the panel\'s Precision), and suggests a compact one when float32 does not fit', () => {
    expect(coordinateFootprint('mvc', 100_000, 300, 596, 'fixed16')).toEqual({ store: 'fixed16', bytes: 2 * 100_000 * 300 + 4 * 98 * 300 });
    expect(coordinateFootprint('green', 1000, 300, 596, 'float16')).toEqual({ store: 'float16', bytes: 2 * 1000 * 896 });
    expect(() => coordinateFootprint('mvc', 1_500_000, 200, 396, 'float32')).toThrow(/1144 MiB of float32 weights.*or a compact Precision/);
    expect(coordinateFootprint('mvc', 1_500_000, 200, 396).store).toBe('fixed16');
  });

  it('counts float32 rows at 4 bytes and MVC weights only per cage vertex', () => {
    expect(coordinateFootprint('green', 30_000, 300, 596)).toEqual({ store: 'float32', bytes: 4 * 30_000 * 896 });
    expect(coordinateFootprint('mvc', 100_000, 300, 596)).toEqual({ store: 'float32', bytes: 4 * 100_000 * 300 });
  });

  it('chooses the store from all of Green\'s columns: 100k × (300 + 596) in float32 would be 342 MiB', () => {
    // MVC's 300 columns stay float32 (114 MiB, under the 128 MiB threshold); Green's 896 do not.
    expect(coordinateFootprint('green', 100_000, 300, 596)).toEqual({ store: 'fixed16', bytes: 2 * 100_000 * 896 + 4 * 98 * 896 });
  });

  it('matches the bytes the interpolators hold for their coordinate blocks, in every store', async () => {
    const core = await loadCoreForTests();
    const mesh = readMeshFile(fixturePath('spot.obj'));
    const cage = readMeshFile(fixturePath('spot_cage200.obj'));
    const n = mesh.positions.length / 3, c = cage.positions.length / 3, t = cage.triangles.length / 3;
    for (const store of ['float32', 'float16', 'fixed16'] as const) {
      // Besides the coordinates: positions 36·N and scratch 28·C (interpolator.ts; fixed16's
      // pair list and vectors 52·ceil(C/2), fixed16_rows.ts).
      const mvc = new Interpolator(core, mesh.positions, cage.positions, { store });
      expect(mvc.heapBytes - 36 * n - (store === 'fixed16' ? 52 * Math.ceil(c / 2) : 28 * c)).toBe(coordinateBytes('mvc', n, c, t, store));
      mvc.dispose();
      const green = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store });
      // Green's cage, face and vector blocks (green_face_terms.ts): 72·C + 40·T besides the φ
      // interpolator's 28·C, or the fixed16 store's 52·ceil((C + T)/2) (green_fixed16_interpolator.ts).
      const small = store === 'fixed16' ? 72 * c + 40 * t + 52 * Math.ceil((c + t) / 2) : 28 * c + 72 * c + 40 * t;
      expect(green.heapBytes - 36 * n - small).toBe(coordinateBytes('green', n, c, t, store));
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
      expect(coordinateFootprint('green', n, c, t).store).toBe('fixed16');
      expect(green.store).toBe('fixed16');
      expect(green.heapBytes - 36 * n - 72 * c - 40 * t - 52 * Math.ceil((c + t) / 2)).toBe(coordinateBytes('green', n, c, t, 'fixed16'));
    } finally {
      green.dispose();
    }
    expect(coordinateFootprint('green', n - 1000, c, t).store).toBe('float32');
  });
});
