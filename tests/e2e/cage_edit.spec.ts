// Edit cage mode with real input on the sample Man (17,495 vertices, 162-vertex cage): Tab,
// a mouse drag of a cage vertex, the D key, Ctrl+Z. Checked against independent references:
// the mesh file itself (the mesh stays at rest), the command-line tool binding the exported
// edited cage (the page's weights are the edited cage's), the wasm topology check run here in
// Node (the subdivided cage is closed, manifold, outward), and a second page opening the link.
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test, type Page } from '@playwright/test';
import { parseObj } from '../../web/core/obj_parser';
import { analyzeTopology } from '../../web/core/topology';
import { loadCoreModule } from '../../web/core/wasm_module';
import { openApp, positions } from './support/page';
import { diagonal, dragCageVertex } from './support/cage_gestures';

const WIDTH = 1100, HEIGHT = 750;
const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const manMesh = () => parseObj('man.obj', readFileSync(join(ROOT, 'public/samples/man.obj')));

function cli(args: string[]): Promise<string> {
  return new Promise((resolve, reject) =>
    execFile(process.execPath, [join(ROOT, 'bin/cagedeform.mjs'), ...args], { timeout: 120_000 }, (error, stdout, stderr) =>
      error ? reject(new Error(stderr || error.message)) : resolve(stdout),
    ),
  );
}

const editing = (page: Page) => page.evaluate(() => window.cageApp.cageEditing());
const exportObj = (page: Page, kind: 'mesh' | 'cage') => page.evaluate((k) => window.cageApp.exportObj(k), kind);

async function leaveAndBind(page: Page): Promise<void> {
  await page.keyboard.press('Tab');
  await expect.poll(() => editing(page)).toBe(false);
  await page.evaluate(() => window.cageApp.ready());
}

test.beforeEach(async ({ page }) => {
  await openApp(page, '?sample=man');
});

test('a vertex dragged in edit mode moves the rest cage, not the mesh; leaving binds the edited cage as the command-line tool does', async ({ page }) => {
  const mesh = manMesh();
  const before = await positions(page, 'cage');
  await page.locator('#viewport canvas').click({ position: { x: 5, y: HEIGHT - 100 } }); // focus the view, as a user would
  await page.keyboard.press('Tab');
  expect(await editing(page)).toBe(true);
  await expect(page.locator('#cage-edit-badge')).toBeVisible();
  await expect(page.locator('#cage-edit-badge')).toContainText('kept as displacements from the rest cage');
  await expect(page.locator('#status')).toHaveAttribute('data-mode', 'EDIT CAGE');
  const v = await dragCageVertex(page, 40, -25);
  const moved = await positions(page, 'cage');
  expect(Math.hypot(moved[3 * v] - before[3 * v], moved[3 * v + 1] - before[3 * v + 1], moved[3 * v + 2] - before[3 * v + 2])).toBeGreaterThan(1e-3);
  // The mesh shown is the file's rest mesh, bit for bit, while the cage moves.
  const shown = await positions(page, 'mesh');
  expect(shown).toEqual(Array.from(Float32Array.from(mesh.positions)));
  const restObj = await exportObj(page, 'cage');
  expect(restObj).toContain('edited rest cage');
  await leaveAndBind(page);
  const state = await page.evaluate(() => window.cageApp.state());
  expect(state.cage?.source).toBe('edited');
  expect(state.error).toBeNull();
  // The mesh document itself is unchanged: the deformed mesh at rest is W'·rest' ≈ the mesh.
  const atRest = await positions(page, 'mesh');
  const diag = diagonal(mesh.positions);
  let worst = 0;
  for (let i = 0; i < atRest.length; i++) worst = Math.max(worst, Math.abs(atRest[i] - mesh.positions[i]));
  expect(worst).toBeLessThan(1e-4 * diag);

  // A stretch, then the page's mesh against the CLI on the mesh and the exported edited cage.
  const field = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await field.click();
  await field.press('Control+a');
  await field.pressSequentially('1.4');
  await field.press('Enter');
  await expect.poll(async () => (await positions(page, 'mesh'))[0] !== atRest[0]).toBe(true);
  const posedObj = await exportObj(page, 'cage');
  const dir = mkdtempSync(join(tmpdir(), 'cage-edit-'));
  writeFileSync(join(dir, 'rest.obj'), restObj);
  writeFileSync(join(dir, 'posed.obj'), posedObj);
  await cli(['deform', join(ROOT, 'public/samples/man.obj'), join(dir, 'rest.obj'), join(dir, 'posed.obj'), '--out', join(dir, 'out.obj')]);
  const reference = parseObj('out.obj', readFileSync(join(dir, 'out.obj'))).positions;
  const page1 = await positions(page, 'mesh');
  expect(page1.length).toBe(reference.length);
  let diff = 0;
  for (let i = 0; i < reference.length; i++) diff = Math.max(diff, Math.abs(page1[i] - reference[i]));
  expect(diff).toBeLessThan(1e-5 * diag);
});

