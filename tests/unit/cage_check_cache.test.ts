// The cage check report is reused only for the same mesh and a cage with exactly the same
// vertices and faces (the check is deterministic in those).
import { describe, expect, it } from 'vitest';
import { CageCheckCache } from '../../web/app/cage_check_cache';
import type { ParsedMesh } from '../../web/core/mesh_types';
import type { CageQualityReport } from '../../web/core/worker_protocol';

const mesh = { name: 'a.obj', positions: new Float64Array(9), triangles: new Int32Array([0, 1, 2]) } as unknown as ParsedMesh;
const cage = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]), triangles: new Int32Array([0, 1, 2, 0, 3, 1, 1, 3, 2, 2, 3, 0]) };
const report = { closed: true, insideFraction: 1 } as unknown as CageQualityReport;

describe('CageCheckCache', () => {
  it('finds the report for the same mesh and an equal cage (a copy), and nothing else', () => {
    const cache = new CageCheckCache();
    expect(cache.find(mesh, cage)).toBeNull();
    cache.remember(mesh, cage, report);
    expect(cache.find(mesh, { positions: cage.positions.slice(), triangles: cage.triangles.slice() })).toBe(report);
    const moved = cage.positions.slice();
    moved[4] += 1e-12;
    expect(cache.find(mesh, { positions: moved, triangles: cage.triangles })).toBeNull();
    const flipped = cage.triangles.slice();
    [flipped[1], flipped[2]] = [flipped[2], flipped[1]];
    expect(cache.find(mesh, { positions: cage.positions, triangles: flipped })).toBeNull();
    expect(cache.find({ ...mesh } as ParsedMesh, cage)).toBeNull(); // another mesh document, even if equal
    expect(cache.find(mesh, { positions: cage.positions.subarray(0, 9), triangles: cage.triangles.subarray(0, 3) })).toBeNull();
  });

  it('keeps its own copy: editing the cage arrays afterwards does not make them match', () => {
    const cache = new CageCheckCache();
    const positions = cage.positions.slice();
    cache.remember(mesh, { positions, triangles: cage.triangles }, report);
    positions[0] = 5;
    expect(cache.find(mesh, { positions, triangles: cage.triangles })).toBeNull();
    expect(cache.find(mesh, cage)).toBe(report);
  });
});
