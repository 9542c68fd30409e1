// Regenerate region with real input on the sample Man (17,495 vertices, its 320-face nested
// cage): Tab, a selection of the cage faces at the tip of one arm, the panel's Region density,
// the W key, Ctrl+Z, a link. Checked against independent references computed here in Node: the
// face counts from the selection alone, the corners of every face away from the selection and
// every fixed vertex bit for bit, closed / manifold / outward by counting edges, enclosing by
// generalized winding numbers of every mesh vertex and by three-mesh-bvh's intersection test,
// and the region's mean distance to the mesh by three-mesh-bvh's closest points.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test, type Page } from '@playwright/test';
import { BufferAttribute, BufferGeometry, Matrix4, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { parseObj } from '../../web/core/obj_parser';
import { openApp, slowWorkerProgress } from './support/page';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const man = parseObj('man.obj', readFileSync(join(ROOT, 'public/samples/man.obj')));

interface Cage { positions: number[]; triangles: number[] }
const edited = (page: Page): Promise<Cage> =>
  page.evaluate(() => ({ positions: Array.from(window.cageApp.cagePositionsExact()), triangles: Array.from(window.cageApp.cageTriangles()) }));
const corner = (c: Cage, t: number, k: number) => {
  const v = c.triangles[3 * t + k];
  return [c.positions[3 * v], c.positions[3 * v + 1], c.positions[3 * v + 2]];
};
const faceKey = (c: Cage, t: number) => [0, 1, 2].map((k) => corner(c, t, k).join(',')).join(' ');
const edgeKey = (a: number, b: number) => (a < b ? `${a}-${b}` : `${b}-${a}`);

/** Faces at the tip of the arm along +x: the cage vertices nearest the extreme one, grown until they span `want` faces. */
function armTipFaces(c: Cage, want: number): { faces: number[]; vertices: number[] } {
  const n = c.positions.length / 3;
  let tip = 0;
  for (let v = 1; v < n; v++) if (c.positions[3 * v] > c.positions[3 * tip]) tip = v;
  const d = (v: number) => Math.hypot(...[0, 1, 2].map((k) => c.positions[3 * v + k] - c.positions[3 * tip + k]));
  const order = Array.from({ length: n }, (_, v) => v).sort((a, b) => d(a) - d(b));
  for (let m = 3; m <= n; m++) {
    const set = new Set(order.slice(0, m));
    const faces: number[] = [];
    for (let t = 0; t < c.triangles.length / 3; t++) if ([0, 1, 2].every((k) => set.has(c.triangles[3 * t + k]))) faces.push(t);
    if (faces.length >= want) return { faces, vertices: [...set] };
  }
  throw new Error('no region');
}

/** Every directed edge once with its reverse once (closed, manifold, oriented) and positive volume (outward). */
function expectClosedManifoldOutward(c: Cage): void {
  const directed = new Set<string>();
  let volume = 0;
  for (let t = 0; t < c.triangles.length / 3; t++) {
    for (let k = 0; k < 3; k++) {
      const key = `${c.triangles[3 * t + k]}>${c.triangles[3 * t + ((k + 1) % 3)]}`;
      expect(directed.has(key)).toBe(false);
      directed.add(key);
    }
    const [a, b, d] = [0, 1, 2].map((k) => corner(c, t, k));
    volume += a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) + a[2] * (b[0] * d[1] - b[1] * d[0]);
  }
  for (const key of directed) expect(directed.has(key.split('>').reverse().join('>'))).toBe(true);
  expect(volume).toBeGreaterThan(0);
}

/** Generalized winding number (sum of solid angles, Van Oosterom & Strackee) of the cage at every mesh vertex. */
function windingNumbers(c: Cage, points: Float64Array): Float64Array {
  const out = new Float64Array(points.length / 3);
  for (let p = 0; p < out.length; p++) {
    const q = [points[3 * p], points[3 * p + 1], points[3 * p + 2]];
    let sum = 0;
    for (let t = 0; t < c.triangles.length / 3; t++) {
      const [a, b, d] = [0, 1, 2].map((k) => corner(c, t, k).map((x, i) => x - q[i]));
      const la = Math.hypot(...a), lb = Math.hypot(...b), ld = Math.hypot(...d);
      const det = a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) + a[2] * (b[0] * d[1] - b[1] * d[0]);
      const dotp = (u: number[], v: number[]) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      sum += 2 * Math.atan2(det, la * lb * ld + dotp(a, b) * ld + dotp(b, d) * la + dotp(d, a) * lb);
    }
    out[p] = sum / (4 * Math.PI);
  }
  return out;
}

