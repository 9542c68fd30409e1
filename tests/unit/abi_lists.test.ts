// Lists that cross the wasm boundary: the wasm exports them by name (cd_<list>_name), and the
// TypeScript side must agree with what this build of the wasm says.
import { describe, expect, it } from 'vitest';
import { abiIndex, abiNames } from '../../web/core/abi_names';
import { CoreError, STATUS, STATUS_MESSAGES, statusMessage } from '../../web/core/status';
import { CAGE_QUALITY_FIELDS, evaluateCage, generateCage } from '../../web/core/cage';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

describe('lists the wasm exports', () => {
  it('status: the messages name every code of the wasm, in its order', async () => {
    const core = await loadCoreForTests();
    const names = abiNames(core, 'status');
    expect(names.length).toBeGreaterThan(1);
    expect(Object.keys(STATUS_MESSAGES)).toEqual(names);
    expect(names.indexOf('ok')).toBe(0);
    expect(statusMessage(names.length)).toBe('unknown status ' + names.length);
    // The named codes the TypeScript side throws with are the wasm's numbers for those names.
    expect(Object.keys(STATUS).map((name) => [name, abiIndex(core, 'status', name)])).toEqual(Object.entries(STATUS));
  });

  it('status: a refusal by the wasm carries the message of the code it returned', async () => {
    const core = await loadCoreForTests();
    const tri = new Float64Array([0, 0, NaN, 1, 0, 0, 0, 1, 0]);
    let thrown: unknown;
    try {
      generateCage(core, tri, new Int32Array([0, 1, 2]));
    } catch (error) {
      thrown = error;
    }
    expect(thrown).toBeInstanceOf(CoreError);
    expect((thrown as CoreError).status).toBe(abiIndex(core, 'status', 'nonFiniteInput'));
    expect((thrown as CoreError).message).toContain(STATUS_MESSAGES.nonFiniteInput);
  });

  it('cage steps: progress names and timing keys are the wasm step names (timings add the total)', async () => {
    const core = await loadCoreForTests();
    const steps = abiNames(core, 'cage_step');
    expect(abiNames(core, 'cage_timing')).toEqual([...steps, 'total']);
    const mesh = readMeshFile(fixturePath('spot.obj'));
    const seen = new Set<string>();
    const cage = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300 }, (step) => {
      seen.add(step);
      return true;
    });
    expect([...seen].every((s) => steps.includes(s))).toBe(true);
    expect(seen.size).toBeGreaterThan(3);
    expect(Object.keys(cage.timings)).toEqual([...steps, 'total']);
    expect(cage.timings.total).toBeGreaterThanOrEqual(Math.max(...steps.map((s) => cage.timings[s])));
  });

  it('cage quality: the report reads exactly the fields the wasm writes, by name', async () => {
    const core = await loadCoreForTests();
    expect([...abiNames(core, 'cage_quality_field')].sort()).toEqual([...CAGE_QUALITY_FIELDS].sort());
    const mesh = readMeshFile(fixturePath('spot.obj'));
    const cage = readMeshFile(fixturePath('spot_cage200.obj'));
    const q = evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles);
    expect(Object.keys(q).sort()).toEqual([...CAGE_QUALITY_FIELDS].sort());
    expect(q).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0 });
  });

  it('names an unknown entry instead of reading a wrong index', async () => {
    const core = await loadCoreForTests();
    expect(() => abiIndex(core, 'status', 'noSuchStatus')).toThrow("the wasm core has no status 'noSuchStatus'");
  });
});
