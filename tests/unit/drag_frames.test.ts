// The drag contract every Deformation keeps (MVC and Green, every store), and the parts the
// Green interpolators share: beginMoved on the cage the last frame showed starts the drag from
// the positions already there (no kernel call), on another cage it computes them first; moved()
// takes the vertices it is not given from the cage at beginMoved, whatever the cage passed
// holds for them; and CageFaces gathers exactly the distinct faces around the moved vertices.
import { describe, expect, it } from 'vitest';
import { createDeformation } from '../../web/core/bind';
import { CageFaces } from '../../web/core/cage_faces';
import { computeWeights } from '../../web/core/mvc';
import { computeGreenCoordinates } from '../../web/core/green';
import { ALL_WEIGHT_STORES } from '../../web/core/weight_store';
import { COORDINATE_KINDS } from '../../web/core/coordinate_kind';
import type { CoreModule } from '../../web/core/wasm_module';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

const mesh = readMeshFile(fixturePath('spot.obj'));
const cage = readMeshFile(fixturePath('spot_cage200.obj'));
const n = mesh.positions.length / 3;
const c = cage.positions.length / 3;

/** The core with every kernel call (`_cd_…`) recorded by name in `calls`. */
function countingCore(core: CoreModule): { core: CoreModule; calls: string[] } {
  const calls: string[] = [];
  const counting = Object.create(core) as CoreModule;
  for (const name of Object.keys(core)) {
    const f = (core as unknown as Record<string, unknown>)[name];
    if (!name.startsWith('_cd_') || typeof f !== 'function') continue;
    Object.defineProperty(counting, name, { value: (...args: unknown[]) => (calls.push(name), f.apply(core, args)) });
  }
  return { core: counting, calls };
}

/** A pose: every cage vertex moved a little, differently. */
const pose = (seed: number) => cage.positions.map((x, i) => x + 0.03 * Math.sin(seed + 1.7 * i));

function maxDifference(a: Float32Array, b: Float32Array): number {
  let most = 0;
  for (let i = 0; i < a.length; i++) most = Math.max(most, Math.abs(a[i] - b[i]));
  return most;
}

describe('drag frames of every Deformation', () => {
  for (const kind of COORDINATE_KINDS) {
    for (const weightStore of ALL_WEIGHT_STORES) {
      it(`${kind} ${weightStore}: beginMoved reuses the frame shown for the same cage; moved() takes the others from the drag's start`, async () => {
        const plain = await loadCoreForTests();
        const { core, calls } = countingCore(plain);
        const values = kind === 'green' ? computeGreenCoordinates(plain, mesh.positions, cage.positions, cage.triangles) : computeWeights(plain, mesh.positions, cage.positions, cage.triangles);
        const deformation = createDeformation(core, kind, mesh.positions, cage, { weightStore });
        const reference = createDeformation(plain, kind, mesh.positions, cage, { weightStore });
        try {
          deformation.setCoordinateColumns(0, values, n);
          reference.setCoordinateColumns(0, values, n);
          const start = pose(1);
          const shown = deformation.full(start).slice();
          calls.length = 0;
          deformation.beginMoved(start);
          expect(calls).toEqual([]);
          // Another cage: its positions are computed before they become the base.
          const other = pose(2);
          deformation.beginMoved(other);
          expect(calls.length).toBeGreaterThan(0);
          expect(maxDifference(deformation.moved(new Int32Array(0), other), reference.full(other))).toBe(0);
          deformation.beginMoved(start);
          expect(maxDifference(deformation.moved(new Int32Array(0), start), shown)).toBe(0);
          // Vertices 3, 40 and 41 moved (40 given twice); the cage passed has every other vertex elsewhere too.
          const indices = new Int32Array([3, 40, 41, 40]);
          const passed = pose(3);
          const expected = start.slice();
          for (const v of indices) for (let k = 0; k < 3; k++) expected[3 * v + k] = passed[3 * v + k];
          const dragged = deformation.moved(indices, passed).slice();
          expect(maxDifference(dragged, reference.full(expected))).toBeLessThan(1e-5);
          expect(maxDifference(dragged, reference.full(passed))).toBeGreaterThan(1e-3);
        } finally {
          deformation.dispose();
          reference.dispose();
        }
      });
    }
  }
});

describe('CageFaces', () => {
  it('gives the distinct faces with a corner among the vertices, each once, for any set of them', () => {
    const faces = new CageFaces(c, cage.triangles);
    const t = cage.triangles.length / 3;
    const into = new Int32Array(t);
    for (const vertices of [[], [0], [3, 40, 41], [40, 40, 3], Array.from({ length: c }, (_, v) => v)]) {
      const count = faces.around(Int32Array.from(vertices), vertices.length, into);
      const expected: number[] = [];
      for (let f = 0; f < t; f++) if ([0, 1, 2].some((k) => vertices.includes(cage.triangles[3 * f + k]))) expected.push(f);
      expect([...into.subarray(0, count)].sort((a, b) => a - b)).toEqual(expected);
    }
  });
});
