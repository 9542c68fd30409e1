// Joint and group handles, vertex drags, box selection, undo/redo, driven with real keyboard and
// mouse input on the default sample (Spot, 102-vertex cage). The hook is only read from (and
// used to project cage vertices to pixels); every edit is a gesture.
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { linkNamingFile, openApp, positions } from './support/page';
import {
  at, clickableVertices, cross, diagonal, dot, maxAbsDiff, norm, perp, projectCage, readObjFaces, referenceGroup,
  safeOnScreen, scale, sub, add, view, type Screen, type V3,
} from './support/cage_gestures';

const WIDTH = 1100, HEIGHT = 750;

const joint = (page: Page) => page.evaluate(() => window.cageApp.joint());
const selection = (page: Page) => page.evaluate(() => window.cageApp.selection());
const canvas = (page: Page) => page.locator('#viewport canvas');

async function clickWithKey(page: Page, key: string, p: Screen) {
  await page.keyboard.down(key);
  await page.mouse.click(p.x, p.y);
  await page.keyboard.up(key);
}

interface Handles {
  cage: number[];
  triangles: number[];
  screen: Screen[];
  n: V3;
  eye: V3;
  joint: number;
  click: number;
  group: number[];
  clickable: number[];
}

/** A joint and a click vertex, both clickable, whose group (computed here) is a proper part of the cage. */
async function chooseHandles(page: Page): Promise<Handles> {
  const file = readObjFaces('spot_cage200.obj');
  const cage = await positions(page, 'cage');
  // The app keeps the file's vertex order (so the file's faces are the app's cage topology).
  expect(maxAbsDiff(cage, file.positions)).toBeLessThan(1e-6);
  const screen = await projectCage(page);
  const { eye, direction } = await view(page);
  const clickable = clickableVertices(cage, screen, eye, WIDTH, HEIGHT);
  expect(clickable.length).toBeGreaterThan(4);
  const n = cage.length / 3;
  const diag = diagonal(cage);
  for (const c of clickable) {
    for (const j of clickable) {
      if (j === c || Math.hypot(screen[j].x - screen[c].x, screen[j].y - screen[c].y) < 90) continue;
      const ref = referenceGroup(cage, file.triangles, j, at(cage, c));
      if (ref.group.length >= 3 && ref.group.length <= n / 3 && ref.margin > 1e-4 * diag)
        return { cage, triangles: file.triangles, screen, n: direction, eye, joint: j, click: c, group: ref.group, clickable };
    }
  }
  throw new Error('no suitable joint / click pair on screen');
}

/** The screen point reached by turning `p` about `centre` by `degrees` and scaling by `s`, kept on screen. */
function turned(p: Screen, centre: Screen, degrees: number, s: number): Screen {
  const a = (degrees * Math.PI) / 180;
  const dx = p.x - centre.x, dy = p.y - centre.y;
  return { x: centre.x + s * (Math.cos(a) * dx - Math.sin(a) * dy), y: centre.y + s * (Math.sin(a) * dx + Math.cos(a) * dy) };
}

test.beforeEach(async ({ page }) => {
  await openApp(page);
});

test('J+click makes the cage vertex under the pointer the joint; S+click selects exactly the connected set within d_max', async ({ page }) => {
  const h = await chooseHandles(page);
  expect(await joint(page)).toBeNull();

  await page.keyboard.down('j');
  await expect(canvas(page)).toHaveCSS('cursor', 'crosshair');
  await page.mouse.click(h.screen[h.joint].x, h.screen[h.joint].y);
  await page.keyboard.up('j');
  expect(await joint(page)).toBe(h.joint);
  await expect(page.locator('#status')).toContainText(`Joint: cage vertex ${h.joint}`);

  await page.keyboard.down('s');
  await expect(canvas(page)).toHaveCSS('cursor', 'grab');
  await page.mouse.click(h.screen[h.click].x, h.screen[h.click].y);
  await page.keyboard.up('s');
  const selected = await selection(page);
  expect(selected.length).toBeGreaterThan(0);
  expect(selected).toEqual(h.group);
  expect(selected).not.toContain(h.joint);
  // A click is not a drag: nothing moved.
  expect(await positions(page, 'cage')).toEqual(h.cage);
});