function meshBvh(): MeshBVH {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(Float32Array.from(man.positions), 3));
  g.setIndex(new BufferAttribute(Uint32Array.from(man.triangles), 1));
  return new MeshBVH(g);
}

/** Area-weighted mean distance to the mesh over `faces` (15 lattice points per face). */
function meanDistance(bvh: MeshBVH, c: Cage, faces: number[]): number {
  const target = { point: new Vector3(), distance: 0, faceIndex: 0 } as Parameters<MeshBVH['closestPointToPoint']>[1];
  let sum = 0, area = 0;
  for (const t of faces) {
    const [a, b, d] = [0, 1, 2].map((k) => new Vector3(...corner(c, t, k)));
    const w = new Vector3().subVectors(b, a).cross(new Vector3().subVectors(d, a)).length() / 2;
    let s = 0, count = 0;
    for (let i = 0; i <= 4; i++)
      for (let j = 0; i + j <= 4; j++, count++) {
        const p = a.clone().multiplyScalar((4 - i - j) / 4).addScaledVector(b, i / 4).addScaledVector(d, j / 4);
        s += bvh.closestPointToPoint(p, target)!.distance;
      }
    sum += (w * s) / count;
    area += w;
  }
  return sum / area;
}

test('Regenerate region ×16 on an arm tip: the rest of the cage stays bit for bit, the region is closer to the mesh, undo, a link and the session restore it exactly', async ({ page, context }) => {
  test.setTimeout(180_000);
  await openApp(page, '?sample=man');
  await page.locator('#viewport canvas').click({ position: { x: 5, y: 650 } }); // focus the view, as a user would
  await page.keyboard.press('Tab');
  const before = await edited(page);
  const { faces, vertices } = armTipFaces(before, 12);
  await page.evaluate((s) => window.cageApp.select(s), vertices);
  await page.locator('.lil-controller', { hasText: 'Region density' }).locator('select').selectOption({ label: '×16 faces' });
  await page.locator('#viewport canvas').hover({ position: { x: 5, y: 650 } });
  await page.keyboard.press('w');
  await expect(page.locator('#status')).toContainText(`Regenerated ${faces.length} faces ×16`, { timeout: 120_000 });
  const after = await edited(page);

  // Face counts from the selection alone: the untouched faces, each neighbour sharing j edges with
  // the region in 1 + 3j pieces (its boundary gets 3 points per shared edge), 16 per selected face.
  const selected = new Set(faces), regionEdges = new Set<string>();
  for (const f of faces) for (let k = 0; k < 3; k++) regionEdges.add(edgeKey(before.triangles[3 * f + k], before.triangles[3 * f + ((k + 1) % 3)]));
  let untouched = 0, seamPieces = 0;
  const untouchedKeys: string[] = [];
  for (let t = 0; t < before.triangles.length / 3; t++) {
    if (selected.has(t)) continue;
    let j = 0;
    for (let k = 0; k < 3; k++) if (regionEdges.has(edgeKey(before.triangles[3 * t + k], before.triangles[3 * t + ((k + 1) % 3)]))) j++;
    if (j === 0) { untouched++; untouchedKeys.push(faceKey(before, t)); } else seamPieces += 1 + 3 * j;
  }
  const regionCount = after.triangles.length / 3 - untouched - seamPieces;
  expect(regionCount).toBe(16 * faces.length);
  // The faces away from the region: the same corners, bit for bit; so is every vertex that is not inside the region.
  const shown = new Set(Array.from({ length: after.triangles.length / 3 }, (_, t) => faceKey(after, t)));
  for (const key of untouchedKeys) expect(shown.has(key)).toBe(true);
  const onOutsideFace = new Set<number>();
  for (let t = 0; t < before.triangles.length / 3; t++) if (!selected.has(t)) for (let k = 0; k < 3; k++) onOutsideFace.add(before.triangles[3 * t + k]);
  for (const v of onOutsideFace) expect(after.positions.slice(3 * v, 3 * v + 3)).toEqual(before.positions.slice(3 * v, 3 * v + 3));

  // Closed, manifold, outward; every mesh vertex inside; the cage does not touch the mesh.
  expectClosedManifoldOutward(after);
  const winding = windingNumbers(after, man.positions);
  expect(Math.min(...winding)).toBeGreaterThan(0.999);
  const bvh = meshBvh();
  const cageGeometry = new BufferGeometry();
  cageGeometry.setAttribute('position', new BufferAttribute(Float32Array.from(after.positions), 3));
  cageGeometry.setIndex(new BufferAttribute(Uint32Array.from(after.triangles), 1));
  expect(bvh.intersectsGeometry(cageGeometry, new Matrix4())).toBe(false);

  // The region (with its seam, the same surface before and after) is closer to the mesh.
  const changedBefore = Array.from({ length: before.triangles.length / 3 }, (_, t) => t).filter((t) => !untouchedKeys.includes(faceKey(before, t)));
  const untouchedSet = new Set(untouchedKeys);
  const changedAfter = Array.from({ length: after.triangles.length / 3 }, (_, t) => t).filter((t) => !untouchedSet.has(faceKey(after, t)));
  const d0 = meanDistance(bvh, before, faces), d1 = meanDistance(bvh, before, changedBefore), d2 = meanDistance(bvh, after, changedAfter);
  const diag = Math.hypot(...[0, 1, 2].map((k) => Math.max(...man.positions.filter((_, i) => i % 3 === k)) - Math.min(...man.positions.filter((_, i) => i % 3 === k))));
  console.log(`region of ${faces.length} faces -> ${regionCount}: mean distance to the mesh (of the diagonal) selected faces ${(d0 / diag).toFixed(5)}, region + seam ${(d1 / diag).toFixed(5)} -> ${(d2 / diag).toFixed(5)}`);
  expect(d2).toBeLessThan(d1);

  // One undo restores the old cage exactly; redo gives the regenerated one again.
  await page.keyboard.press('Control+z');
  expect(await edited(page)).toEqual(before);
  await page.keyboard.press('Control+Shift+z');
  expect(await edited(page)).toEqual(after);

  // Bound and shared: a link reopens the regenerated rest cage exactly.
  await page.keyboard.press('Tab');
  await expect.poll(() => page.evaluate(() => window.cageApp.cageEditing())).toBe(false);
  await page.evaluate(() => window.cageApp.ready());
  await expect(page.locator('.cage-report')).toContainText('closed yes · manifold yes · outward yes');
  await expect(page.locator('.cage-report')).toContainText('inside: 100.00%');
  const link = await page.evaluate(() => window.cageApp.shareLink());
  const other = await context.newPage();
  await openApp(other, '?sample=spot' + link.slice(link.indexOf('#')));
  expect((await other.evaluate(() => window.cageApp.state())).cage?.source).toBe('edited');
  await other.locator('#viewport canvas').click({ position: { x: 5, y: 650 } });
  await other.keyboard.press('Tab');
  expect(await edited(other)).toEqual(after);

  // And the tab's session: a reload reopens it exactly.
  expect((await page.evaluate(() => window.cageApp.saved())).failing).toBe(false);
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  expect((await page.evaluate(() => window.cageApp.state())).cage?.source).toBe('edited');
  await page.locator('#viewport canvas').click({ position: { x: 5, y: 650 } });
  await page.keyboard.press('Tab');
  expect(await edited(page)).toEqual(after);
});

test('Regenerate region with no face selected is refused with the reason; Esc while it runs changes nothing', async ({ page }) => {
  await openApp(page, '?sample=man');
  await page.locator('#viewport canvas').click({ position: { x: 5, y: 650 } });
  await page.keyboard.press('Tab');
  const before = await edited(page);
  await page.keyboard.press('w');
  await expect(page.locator('#message')).toContainText('no faces are selected');
  expect(await edited(page)).toEqual(before);

  await page.evaluate((s) => window.cageApp.select(s), armTipFaces(before, 12).vertices);
  await slowWorkerProgress(page, 400);
  await page.keyboard.press('w');
  await expect.poll(() => page.evaluate(() => window.cageApp.state().busy)).toBe(true);
  await page.keyboard.press('Escape');
  await expect.poll(() => page.evaluate(() => window.cageApp.state().busy)).toBe(false);
  expect(await page.evaluate(() => window.cageApp.cageEditing())).toBe(true);
  expect(await edited(page)).toEqual(before);
  await expect(page.locator('#status')).toContainText('cancelled');
});