test('subdividing 10 selected faces keeps the cage closed, manifold, outward and enclosing; undo restores it exactly', async ({ page }) => {
  await page.keyboard.press('Tab');
  const triangles = await page.evaluate(() => Array.from(window.cageApp.cageTriangles()));
  const cageBefore = await positions(page, 'cage');
  // Corners of faces, added one face at a time while exactly the chosen faces have all corners selected.
  const chosen: number[] = [], selected = new Set<number>();
  const induced = (set: Set<number>) => {
    let count = 0;
    for (let t = 0; t < triangles.length; t += 3) if (set.has(triangles[t]) && set.has(triangles[t + 1]) && set.has(triangles[t + 2])) count++;
    return count;
  };
  for (let f = 0; f < triangles.length / 3 && chosen.length < 10; f++) {
    const trial = new Set([...selected, triangles[3 * f], triangles[3 * f + 1], triangles[3 * f + 2]]);
    if (induced(trial) === chosen.length + 1) {
      chosen.push(f);
      for (const v of trial) selected.add(v);
    }
  }
  expect(chosen.length).toBe(10);
  await page.evaluate((s) => window.cageApp.select(s), [...selected]);
  await page.keyboard.press('d');
  await expect(page.locator('#status')).toContainText('Subdivided 10 faces');
  const after = await page.evaluate(() => ({ triangles: window.cageApp.cageTriangles(), obj: window.cageApp.exportObj('cage') }));
  const edited = parseObj('edited.obj', after.obj);
  expect(edited.triangles.length / 3).toBeGreaterThanOrEqual(triangles.length / 3 + 30);
  const core = await loadCoreModule({ wasmBinary: readFileSync(join(ROOT, 'web/core/generated/cagedeform_core.wasm')) });
  expect(analyzeTopology(core, edited.positions, edited.triangles)).toMatchObject({
    boundaryEdges: 0, nonManifoldEdges: 0, inconsistentEdges: 0, nonManifoldVertices: 0, degenerateTriangles: 0, volumeSign: 1, components: 1,
  });
  await expect(page.locator('#cage-edit-badge')).toContainText(`${edited.positions.length / 3} vertices, ${edited.triangles.length / 3} triangles`);
  // Undo restores the old cage exactly; redo the subdivision again.
  await page.keyboard.press('Control+z');
  expect(await page.evaluate(() => Array.from(window.cageApp.cageTriangles()))).toEqual(triangles);
  expect(await positions(page, 'cage')).toEqual(cageBefore);
  await page.keyboard.press('Control+Shift+z');
  expect(Array.from(await page.evaluate(() => window.cageApp.cageTriangles()))).toEqual(Array.from(after.triangles));
  await leaveAndBind(page);
  const report = page.locator('.cage-report');
  await expect(report).toContainText(`${edited.positions.length / 3} vertices, ${edited.triangles.length / 3} triangles`);
  await expect(report).toContainText('closed yes · manifold yes · outward yes');
  await expect(report).toContainText('inside: 100.00%');
});

