// One undo history across edit cage mode, with real input on the sample Man (17,495 vertices,
// 162-vertex cage): a mouse drag poses the cage, Tab enters the mode, a drag moves the rest
// cage, Tab binds it; then Ctrl+Z binds the cage from before again (the posed mesh and cage
// back bit for bit), Ctrl+Z undoes the pose drag (the mesh at rest bit for bit), and two redos
// bring the edited cage with its pose back bit for bit. Plus Tab while panel controls have the
// focus (edit cage mode toggles, as in Blender; a text or number field keeps Tab). Sessions and
// links record what is shown: after the undo, the cage from before.
import { expect, test, type Page } from '@playwright/test';
import { appStarted, openApp } from './support/page';
import { dragCageVertex } from './support/cage_gestures';

const HEIGHT = 750;

/** What the page shows, exactly: the mesh as drawn, the cage (Float64), its faces and where it came from. */
async function shown(page: Page) {
  return page.evaluate(() => {
    const app = window.cageApp;
    return {
      mesh: Array.from(app.meshPositions()),
      cage: Array.from(app.cagePositionsExact()),
      triangles: Array.from(app.cageTriangles()),
      source: app.state().cage?.source,
    };
  });
}

const editing = (page: Page) => page.evaluate(() => window.cageApp.cageEditing());
const busy = (page: Page) => page.evaluate(() => window.cageApp.state().busy);

/** Presses `keys` and waits for the bind it starts (or none) to end. */
async function pressAndSettle(page: Page, keys: string): Promise<void> {
  await page.keyboard.press(keys);
  await expect.poll(() => busy(page)).toBe(false);
  await page.evaluate(() => window.cageApp.ready());
}

test.beforeEach(async ({ page }) => {
  await openApp(page, '?sample=man');
});

test('Ctrl+Z after leaving edit cage mode binds the cage from before with the pose; again undoes the pose drag; redo twice brings the edited cage back', async ({ page }) => {
  const atRest = await shown(page);
  await page.locator('#viewport canvas').click({ position: { x: 5, y: HEIGHT - 100 } }); // focus the view, as a user would
  await dragCageVertex(page, 40, -25); // a pose
  const posed = await shown(page);
  expect(posed.cage).not.toEqual(atRest.cage);
  expect(posed.mesh).not.toEqual(atRest.mesh);

  await page.keyboard.press('Tab');
  expect(await editing(page)).toBe(true);
  await dragCageVertex(page, -30, 20); // the rest cage
  await pressAndSettle(page, 'Tab');
  expect(await editing(page)).toBe(false);
  const edited = await shown(page);
  expect(edited.source).toBe('edited');
  expect(edited.cage).not.toEqual(posed.cage);

  // Undo the whole edit: the cage from before is bound again, the posed mesh back bit for bit.
  await pressAndSettle(page, 'Control+z');
  await expect(page.locator('#status')).toContainText('Undid edit cage');
  const undone = await shown(page);
  expect(undone.source).toBe('sample');
  expect(undone.triangles).toEqual(posed.triangles);
  expect(undone.cage).toEqual(posed.cage);
  expect(undone.mesh).toEqual(posed.mesh);

  // The posing step from before the mode is still there.
  await pressAndSettle(page, 'Control+z');
  expect(await shown(page)).toEqual(atRest);

  await pressAndSettle(page, 'Control+Shift+z');
  expect(await shown(page)).toEqual(posed);
  await pressAndSettle(page, 'Control+y');
  await expect(page.locator('#status')).toContainText('Redid edit cage');
  expect(await shown(page)).toEqual(edited);
  expect((await page.evaluate(() => window.cageApp.state())).error).toBeNull();

  // The session records what is shown: after undoing edit cage again, a reload brings the cage from before, posed.
  await pressAndSettle(page, 'Control+z');
  expect((await page.evaluate(() => window.cageApp.saved())).failing).toBe(false);
  await page.reload();
  await appStarted(page);
  const reloaded = await shown(page);
  expect(reloaded.source).toBe('sample');
  expect(reloaded.cage).toEqual(posed.cage);
  expect(reloaded.triangles).toEqual(posed.triangles);
  expect(reloaded.mesh).toEqual(posed.mesh);
});

test('Esc while an undo of edit cage binds leaves everything as it was; Ctrl+Z then brings back the cage, pose and keys from before (the link says so)', async ({ page }) => {
  const link = () => page.evaluate(() => window.cageApp.shareLink()); // mesh, cage, pose, keys, camera
  await page.locator('#viewport canvas').click({ position: { x: 5, y: HEIGHT - 100 } });
  await dragCageVertex(page, 40, -25);
  await page.keyboard.press('k'); // a key of the pose
  await expect.poll(() => page.evaluate(() => window.cageApp.keys().length)).toBe(1);
  const before = { shown: await shown(page), link: await link() };
  await page.keyboard.press('Tab');
  await dragCageVertex(page, 30, 30);
  await pressAndSettle(page, 'Tab');
  const edited = { shown: await shown(page), link: await link() };
  expect(edited.shown.source).toBe('edited');
  expect(edited.link).not.toBe(before.link);
  await page.keyboard.press('Control+z');
  await expect.poll(() => busy(page)).toBe(true);
  await page.keyboard.press('Escape');
  await expect.poll(() => busy(page)).toBe(false);
  await expect(page.locator('#status')).toContainText('Undo of edit cage did not finish (cancelled or failed); nothing changed');
  expect({ shown: await shown(page), link: await link() }).toEqual(edited);
  await pressAndSettle(page, 'Control+z');
  expect({ shown: await shown(page), link: await link() }).toEqual(before);
  expect(await page.evaluate(() => window.cageApp.keys().length)).toBe(1);
  // Below the step: the key, then the pose drag, then nothing.
  await page.keyboard.press('Control+z');
  await expect(page.locator('#status')).toContainText('Undid add key');
  await page.keyboard.press('Control+z');
  await expect(page.locator('#status')).toContainText('Undid vertex drag');
  await page.keyboard.press('Control+z');
  await expect(page.locator('#status')).toContainText('Nothing to undo');
});

