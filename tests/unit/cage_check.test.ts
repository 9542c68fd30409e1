// The page's cage check in halves (web/app/cage_check.ts, web/core/cage.ts mergeCageQuality)
// against the one whole evaluation, and the generator's shortcut against measuring everything.
import { describe, expect, it } from 'vitest';
import { evaluateCage, generateCage, mergeCageQuality, type CageCheckOptions } from '../../web/core/cage';
import { checkIsMeshSideOnly, generatedForMesh, generatorProof } from '../../web/app/cage_check';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readFileSync } from 'node:fs';
import { parseMeshFile } from '../../web/core/parse_mesh';
import { readMeshFile } from '../support/read_mesh';

const parsed = (name: string) => parseMeshFile(name, readFileSync(fixturePath(name)));

/** The cage scaled by `s` about its vertex mean (s < 1 cuts through the mesh). */
function scaled(positions: Float64Array, s: number): Float64Array {
  const out = positions.slice();
  const n = out.length / 3;
  for (let axis = 0; axis < 3; ++axis) {
    let c = 0;
    for (let v = 0; v < n; ++v) c += out[3 * v + axis] / n;
    for (let v = 0; v < n; ++v) out[3 * v + axis] = c + s * (out[3 * v + axis] - c);
  }
  return out;
}

describe('the cage check in halves', () => {
  for (const name of ['spot.obj', 'chinese-dragon.obj']) {
    it(`merges into the whole report, bit for bit, for ${name} and a generated, a shrunken and a grown cage`, async () => {
      const core = await loadCoreForTests();
      const mesh = readMeshFile(fixturePath(name));
      const cage = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300 });
      for (const positions of [cage.positions, scaled(cage.positions, 0.8), scaled(cage.positions, 1.5)]) {
        const rate = (options: CageCheckOptions) => evaluateCage(core, mesh.positions, mesh.triangles, positions, cage.triangles, options);
        const whole = rate({});
        expect(mergeCageQuality(rate({ part: 'cage' }), rate({ part: 'mesh' }))).toEqual(whole);
        expect(whole.hausdorff).toBeGreaterThan(whole.meanDistance);
      }
      // The shrunken cage is caught by the halves: the cage side counts the crossings, the mesh side the points outside.
      const shrunk = scaled(cage.positions, 0.8);
      expect(evaluateCage(core, mesh.positions, mesh.triangles, shrunk, cage.triangles, { part: 'cage' }).intersections).toBeGreaterThan(0);
      expect(evaluateCage(core, mesh.positions, mesh.triangles, shrunk, cage.triangles, { part: 'mesh' }).insideFraction).toBeLessThan(1);
    });
  }

  it("reports for a generated cage, taking the generator's guarantees, what measuring everything reports", async () => {
    const core = await loadCoreForTests();
    for (const [name, settings] of [
      ['spot.obj', { kind: 'faces', value: 200 }],
      ['spot.obj', { kind: 'sparseness', value: 0.5 }],
      ['chinese-dragon.obj', { kind: 'faces', value: 200 }],
    ] as const) {
      const mesh = readMeshFile(fixturePath(name));
      const cage = generateCage(core, mesh.positions, mesh.triangles, settings);
      const rate = (options: CageCheckOptions) => evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles, options);
      const measured = rate({});
      expect(measured).toMatchObject({ insideFraction: 1, intersections: 0, selfIntersections: 0 });
      expect(rate({ generatedForMesh: true })).toEqual(measured);
      expect(mergeCageQuality(rate({ part: 'cage', generatedForMesh: true }), rate({ part: 'mesh', generatedForMesh: true }))).toEqual(measured);
      // The generator's own measure of the cage side (through its tree of the mesh) is that half, and asking for it changes no byte of the cage.
      const rated = generateCage(core, mesh.positions, mesh.triangles, settings, undefined, true);
      expect(rated.positions).toEqual(cage.positions);
      expect(rated.triangles).toEqual(cage.triangles);
      expect(cage.cageSide).toBeUndefined();
      expect(rated.cageSide).toEqual(rate({ part: 'cage', generatedForMesh: true }));
      expect(mergeCageQuality(rated.cageSide!, rate({ part: 'mesh', generatedForMesh: true }))).toEqual(measured);
    }
  });
});

describe('generatedForMesh', () => {
  it('holds only for the very mesh the cage was generated for and the generator\'s bytes', async () => {
    const core = await loadCoreForTests();
    const mesh = parsed('spot.obj');
    const result = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 200 });
    const cage = { positions: result.positions, triangles: result.triangles, generatedFor: generatorProof(mesh, result.positions, result.triangles) };
    expect(generatedForMesh(mesh, cage)).toBe(true);
    expect(generatedForMesh(mesh, { ...cage, positions: cage.positions.slice() })).toBe(true);
    // Another mesh object with the same geometry (e.g. the file opened again) is not this one.
    expect(generatedForMesh(parsed('spot.obj'), cage)).toBe(false);
    expect(generatedForMesh(mesh, { positions: cage.positions, triangles: cage.triangles })).toBe(false);
    const moved = cage.positions.slice();
    moved[7] += 1e-12;
    expect(generatedForMesh(mesh, { ...cage, positions: moved })).toBe(false);
    const flipped = cage.triangles.slice();
    [flipped[1], flipped[2]] = [flipped[2], flipped[1]];
    expect(generatedForMesh(mesh, { ...cage, triangles: flipped })).toBe(false);
    // The proof is a copy: changing the cage in place afterwards does not change what it proves.
    cage.positions[0] += 1;
    expect(generatedForMesh(mesh, cage)).toBe(false);
  });

  it("is the mesh side alone only for the generator's own cage with the cage side it measured", async () => {
    const core = await loadCoreForTests();
    const mesh = parsed('spot.obj');
    const result = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 200 }, undefined, true);
    const doc = (proof = generatorProof(mesh, result.positions, result.triangles, result.cageSide)) => ({
      name: 'generated cage', positions: result.positions.slice(), triangles: result.triangles.slice(), source: 'generated' as const, generatedFor: proof,
    });
    expect(checkIsMeshSideOnly(mesh, doc())).toBe(true);
    expect(checkIsMeshSideOnly(mesh, doc(generatorProof(mesh, result.positions, result.triangles)))).toBe(false);
    expect(checkIsMeshSideOnly(parsed('spot.obj'), doc())).toBe(false);
    const moved = doc();
    moved.positions[4] += 1e-9;
    expect(checkIsMeshSideOnly(mesh, moved)).toBe(false);
  });
});