test('the joint is cleared by J+click on it or by Esc; S+click without a joint asks for one', async ({ page }) => {
  const h = await chooseHandles(page);
  await clickWithKey(page, 's', h.screen[h.click]);
  await expect(page.locator('#status')).toContainText('Set a joint first');
  expect(await selection(page)).toEqual([]);

  await clickWithKey(page, 'j', h.screen[h.joint]);
  expect(await joint(page)).toBe(h.joint);
  await clickWithKey(page, 'j', h.screen[h.joint]);
  expect(await joint(page)).toBeNull();

  await clickWithKey(page, 'j', h.screen[h.joint]);
  await clickWithKey(page, 's', h.screen[h.click]);
  expect((await selection(page)).length).toBeGreaterThan(0);
  await page.keyboard.press('Escape');
  expect(await joint(page)).toBeNull();
  expect(await selection(page)).toEqual([]);
});

test('an S-drag turns the group about the joint in the view plane and scales it by the drag ratio; undo and redo are exact', async ({ page }) => {
  const h = await chooseHandles(page);
  const meshBefore = await positions(page, 'mesh');
  const diag = diagonal(h.cage);
  await clickWithKey(page, 'j', h.screen[h.joint]);

  const sc = h.screen[h.click], sj = h.screen[h.joint];
  let target = turned(sc, sj, 28, 1.3);
  if (!safeOnScreen(target, WIDTH, HEIGHT)) target = turned(sc, sj, -28, 0.75);
  expect(safeOnScreen(target, WIDTH, HEIGHT)).toBe(true);

  await page.keyboard.down('s');
  await page.mouse.move(sc.x, sc.y);
  await page.mouse.down();
  await page.mouse.move(target.x, target.y, { steps: 8 });
  await expect(canvas(page)).toHaveCSS('cursor', 'grabbing');
  // Mid-drag state (the moved-columns update), before the release's full recompute.
  const meshDuring = await positions(page, 'mesh');
  await page.mouse.up();
  await page.keyboard.up('s');
  expect(await selection(page)).toEqual(h.group);

  const cage = await positions(page, 'cage');
  const mesh = await positions(page, 'mesh');
  const inGroup = new Set(h.group);
  // The joint and every unselected vertex stay exactly where they were.
  for (let v = 0; v < cage.length / 3; v++) if (!inGroup.has(v)) expect(at(cage, v)).toEqual(at(h.cage, v));

  // θ and s from the clicked vertex (which is C_S), in the plane perpendicular to the view.
  const n = h.n;
  const J = at(h.cage, h.joint);
  const a = perp(sub(at(h.cage, h.click), J), n);
  const b = perp(sub(at(cage, h.click), J), n);
  const theta = Math.atan2(dot(n, cross(a, b)), dot(a, b));
  const s = norm(b) / norm(a);
  expect(Math.abs(theta)).toBeGreaterThan(0.15);
  expect(Math.abs(s - 1)).toBeGreaterThan(0.05);
  // Every selected vertex: same depth along the view, turned by the same θ, scaled by the same s.
  for (const v of h.group) {
    const d = sub(at(h.cage, v), J);
    const dp = perp(d, n);
    const expected = add(add(J, scale(n, dot(d, n))), scale(add(scale(dp, Math.cos(theta)), scale(cross(n, dp), Math.sin(theta))), s));
    expect(norm(sub(at(cage, v), expected))).toBeLessThan(1e-5 * diag);
  }
  // C_S went to the pointer.
  const p = await page.evaluate((c) => window.cageApp.project('cage', c), h.click);
  expect(Math.hypot(p.x - target.x, p.y - target.y)).toBeLessThan(1);

  // The mesh followed; the per-frame update agrees with the full recompute done on release.
  expect(maxAbsDiff(mesh, meshBefore)).toBeGreaterThan(1e-3 * diag);
  expect(maxAbsDiff(meshDuring, mesh)).toBeLessThan(1e-5 * diag);

  await page.keyboard.press('Control+z');
  expect(await positions(page, 'cage')).toEqual(h.cage);
  expect(await positions(page, 'mesh')).toEqual(meshBefore);
  await page.keyboard.press('Control+Shift+z');
  expect(await positions(page, 'cage')).toEqual(cage);
  expect(await positions(page, 'mesh')).toEqual(mesh);
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+y');
  expect(await positions(page, 'mesh')).toEqual(mesh);
});