test('a link made after edits reopens the edited cage and the pose exactly', async ({ page, context }) => {
  await page.keyboard.press('Tab');
  const triangles = await page.evaluate(() => Array.from(window.cageApp.cageTriangles()));
  await page.evaluate((t) => window.cageApp.select([t[0], t[1], t[2], t[3], t[4], t[5]]), triangles);
  await page.keyboard.press('d');
  await dragCageVertex(page, -30, 20);
  const restObj = await exportObj(page, 'cage');
  await leaveAndBind(page);
  await dragCageVertex(page, 35, 10); // a pose on the edited cage
  const posed = await positions(page, 'cage');
  const link = await page.evaluate(() => window.cageApp.shareLink());
  expect(link).toContain('#v3.');

  const other = await context.newPage();
  await other.setViewportSize({ width: WIDTH, height: HEIGHT });
  await openApp(other, '?sample=spot' + link.slice(link.indexOf('#')));
  expect((await other.evaluate(() => window.cageApp.state())).cage?.source).toBe('edited');
  expect(await other.evaluate(() => Array.from(window.cageApp.cageTriangles()))).toEqual(await page.evaluate(() => Array.from(window.cageApp.cageTriangles())));
  const reopened = await positions(other, 'cage');
  const diag = diagonal(posed);
  for (let i = 0; i < posed.length; i++) expect(Math.abs(reopened[i] - posed[i])).toBeLessThan(1e-6 * diag);
  // The rest cage bit for bit: the edited rest cage each page exports in edit mode.
  await other.keyboard.press('Tab');
  const a = parseObj('a.obj', restObj), b = parseObj('b.obj', await exportObj(other, 'cage'));
  expect(Array.from(b.positions)).toEqual(Array.from(a.positions));
  expect(Array.from(b.triangles)).toEqual(Array.from(a.triangles));
});

test('Esc while the edited cage binds returns to edit mode with the edits kept; Tab binds it then', async ({ page }) => {
  await page.keyboard.press('Tab');
  await dragCageVertex(page, 30, 30);
  const edited = await positions(page, 'cage');
  await page.keyboard.press('Tab');
  await expect.poll(() => page.evaluate(() => window.cageApp.state().busy)).toBe(true);
  await page.keyboard.press('Escape');
  await expect.poll(() => page.evaluate(() => window.cageApp.state().busy)).toBe(false);
  expect(await editing(page)).toBe(true);
  expect(await positions(page, 'cage')).toEqual(edited);
  await expect(page.locator('#status')).toContainText('Still editing the cage; the edits are kept');
  expect((await page.evaluate(() => window.cageApp.state())).cage?.source).toBe('sample');
  await leaveAndBind(page);
  expect((await page.evaluate(() => window.cageApp.state())).cage?.source).toBe('edited');
  expect(await positions(page, 'cage')).toEqual(edited); // at rest, the pose is the edited rest cage
});

test('edits not yet bound survive a reload: the session records the edited cage, which the reload binds', async ({ page }) => {
  const before = await page.evaluate(() => Array.from(window.cageApp.cagePositionsExact()));
  await page.locator('#viewport canvas').click({ position: { x: 5, y: HEIGHT - 100 } });
  await page.keyboard.press('Tab');
  expect(await editing(page)).toBe(true);
  const v = await dragCageVertex(page, 40, -25);
  const edited = await page.evaluate(() => Array.from(window.cageApp.cagePositionsExact())); // the edited rest cage
  const triangles = await page.evaluate(() => Array.from(window.cageApp.cageTriangles()));
  expect(edited.slice(3 * v, 3 * v + 3)).not.toEqual(before.slice(3 * v, 3 * v + 3));
  expect((await page.evaluate(() => window.cageApp.saved())).failing).toBe(false);
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  await expect.poll(() => page.evaluate(() => window.cageApp.state().busy)).toBe(false);
  expect(await editing(page)).toBe(false);
  const state = await page.evaluate(() => window.cageApp.state());
  expect(state.cage?.source).toBe('edited');
  expect(await page.evaluate(() => Array.from(window.cageApp.cagePositionsExact()))).toEqual(edited);
  expect(await page.evaluate(() => Array.from(window.cageApp.cageTriangles()))).toEqual(triangles);
});