test('inside edit cage mode Ctrl+Z undoes the mode\'s own steps only; leaving unchanged gives the posing history back', async ({ page }) => {
  await page.locator('#viewport canvas').click({ position: { x: 5, y: HEIGHT - 100 } });
  await dragCageVertex(page, 40, -25);
  const posed = await shown(page);
  await page.keyboard.press('Tab');
  const rest = await shown(page);
  await dragCageVertex(page, -30, 20);
  await page.keyboard.press('Control+z');
  expect((await shown(page)).cage).toEqual(rest.cage);
  await page.keyboard.press('Control+z');
  await expect(page.locator('#status')).toContainText('Nothing to undo in edit cage mode');
  await pressAndSettle(page, 'Tab'); // the cage is unchanged: no bind
  expect(await editing(page)).toBe(false);
  expect(await shown(page)).toEqual(posed);
  await page.keyboard.press('Control+z');
  expect((await shown(page)).mesh).not.toEqual(posed.mesh);
  expect((await shown(page)).cage).toEqual(rest.cage); // the pose drag undone: the cage at rest
});

test('Tab toggles edit cage mode while a panel checkbox or button has the focus; in a number field it moves the focus on', async ({ page }) => {
  const focused = () => page.evaluate(() => {
    const e = document.activeElement as HTMLInputElement | null;
    return e ? `${e.tagName}:${e.type ?? ''}:${e.closest('.lil-controller')?.textContent?.trim() ?? ''}` : '';
  });
  const checkbox = page.locator('.lil-controller', { hasText: 'Edit cage (Tab)' }).locator('input');
  await checkbox.click();
  expect(await editing(page)).toBe(true);
  const onCheckbox = await focused();
  expect(onCheckbox).toMatch(/^INPUT:checkbox:Edit cage/);
  await pressAndSettle(page, 'Tab');
  expect(await editing(page)).toBe(false); // left (nothing changed, so no bind)
  expect(await focused()).toBe(onCheckbox); // the focus did not move
  await expect(checkbox).not.toBeChecked();
  await pressAndSettle(page, 'Tab');
  expect(await editing(page)).toBe(true);
  await expect(checkbox).toBeChecked();
  await pressAndSettle(page, 'Tab');

  await page.locator('.lil-controller', { hasText: 'Reset pose' }).locator('button').click();
  await page.keyboard.press('Tab');
  expect(await editing(page)).toBe(true);
  await pressAndSettle(page, 'Tab');

  const field = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await field.click();
  const inField = await focused();
  expect(inField).toMatch(/Stretch x/);
  await page.keyboard.press('Tab');
  expect(await editing(page)).toBe(false);
  expect(await focused()).not.toBe(inField); // keyboard navigation of the fields still works
});

test('opening another sample while editing the cage ends the mode: the new mesh shows its own cage, posable and editable; the old session keeps the edits', async ({ page }) => {
  await page.locator('#viewport canvas').click({ position: { x: 5, y: HEIGHT - 100 } });
  await page.keyboard.press('Tab');
  expect(await editing(page)).toBe(true);
  await dragCageVertex(page, -30, 20); // an edit of Man's rest cage, not bound
  const editedMan = await page.evaluate(() => Array.from(window.cageApp.cagePositionsExact()));
  await page.locator('.lil-controller', { hasText: 'Sample' }).locator('select').selectOption({ label: 'Spot the cow (2,930 vertices)' });
  await expect.poll(async () => (await page.evaluate(() => window.cageApp.state())).mesh?.name).toContain('spot');
  await page.evaluate(() => window.cageApp.ready());
  expect(await editing(page)).toBe(false);
  await expect(page.locator('.lil-controller', { hasText: 'Edit cage' }).locator('input[type=checkbox]')).not.toBeChecked();
  await expect(page.locator('#status')).toContainText('Left edit cage mode');
  const spot = await shown(page);
  expect(spot.source).toBe('sample');
  // Posing works on Spot's cage (a drag moves its mesh), and the mode starts on it again.
  await page.locator('#viewport canvas').click({ position: { x: 5, y: HEIGHT - 100 } });
  await dragCageVertex(page, 30, -20);
  expect((await shown(page)).mesh).not.toEqual(spot.mesh);
  await page.keyboard.press('Tab');
  expect(await editing(page)).toBe(true);
  expect(await page.evaluate(() => window.cageApp.cageTriangles().length)).toBe(spot.triangles.length);
  await pressAndSettle(page, 'Tab');
  // Man's session kept the edits that were not bound: reopening it binds the edited cage.
  await page.locator('.lil-controller', { hasText: 'Recent sessions' }).locator('button').click();
  await page.locator('dialog.recent-sessions li', { hasText: 'man.obj' }).getByRole('button', { name: 'Open' }).click();
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'man.obj');
  await page.evaluate(() => window.cageApp.ready());
  const man = await shown(page);
  expect(man.source).toBe('edited');
  expect(man.cage).toEqual(editedMan);
});
