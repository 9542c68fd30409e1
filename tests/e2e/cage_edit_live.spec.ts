// Edit cage mode's live check at size: a 100,000-vertex torus in a 1,000-vertex torus cage. A
// mouse drag that pushes a cage vertex into the mesh gets the crossing triangles drawn for the
// cage where the pointer stopped (those around the moved vertex, and the mesh vertices now
// outside), and the tightness figures once it is still. How long after the pointer stopped
// they were drawn, the worker check's round trip and its time in the worker, and the main
// thread's long tasks during the drag are printed, never asserted (house rule: no speed asserted by timing).
import { expect, test } from '@playwright/test';
import { torusObj } from '../support/torus';

const WIDTH = 1100, HEIGHT = 750;

/** A torus cage (R = 1, r = 0.5; around × tube vertices) around tests/support/torus.ts's mesh (r ≤ 0.3675). */
function torusCageObj(around: number, tube: number): string {
  const lines: string[] = [];
  for (let i = 0; i < around; i++) {
    const u = (2 * Math.PI * i) / around;
    for (let j = 0; j < tube; j++) {
      const v = (2 * Math.PI * j) / tube;
      lines.push(`v ${(1 + 0.5 * Math.cos(v)) * Math.cos(u)} ${(1 + 0.5 * Math.cos(v)) * Math.sin(u)} ${0.5 * Math.sin(v)}`);
    }
  }
  const id = (i: number, j: number) => 1 + (i % around) * tube + (j % tube);
  for (let i = 0; i < around; i++)
    for (let j = 0; j < tube; j++) lines.push(`f ${id(i, j)} ${id(i + 1, j)} ${id(i + 1, j + 1)}`, `f ${id(i, j)} ${id(i + 1, j + 1)} ${id(i, j + 1)}`);
  return lines.join('\n') + '\n';
}