test('a plain drag moves one cage vertex in the view plane to the pointer; Reset pose is undoable', async ({ page }) => {
  const h = await chooseHandles(page);
  const meshBefore = await positions(page, 'mesh');
  const diag = diagonal(h.cage);
  const v = h.click;
  const from = h.screen[v];
  const to = { x: from.x + 45, y: from.y - 35 };
  await page.mouse.move(from.x, from.y);
  await expect(canvas(page)).toHaveCSS('cursor', 'grab');
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 5 });
  await page.mouse.up();

  const cage = await positions(page, 'cage');
  for (let u = 0; u < cage.length / 3; u++) if (u !== v) expect(at(cage, u)).toEqual(at(h.cage, u));
  const moved = sub(at(cage, v), at(h.cage, v));
  expect(norm(moved)).toBeGreaterThan(1e-3 * diag);
  expect(Math.abs(dot(moved, h.n))).toBeLessThan(1e-5 * diag);
  const p = await page.evaluate((i) => window.cageApp.project('cage', i), v);
  expect(Math.hypot(p.x - to.x, p.y - to.y)).toBeLessThan(1);
  const mesh = await positions(page, 'mesh');
  expect(maxAbsDiff(mesh, meshBefore)).toBeGreaterThan(1e-4 * diag);

  await page.locator('.lil-gui button', { hasText: 'Reset pose' }).click();
  expect(await positions(page, 'cage')).toEqual(h.cage);
  expect(await positions(page, 'mesh')).toEqual(meshBefore);
  await page.keyboard.press('Control+z');
  expect(await positions(page, 'cage')).toEqual(cage);
  expect(await positions(page, 'mesh')).toEqual(mesh);
  await page.keyboard.press('Control+z');
  expect(await positions(page, 'cage')).toEqual(h.cage);
});

test('Shift+drag box-selects the projected cage vertices, Shift+click toggles one, dragging a selected vertex moves the selection', async ({ page }) => {
  const h = await chooseHandles(page);
  const diag = diagonal(h.cage);
  const c = h.screen[h.click];
  const rect = { x0: c.x - 60, y0: c.y - 50, x1: c.x + 60, y1: c.y + 50 };
  const inside = h.screen.flatMap((p, v) => (p.x >= rect.x0 && p.x <= rect.x1 && p.y >= rect.y0 && p.y <= rect.y1 ? [v] : []));
  expect(inside.length).toBeGreaterThanOrEqual(2);

  await page.keyboard.down('Shift');
  await page.mouse.move(rect.x0, rect.y0);
  await page.mouse.down();
  await page.mouse.move(rect.x1, rect.y1, { steps: 6 });
  await expect(page.locator('#selection-box')).toBeVisible();
  await page.mouse.up();
  expect(await selection(page)).toEqual(inside);
  // The camera did not orbit during the box drag.
  expect(await projectCage(page)).toEqual(h.screen);

  await page.mouse.click(c.x, c.y);
  expect(await selection(page)).toEqual(inside.filter((v) => v !== h.click));
  await page.mouse.click(c.x, c.y);
  await page.keyboard.up('Shift');
  expect(await selection(page)).toEqual(inside);

  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  await page.mouse.move(c.x - 30, c.y + 40, { steps: 5 });
  await page.mouse.up();
  const cage = await positions(page, 'cage');
  const offset = sub(at(cage, h.click), at(h.cage, h.click));
  expect(norm(offset)).toBeGreaterThan(1e-3 * diag);
  const selected = new Set(inside);
  for (let v = 0; v < cage.length / 3; v++) {
    if (selected.has(v)) expect(norm(sub(sub(at(cage, v), at(h.cage, v)), offset))).toBeLessThan(1e-5 * diag);
    else expect(at(cage, v)).toEqual(at(h.cage, v));
  }
  await page.keyboard.press('Control+z');
  expect(await positions(page, 'cage')).toEqual(h.cage);
});

test('a plain drag on empty space orbits the camera and edits nothing', async ({ page }) => {
  const h = await chooseHandles(page);
  // A start point with no cage vertex marker nearby.
  let start: Screen | null = null;
  for (let y = 120; y < HEIGHT - 120 && !start; y += 20)
    for (let x = 120; x < WIDTH - 350 && !start; x += 20)
      if (h.screen.every((p) => Math.hypot(p.x - x, p.y - y) > 25)) start = { x, y };
  expect(start).not.toBeNull();
  await page.mouse.move(start!.x, start!.y);
  await page.mouse.down();
  await page.mouse.move(start!.x + 100, start!.y + 40, { steps: 5 });
  await page.mouse.up();
  expect(await positions(page, 'cage')).toEqual(h.cage);
  expect(await projectCage(page)).not.toEqual(h.screen);
  await page.keyboard.press('Control+z');
  expect(await positions(page, 'cage')).toEqual(h.cage);
});

