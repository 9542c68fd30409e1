// Share links with an edited rest cage (link format 3): the man cage subdivided, moved and
// collapsed comes back bit for bit on the cage the link names, in the shorter of its two forms;
// a link whose base cage differs is refused with the reason; format 1 and 2 links still open.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseObj } from '../../web/core/obj_parser';
import { ShareLinkError, applyCageEdit, applyDisplacement, decodeShareLink, encodeShareLink, type SharePose } from '../../web/core/share_link';
import { collapseEdge, subdivideFaces, type TopologyEditResult } from '../../web/core/cage_edit/cage_topology_edit';
import { composeKept } from '../../web/core/cage_edit/vertex_parents';
import { fixturePath } from './support/load_core';

const base = parseObj('man_cage320.obj', readFileSync(fixturePath('man_cage320.obj')));
const baseCage = { positions: base.positions, triangles: base.triangles };
const camera = { position: [1, 2, 3] as [number, number, number], target: [0, 0, 0] as [number, number, number] };

function edited(): { cage: TopologyEditResult['cage']; keptVertices: Int32Array } {
  const sub = subdivideFaces(baseCage, [3, 4, 5, 40, 41, 100, 200, 201, 202, 300]);
  if (!sub.ok) throw new Error(sub.reason);
  const moved = sub.result.cage.positions.slice();
  moved[3 * 7] += 0.0123456789; // a kept vertex moved
  moved[moved.length - 1] -= 0.01; // a new one moved
  const cage = { positions: moved, triangles: sub.result.cage.triangles };
  const T = cage.triangles;
  const collapse = collapseEdge(cage, T[3 * 10], T[3 * 10 + 1]);
  if (!collapse.ok) throw new Error(collapse.reason);
  return { cage: collapse.result.cage, keptVertices: composeKept(sub.result.keptVertices, collapse.result.keptVertices) };
}

function pose(extra: Partial<SharePose>, rest: Float64Array): SharePose {
  const current = rest.slice();
  current[0] += 0.05;
  return { version: 3, mesh: { kind: 'sample', id: 'man' }, cage: { kind: 'sample', id: 'man' }, restCage: rest, cagePositions: current, camera, ...extra };
}

describe('edited cages in links', () => {
  it('rebuild the edited cage bit for bit on the named cage, then the pose on it', async () => {
    const e = edited();
    const link = await encodeShareLink(pose({ cageEdit: { base: baseCage, cage: e.cage, keptVertices: e.keptVertices } }, e.cage.positions));
    expect(link.startsWith('v3.')).toBe(true);
    const decoded = await decodeShareLink(link);
    expect(decoded.cageEdit?.form).toBe('edits');
    const rebuilt = await applyCageEdit(baseCage, decoded.cageEdit!);
    expect([...rebuilt.positions]).toEqual([...e.cage.positions]);
    expect([...rebuilt.triangles]).toEqual([...e.cage.triangles]);
    expect([...rebuilt.keptVertices]).toEqual([...e.keptVertices]);
    const current = applyDisplacement(rebuilt.positions, decoded.displacement);
    expect(Math.abs(current[0] - (e.cage.positions[0] + 0.05))).toBeLessThan(1e-6);
    // The edits are far shorter than the cage itself would be.
    const full = await encodeShareLink(pose({ cageEdit: { base: baseCage, cage: e.cage, keptVertices: new Int32Array(0) } }, e.cage.positions));
    expect((await decodeShareLink(full)).cageEdit?.form).toBe('cage');
    expect(link.length).toBeLessThan(full.length / 2);
    const again = await applyCageEdit(baseCage, (await decodeShareLink(full)).cageEdit!);
    expect([...again.positions]).toEqual([...e.cage.positions]);
    expect([...again.triangles]).toEqual([...e.cage.triangles]);
  });

  it('rebuild a cage whose every vertex moved, in the shorter form', async () => {
    const moved = base.positions.map((x) => x * 1.01 + 1e-3);
    const e = { base: baseCage, cage: { positions: moved, triangles: base.triangles }, keptVertices: Int32Array.from({ length: moved.length / 3 }, (_, i) => i) };
    const decoded = await decodeShareLink(await encodeShareLink(pose({ cageEdit: e }, moved)));
    expect(decoded.cageEdit?.form).toBe('edits'); // positions as the cage form has them, without the triangles
    expect([...(await applyCageEdit(baseCage, decoded.cageEdit!)).positions]).toEqual([...moved]);
  });

  it('refuse a base cage that differs, naming why', async () => {
    const e = edited();
    const decoded = await decodeShareLink(await encodeShareLink(pose({ cageEdit: { base: baseCage, cage: e.cage, keptVertices: e.keptVertices } }, e.cage.positions)));
    const other = { positions: base.positions.map((x) => x + 1e-9), triangles: base.triangles };
    await expect(applyCageEdit(other, decoded.cageEdit!)).rejects.toThrow(ShareLinkError);
    await expect(applyCageEdit(other, decoded.cageEdit!)).rejects.toThrow('does not come out as it was made');
    const smaller = { positions: base.positions.subarray(3), triangles: base.triangles };
    await expect(applyCageEdit(smaller, decoded.cageEdit!)).rejects.toThrow(/edits a cage of 162 vertices and 320 triangles, but this cage has 161/);
  });

  it('need format 3, and a format 2 link cannot carry one', async () => {
    const e = edited();
    await expect(encodeShareLink(pose({ version: 2, cageEdit: { base: baseCage, cage: e.cage, keptVertices: e.keptVertices } }, e.cage.positions))).rejects.toThrow(
      'an edited cage needs link format 3',
    );
    const plain = await encodeShareLink(pose({ version: 2 }, base.positions));
    expect(plain.startsWith('v2.')).toBe(true);
    expect((await decodeShareLink(plain)).cageEdit).toBeUndefined();
  });
});