test('a drag into the mesh draws the crossing triangles and the outside vertices for the cage where the pointer stopped; timings printed', async ({ page }) => {
  test.setTimeout(600_000);
  const mesh = Buffer.from(torusObj(400, 250));
  const cage = Buffer.from(torusCageObj(50, 20));
  await page.route('**/live-test/torus100k.obj', (route) => route.fulfill({ body: mesh, contentType: 'text/plain' }));
  await page.route('**/live-test/torus-cage.obj', (route) => route.fulfill({ body: cage, contentType: 'text/plain' }));
  await page.goto('/');
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  const target = page.locator('.lil-controller', { hasText: 'Target faces' }).locator('input');
  await target.fill('200');
  await target.press('Enter');
  expect(
    await page.evaluate(async () => {
      const get = async (name: string) => new Uint8Array(await (await fetch('/live-test/' + name)).arrayBuffer());
      return (await window.cageApp.loadFile('torus100k.obj', await get('torus100k.obj'), 'mesh')) && window.cageApp.loadFile('torus-cage.obj', await get('torus-cage.obj'), 'cage');
    }),
  ).toBe(true);
  const state = await page.evaluate(() => window.cageApp.state());
  expect(state.mesh?.vertexCount).toBe(100_000);
  expect(state.cage?.vertexCount).toBe(1000);

  await page.locator('#viewport canvas').click({ position: { x: 5, y: HEIGHT - 100 } });
  await page.keyboard.press('Tab');
  await expect.poll(() => page.evaluate(() => window.cageApp.liveCheck()?.shownAt ?? -1)).toBeGreaterThan(0);
  expect(await page.evaluate(() => window.cageApp.liveCheck())).toMatchObject({ outside: 0, crossing: [] });

  // An outer-equator cage vertex whose tube centre lies in its view plane (the cage vertex
  // opposite it on its meridian does too): dragging it to the midpoint of the two projections
  // puts it at the tube centre, inside the mesh.
  const choice = await page.evaluate(({ width, height }) => {
    const app = window.cageApp;
    const p = app.cagePositions();
    const { direction } = app.view();
    const tube = 20;
    let best = -1, bestScore = Infinity;
    for (let v = 0; v < p.length / 3; v++) {
      const x = p[3 * v], y = p[3 * v + 1], z = p[3 * v + 2];
      const radius = Math.hypot(x, y);
      if (radius < 1.45 || Math.abs(z) > 1e-6) continue;
      const score = Math.abs((x / radius - x) * direction[0] + (y / radius - y) * direction[1]);
      const s = app.project('cage', v);
      if (s.x < 100 || s.x > width - 320 || s.y < 100 || s.y > height - 120 || score >= bestScore) continue;
      best = v;
      bestScore = score;
    }
    const opposite = Math.floor(best / tube) * tube + ((best % tube) + tube / 2) % tube;
    const a = app.project('cage', best), b = app.project('cage', opposite);
    return { vertex: best, from: a, to: { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 } };
  }, { width: WIDTH, height: HEIGHT });
  expect(choice.vertex).toBeGreaterThanOrEqual(0);
  const { from, to } = choice;

  await page.evaluate(() => {
    const w = window as unknown as { longTasks: number[]; lastMove: number };
    w.longTasks = [];
    w.lastMove = 0;
    new PerformanceObserver((list) => { for (const e of list.getEntries()) w.longTasks.push(e.duration); }).observe({ type: 'longtask' });
    document.querySelector('#viewport')!.addEventListener('pointermove', (e) => (w.lastMove = (e as PointerEvent).timeStamp), { capture: true });
  });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  const steps = 20;
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
    await page.waitForTimeout(30);
  }
  // The pointer stops (button still down): the crossing triangles arrive for this cage.
  await expect.poll(() => page.evaluate(() => window.cageApp.liveCheck()!.current), { timeout: 30_000 }).toBe(true);
  const final = await page.evaluate(() => Array.from(window.cageApp.cagePositions()));
  const after = await page.evaluate(() => {
    const w = window as unknown as { longTasks: number[]; lastMove: number };
    return { live: window.cageApp.liveCheck()!, lastMove: w.lastMove, longTasks: w.longTasks };
  });
  await page.mouse.up();
  console.log(JSON.stringify({
    drawnAfterPointerStoppedMs: +(after.live.shownAt - after.lastMove).toFixed(1), checkRoundTripMs: +after.live.checkMs.toFixed(1),
    checkInWorkerMs: +after.live.computeMs.toFixed(1),
    meshVerticesTested: after.live.testedVertices, crossing: after.live.crossing.length, outside: after.live.outside,
    longTasksMs: after.longTasks.map((d) => Math.round(d)),
  }));
  // The check drawn is of the cage where the pointer stopped (drawn after it stopped, cage unchanged since).
  expect(after.live.shownAt).toBeGreaterThan(after.lastMove);
  expect(Array.from(await page.evaluate(() => window.cageApp.cagePositions()))).toEqual(final);
  // Incremental: only the mesh vertices near the moved triangles were tested again.
  expect(after.live.testedVertices).toBeLessThan(100_000);
  // The crossing triangles are among those around the moved vertex; mesh vertices now poke out.
  const triangles = await page.evaluate(() => Array.from(window.cageApp.cageTriangles()));
  expect(after.live.crossing.length).toBeGreaterThan(0);
  for (const t of after.live.crossing) expect([triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]]).toContain(choice.vertex);
  expect(after.live.outside).toBeGreaterThan(0);
  // For comparison, the long tasks of an orbit of the same length (rendering alone, no check).
  await page.evaluate(() => ((window as unknown as { longTasks: number[] }).longTasks = []));
  await page.mouse.move(30, HEIGHT - 140);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(30 + (60 * i) / steps, HEIGHT - 140);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
  await page.waitForTimeout(300);
  console.log(JSON.stringify({ orbitLongTasksMs: (await page.evaluate(() => (window as unknown as { longTasks: number[] }).longTasks)).map((d) => Math.round(d)) }));
  // Still: the tightness figures of the cage report follow.
  await expect.poll(() => page.evaluate(() => window.cageApp.liveCheck()!.tightness?.meanDistance ?? -1), { timeout: 60_000 }).toBeGreaterThan(0);
  await expect(page.locator('#cage-edit-badge')).toContainText(`${after.live.crossing.length} cage triangles cross the mesh`);
});