test('Esc does one thing at a time: cancels the running action, else the drag, else closes the help, else clears the handles', async ({ page }) => {
  const h = await chooseHandles(page);
  await clickWithKey(page, 'j', h.screen[h.joint]);
  await clickWithKey(page, 's', h.screen[h.click]);
  const group = await selection(page);
  expect(group.length).toBeGreaterThan(0);

  // A drag of a selected vertex, Esc with the button still down: the cage goes back, the handles stay.
  const c = h.screen[group[0]];
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  await page.mouse.move(c.x + 30, c.y - 25, { steps: 5 });
  expect(await positions(page, 'cage')).not.toEqual(h.cage);
  await page.keyboard.press('Escape');
  expect(await positions(page, 'cage')).toEqual(h.cage);
  await page.mouse.up();
  expect(await positions(page, 'cage')).toEqual(h.cage);
  await expect(page.locator('#status')).toContainText('Drag cancelled');
  expect(await selection(page)).toEqual(group);
  expect(await joint(page)).toBe(h.joint);

  // The help open: Esc closes it and leaves the handles.
  await page.keyboard.press('?');
  await expect(page.locator('#help-overlay')).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(page.locator('#help-overlay')).toBeHidden();
  expect(await selection(page)).toEqual(group);

  // An action running (a link waiting for its file): Esc cancels it, and only it.
  await page.evaluate((f) => (location.hash = f), await linkNamingFile('mine.obj', 'a'.repeat(64), new Float64Array(h.cage)));
  await expect(page.locator('#status')).toContainText('Waiting for mine.obj');
  await page.keyboard.press('Escape');
  await expect(page.locator('#status')).toContainText('cancelled');
  expect(await page.evaluate(() => window.cageApp.state().busy)).toBe(false);
  expect(await selection(page)).toEqual(group);
  expect(await joint(page)).toBe(h.joint);

  // Nothing else left: Esc clears the joint and the selection.
  await page.keyboard.press('Escape');
  expect(await joint(page)).toBeNull();
  expect(await selection(page)).toEqual([]);
});

test('keys typed into a panel field are the field\'s: J, S, K and Esc there edit no handle and store no key', async ({ page }) => {
  const h = await chooseHandles(page);
  await clickWithKey(page, 'j', h.screen[h.joint]);
  const field = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await field.focus();
  await page.keyboard.type('jsk');
  await page.keyboard.press('Escape');
  expect(await joint(page)).toBe(h.joint);
  expect(await page.evaluate(() => window.cageApp.keys())).toEqual([]);
});

test('the help overlay opens with ? or the ? button and closes with Esc', async ({ page }) => {
  const help = page.locator('#help-overlay');
  await expect(help).toBeHidden();
  await page.keyboard.press('?');
  await expect(help).toBeVisible();
  await expect(help).toContainText('Hold J + click');
  await expect(help).toContainText('Ctrl+Z');
  // The overlay's groups and rows are the README's gesture table, row for row (both come from the keymap).
  const shown = await help.evaluate((el) =>
    Array.from(el.querySelectorAll('h3, dt')).map((e) => (e.tagName === 'H3' ? `**${e.textContent}**` : `${e.textContent} | ${e.nextElementSibling?.textContent}`)),
  );
  const readme = readFileSync('README.md', 'utf8');
  const block = readme.slice(readme.indexOf('<!-- gestures:begin -->'), readme.indexOf('<!-- gestures:end -->'));
  const documented = block.split('\n').filter((l) => l.startsWith('| ')).slice(1)
    .map((l) => l.split(/(?<!\\)\|/).slice(1, -1).map((c) => c.trim().replace(/\\\|/g, '|')))
    .map(([a, b]) => (b === '' ? a : `${a} | ${b}`));
  expect(documented.length).toBeGreaterThan(10);
  expect(shown).toEqual(documented);
  await page.keyboard.press('Escape');
  await expect(help).toBeHidden();
  await page.locator('#help-button').click();
  await expect(help).toBeVisible();
  await help.getByRole('button', { name: 'Close help' }).click();
  await expect(help).toBeHidden();
});

