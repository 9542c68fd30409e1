// The keys' meshes computed while the page is idle (web/app/animation/key_mesh_ahead.ts): on a
// generated 100k-vertex sphere with its generated cage (MVC, CPU frames), three keys are made
// through the page, the page is left idle until it holds all three key meshes, and then it plays.
// Asserted: no playback frame runs a full frame (the hook's count of full frames inside frames
// stays as it was), and every mesh shown during playback is, bit for bit, the mesh the same times
// give when the key meshes are computed inside the frames instead (the keys taken out and put back
// with undo: a new revision, nothing held). The GLB export is byte-identical whether it reuses
// the held key meshes or computes them, and a reload (the tab's session, keys included) computes
// the key meshes ahead again.
import { expect, test } from '@playwright/test';
import { appStarted, cpuFramePath, openApp, stretchX } from './support/page';
import { uvSphereObj, uvSphereVertexCount } from '../support/sphere';

const RINGS = 300, SEGMENTS = 334; // 100,202 vertices

type Counts = { held: number; framesInBlends: number; framesAhead: number };
const counts = (page: import('@playwright/test').Page) => page.evaluate(() => window.cageApp.keyMeshes() as Counts);

test('key meshes computed in idle time: playback runs no full frame and shows the same bits; the export is byte-identical', async ({ page }) => {
  test.setTimeout(300_000);
  await openApp(page);
  const obj = uvSphereObj(RINGS, SEGMENTS);
  const loaded = await page.evaluate(async (text) => {
    const ok = await window.cageApp.loadFile('sphere100k.obj', new TextEncoder().encode(text), 'mesh');
    await window.cageApp.ready();
    return ok;
  }, obj);
  expect(loaded).toBe(true);
  expect((await page.evaluate(() => window.cageApp.state())).mesh!.vertexCount).toBe(uvSphereVertexCount(RINGS, SEGMENTS));
  expect(await page.evaluate(() => window.cageApp.coordinates())).toBe('mvc');
  expect(await page.evaluate(() => window.cageApp.framePath())).toBe(await cpuFramePath(page));

  // Three keys: rest at 0 s, stretched along x at 1 s, squeezed at 2 s.
  await page.evaluate(() => window.cageApp.addKey(0));
  for (const [t, stretch] of [[1, '1.5'], [2, '0.7']] as const) {
    await page.evaluate((time) => window.cageApp.setTime(time), t);
    await stretchX(page, stretch);
    expect(await page.evaluate((time) => window.cageApp.addKey(time), t)).toBeGreaterThanOrEqual(0);
  }
  expect(await page.evaluate(() => window.cageApp.keys().length)).toBe(3);
  await page.evaluate(() => window.cageApp.setTime(0));
  await expect.poll(async () => (await counts(page)).held, { timeout: 60_000 }).toBe(3);
  const idle = await counts(page);
  expect(idle.framesAhead).toBeGreaterThanOrEqual(3);

  // Play from 0 s and keep what frames at a few times showed (in the page, as float32 bits).
  const sampled = await page.evaluate(async () => {
    const w = window as unknown as { shown: { t: number; mesh: Float32Array }[] };
    w.shown = [];
    window.cageApp.play();
    const start = performance.now();
    // Until frames at three times between the keys were seen (software drawing is slow on a loaded machine).
    const between = (t: number) => t > 0 && t < 2 && t !== 1;
    while (performance.now() - start < 30_000 && w.shown.filter((s) => between(s.t)).length < 3) {
      await new Promise((r) => setTimeout(r, 250));
      const t = window.cageApp.time();
      if (!w.shown.some((s) => s.t === t)) w.shown.push({ t, mesh: window.cageApp.meshPositions() });
    }
    window.cageApp.pause();
    return w.shown.map((s) => s.t);
  });
  const played = await counts(page);
  expect(played.framesInBlends).toBe(idle.framesInBlends); // no playback frame ran a full frame
  expect(played.held).toBe(3);
  const between = sampled.filter((t) => t > 0 && t < 2 && t !== 1);
  expect(between.length, `times shown: ${sampled.join(', ')}`).toBeGreaterThanOrEqual(3);

  // The same times with nothing held (a new revision of the same keys): the frames compute the keys.
  const replay = await page.evaluate(() => {
    const w = window as unknown as { shown: { t: number; mesh: Float32Array }[] };
    window.cageApp.removeKey(2);
    window.cageApp.undo();
    const heldBefore = window.cageApp.keyMeshes()!.held;
    let differing = 0;
    for (const { t, mesh } of w.shown) {
      window.cageApp.setTime(t);
      const again = new Uint32Array(window.cageApp.meshPositions().buffer), was = new Uint32Array(mesh.buffer);
      for (let i = 0; i < was.length; i++) if (again[i] !== was[i]) differing++;
    }
    return { heldBefore, differing, keys: window.cageApp.keys().length, after: window.cageApp.keyMeshes()! };
  });
  expect(replay.keys).toBe(3);
  expect(replay.heldBefore).toBe(0);
  expect(replay.after.framesInBlends).toBe(played.framesInBlends + 3);
  expect(replay.differing).toBe(0);

  // The export: once from the held key meshes, once (a new revision again) computed.
  await expect.poll(async () => (await counts(page)).held, { timeout: 60_000 }).toBe(3);
  const exported = await page.evaluate(async () => {
    const heldA = window.cageApp.keyMeshes()!.held;
    const a = await window.cageApp.exportGlb('animation');
    window.cageApp.removeKey(0);
    window.cageApp.undo();
    const heldB = window.cageApp.keyMeshes()!.held;
    const b = await window.cageApp.exportGlb('animation'); // takes its key meshes before its first await
    let same = a.length === b.length;
    for (let i = 0; same && i < a.length; i++) same = a[i] === b[i];
    return { heldA, heldB, bytes: a.length, same };
  });
  expect(exported).toMatchObject({ heldA: 3, heldB: 0, same: true });
  expect(exported.bytes).toBeGreaterThan(3 * 12 * uvSphereVertexCount(RINGS, SEGMENTS));

  // The tab's session opened again (a reload) with its keys and the playhead on key 0 (the frame
  // shown computes that key's mesh): the page computes the other two ahead.
  await page.evaluate(() => window.cageApp.setTime(0));
  expect((await page.evaluate(() => window.cageApp.saved())).failing).toBe(false);
  await page.reload();
  await appStarted(page);
  expect(await page.evaluate(() => window.cageApp.keys().length)).toBe(3);
  await expect.poll(async () => (await counts(page)).held, { timeout: 60_000 }).toBe(3);
  const reopened = await counts(page);
  expect(reopened.framesInBlends).toBeLessThanOrEqual(1);
  expect(reopened.framesAhead).toBeGreaterThanOrEqual(2);
  console.log(JSON.stringify({ keyMeshesAhead: { idle, played, replay: replay.after, exportBytes: exported.bytes, reopened } }));
});