test.describe('on a touch screen', () => {
  // No retry: a drag split in two undo steps must fail here, not pass on a second try.
  test.describe.configure({ retries: 0 });
  test.use({ hasTouch: true });

  test('the J and S buttons switch the mode; a tap sets the joint, a touch drag turns the group, the undo button reverts it', async ({ page }) => {
    const h = await chooseHandles(page);
    await page.locator('#handle-toolbar button', { hasText: 'J' }).tap();
    await expect(page.locator('#handle-toolbar button', { hasText: 'J' })).toHaveAttribute('aria-pressed', 'true');
    await page.touchscreen.tap(h.screen[h.joint].x, h.screen[h.joint].y);
    expect(await joint(page)).toBe(h.joint);

    await page.locator('#handle-toolbar button', { hasText: 'S' }).tap();
    await expect(page.locator('#handle-toolbar button', { hasText: 'S' })).toHaveAttribute('aria-pressed', 'true');
    const sc = h.screen[h.click], sj = h.screen[h.joint];
    let target = turned(sc, sj, 20, 1.15);
    if (!safeOnScreen(target, WIDTH, HEIGHT)) target = turned(sc, sj, -20, 0.85);
    const touch = await page.context().newCDPSession(page);
    // One finger (id 1) throughout. The page has no touch listeners, so the browser acknowledges
    // each touch event before the page has seen it: what the page did is read only after it says
    // so in the status line (the drag's end, the undo, the redo), never right after sending.
    await touch.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: sc.x, y: sc.y, id: 1 }] });
    for (let i = 1; i <= 6; i++) {
      const x = sc.x + ((target.x - sc.x) * i) / 6, y = sc.y + ((target.y - sc.y) * i) / 6;
      await touch.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y, id: 1 }] });
    }
    await touch.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await expect(page.locator('#status')).toContainText(`Moved ${h.group.length} cage vertices (Ctrl+Z to undo)`);
    expect(await selection(page)).toEqual(h.group);

    const cage = await positions(page, 'cage');
    const inGroup = new Set(h.group);
    for (let v = 0; v < cage.length / 3; v++) {
      if (inGroup.has(v)) continue;
      expect(at(cage, v)).toEqual(at(h.cage, v));
    }
    const p = await page.evaluate((c) => window.cageApp.project('cage', c), h.click);
    expect(Math.hypot(p.x - target.x, p.y - target.y)).toBeLessThan(1);

    // The whole touch drag is one undo step: one undo puts back the exact cage, a second finds nothing.
    // Two frames first, so the browser has finished with the drag's touch sequence (its acks)
    // before the next one starts (one full-suite run under load lost this tap).
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.locator('#handle-toolbar button[aria-label^="Undo"]').tap();
    await expect(page.locator('#status')).toContainText('Undid group drag.');
    expect(await positions(page, 'cage')).toEqual(h.cage);
    await page.locator('#handle-toolbar button[aria-label^="Undo"]').tap();
    await expect(page.locator('#status')).toContainText('Nothing to undo.');
    await page.locator('#handle-toolbar button[aria-label^="Redo"]').tap();
    await expect(page.locator('#status')).toContainText('Redid group drag.');
    expect(await positions(page, 'cage')).toEqual(cage);
  });
});

test('a drag whose pointer capture is taken away while the button is still down is cancelled, not recorded', async ({ page }) => {
  const h = await chooseHandles(page);
  const v = h.clickable[0], p = h.screen[v];
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(p.x + 30, p.y - 20, { steps: 5 });
  expect(await positions(page, 'cage')).not.toEqual(h.cage); // the drag is under way
  // Another element takes the pointer (what the browser does when it cancels a touch contact).
  await page.evaluate(() => document.body.setPointerCapture(1));
  await page.mouse.move(p.x + 60, p.y - 40, { steps: 5 });
  await page.mouse.up();
  await expect(page.locator('#status')).toContainText('Drag cancelled.');
  expect(await positions(page, 'cage')).toEqual(h.cage);
  await page.keyboard.press('Control+z');
  await expect(page.locator('#status')).toContainText('Nothing to undo.');
  expect(await positions(page, 'cage')).toEqual(h.cage);
});
