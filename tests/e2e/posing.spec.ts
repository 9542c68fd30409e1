// Posing tools on the `man` sample with real keyboard and mouse input: modal G/R/S with axis
// locks and typed numbers, cancel, the gizmo, mirror editing, soft selection. The hook is only
// read from (positions, projections, settings); every edit is a gesture or a panel control.
import { expect, test, type Page } from '@playwright/test';
import { openApp, positions } from './support/page';
import { at, clickableVertices, diagonal, projectCage, readObjFaces, view, type Screen, type V3 } from './support/cage_gestures';

const WIDTH = 1100, HEIGHT = 750;

const exact = (page: Page) => page.evaluate(() => Array.from(window.cageApp.cagePositionsExact()));
const selection = (page: Page) => page.evaluate(() => window.cageApp.selection());

/** `count` clickable cage vertices at least 25 px apart on screen, Shift+clicked into the selection. */
async function selectSome(page: Page, count: number): Promise<number[]> {
  const cage = await positions(page, 'cage');
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const chosen: number[] = [];
  for (const v of clickableVertices(cage, screen, eye, WIDTH, HEIGHT)) {
    if (screen[v].x > WIDTH - 300) continue; // clear of the panel
    if (chosen.every((c) => Math.hypot(screen[c].x - screen[v].x, screen[c].y - screen[v].y) > 25)) chosen.push(v);
    if (chosen.length === count) break;
  }
  expect(chosen.length).toBe(count);
  for (const v of chosen) await shiftClick(page, screen[v]);
  expect(await selection(page)).toEqual([...chosen].sort((a, b) => a - b));
  return chosen;
}

async function shiftClick(page: Page, p: Screen) {
  await page.keyboard.down('Shift');
  await page.mouse.click(p.x, p.y);
  await page.keyboard.up('Shift');
}

/** Chooses a value in one of the panel's "Pose tools" menus, like a person does. */
async function choose(page: Page, label: string, option: string) {
  const row = page.locator('.lil-controller').filter({ has: page.locator('.lil-name', { hasText: new RegExp(`^${label}$`) }) });
  await row.locator('select').selectOption({ label: option });
}

async function typeNumber(page: Page, label: string, value: number) {
  const row = page.locator('.lil-controller').filter({ has: page.locator('.lil-name', { hasText: new RegExp(`^${label}`) }) });
  const input = row.locator('input');
  await input.fill(String(value));
  await input.press('Enter');
}

/** Walks out from the pivot along the screen direction of +y until the pointer is over the gizmo's Y handle. */
async function findYHandle(page: Page, centre: V3): Promise<{ grab: Screen; dir: Screen }> {
  const o = await page.evaluate((c) => window.cageApp.projectPoint(c), centre);
  const up = await page.evaluate((c) => window.cageApp.projectPoint([c[0], c[1] + 0.01, c[2]]), centre);
  const len = Math.hypot(up.x - o.x, up.y - o.y);
  expect(len).toBeGreaterThan(0.5); // the y axis is not pointing at the camera
  const dir = { x: (up.x - o.x) / len, y: (up.y - o.y) / len };
  for (let d = 10; d < 200; d += 4) {
    const p = { x: o.x + d * dir.x, y: o.y + d * dir.y };
    await page.mouse.move(p.x, p.y);
    if ((await page.evaluate(() => window.cageApp.gizmoAxis())) === 'Y') return { grab: p, dir };
  }
  throw new Error('no Y handle found along the projected y axis');
}

test.beforeEach(async ({ page }) => {
  await openApp(page, '?sample=man');
});

test('G X 0.1 Enter moves exactly the selection by 0.1 along x; undo puts it back bit for bit', async ({ page }) => {
  const chosen = await selectSome(page, 3);
  const before = await exact(page);
  await page.mouse.move(300, 380);
  await page.keyboard.press('g');
  await page.mouse.move(340, 360, { steps: 3 }); // the pointer moves; the typed number wins
  await page.keyboard.press('x');
  await page.keyboard.type('0.1');
  await expect(page.locator('#status')).toContainText('[0.1]');
  await page.keyboard.press('Enter');
  const after = await exact(page);
  const moved = new Set(chosen);
  for (let v = 0; v < before.length / 3; v++) {
    if (!moved.has(v)) {
      expect(at(after, v)).toEqual(at(before, v));
      continue;
    }
    expect(Math.abs(after[3 * v] - before[3 * v] - 0.1)).toBeLessThan(1e-6);
    expect(after[3 * v + 1]).toBe(before[3 * v + 1]);
    expect(after[3 * v + 2]).toBe(before[3 * v + 2]);
  }
  await page.keyboard.press('Control+z');
  expect(await exact(page)).toEqual(before);
});

test('R Z 90 Enter turns the selection a quarter turn about z through its centre', async ({ page }) => {
  const chosen = await selectSome(page, 3);
  const before = await exact(page);
  const centre = [0, 1, 2].map((k) => chosen.reduce((s, v) => s + before[3 * v + k], 0) / chosen.length);
  await page.mouse.move(300, 380);
  await page.keyboard.press('r');
  await page.keyboard.press('z');
  await page.keyboard.type('90');
  await page.keyboard.press('Enter');
  const after = await exact(page);
  for (let v = 0; v < before.length / 3; v++) {
    const p = at(before, v), q = at(after, v);
    if (!chosen.includes(v)) {
      expect(q).toEqual(p);
      continue;
    }
    // Counter-clockwise about +z: (dx, dy) → (−dy, dx).
    const dx = p[0] - centre[0], dy = p[1] - centre[1];
    expect(Math.abs(q[0] - (centre[0] - dy))).toBeLessThan(1e-6);
    expect(Math.abs(q[1] - (centre[1] + dx))).toBeLessThan(1e-6);
    expect(Math.abs(q[2] - p[2])).toBeLessThan(1e-6);
  }
});

test('Esc and right-click cancel a modal transform with the pose restored bit for bit; Backspace edits the typed number', async ({ page }) => {
  await selectSome(page, 2);
  const before = await exact(page);
  const meshBefore = await positions(page, 'mesh');
  await page.mouse.move(300, 380);
  await page.keyboard.press('g');
  await page.mouse.move(380, 300, { steps: 5 });
  expect(await exact(page)).not.toEqual(before); // it follows the pointer
  await page.keyboard.press('Escape');
  expect(await exact(page)).toEqual(before);
  expect(await positions(page, 'mesh')).toEqual(meshBefore);

  await page.keyboard.press('s');
  await page.keyboard.type('2.5');
  await page.keyboard.press('Backspace');
  await expect(page.locator('#status')).toContainText('[2.]');
  expect(await exact(page)).not.toEqual(before);
  await page.mouse.click(300, 380, { button: 'right' });
  expect(await exact(page)).toEqual(before);
  expect(await page.evaluate(() => window.cageApp.undo())).toBe(false); // nothing was recorded
});

test('a gizmo drag along its y arrow changes only y, by one undo step', async ({ page }) => {
  const chosen = await selectSome(page, 3);
  await choose(page, 'Gizmo', 'Move');
  const before = await exact(page);
  const centre = [0, 1, 2].map((k) => chosen.reduce((s, v) => s + before[3 * v + k], 0) / chosen.length) as V3;
  const { grab, dir } = await findYHandle(page, centre);
  await page.mouse.down();
  await page.mouse.move(grab.x + 60 * dir.x + 15, grab.y + 60 * dir.y, { steps: 6 });
  await page.mouse.up();
  const after = await exact(page);
  let movedY = 0;
  for (let v = 0; v < before.length / 3; v++) {
    expect(after[3 * v]).toBe(before[3 * v]);
    expect(after[3 * v + 2]).toBe(before[3 * v + 2]);
    if (chosen.includes(v)) movedY = after[3 * v + 1] - before[3 * v + 1];
    else expect(after[3 * v + 1]).toBe(before[3 * v + 1]);
  }
  expect(Math.abs(movedY)).toBeGreaterThan(1e-3);
  for (const v of chosen) expect(Math.abs(after[3 * v + 1] - before[3 * v + 1] - movedY)).toBeLessThan(1e-12);
  expect(await page.evaluate(() => window.cageApp.undo())).toBe(true);
  expect(await exact(page)).toEqual(before);
});

/** Mirror pairs computed here from the files: nearest vertex to the reflection across x = c, within a quarter of the mean edge. */
function referencePairs(cage: number[], triangles: number[], c: number): Int32Array {
  const edges = new Map<string, number>();
  for (let t = 0; t < triangles.length; t += 3)
    for (let k = 0; k < 3; k++) {
      const a = triangles[t + k], b = triangles[t + ((k + 1) % 3)];
      edges.set(`${Math.min(a, b)},${Math.max(a, b)}`, Math.hypot(...[0, 1, 2].map((i) => cage[3 * a + i] - cage[3 * b + i])));
    }
  const mean = [...edges.values()].reduce((s, x) => s + x, 0) / edges.size;
  const n = cage.length / 3;
  const partner = new Int32Array(n).fill(-1);
  for (let v = 0; v < n; v++) {
    const r = [2 * c - cage[3 * v], cage[3 * v + 1], cage[3 * v + 2]];
    let best = -1, bestD = Infinity;
    for (let w = 0; w < n; w++) {
      const d = Math.hypot(cage[3 * w] - r[0], cage[3 * w + 1] - r[1], cage[3 * w + 2] - r[2]);
      if (d < bestD) (bestD = d), (best = w);
    }
    if (bestD <= mean / 4) partner[v] = best;
  }
  return partner;
}

test('mirror X on the shipped man cage pairs every vertex whose reflection is within a quarter of the mean edge of another', async ({ page }) => {
  const file = readObjFaces('man_cage320.obj');
  const mesh = readObjFaces('man.obj');
  const xs = mesh.positions.filter((_, i) => i % 3 === 0);
  const c = (Math.min(...xs) + Math.max(...xs)) / 2;
  const reference = referencePairs(file.positions, file.triangles, c);
  await choose(page, 'Mirror', 'X');
  const partners = await page.evaluate(() => Array.from(window.cageApp.mirrorPartners() ?? []));
  expect(partners).toEqual(Array.from(reference));
  const unpaired = partners.filter((m) => m < 0).length;
  await expect(page.locator('#status')).toContainText(`${partners.length - unpaired} of ${partners.length} cage vertices paired, ${unpaired} unpaired`);
});

/** A box cage around the man, subdivided into a grid that is symmetric about x = 0: OBJ text. */
function symmetricBoxCage(lo: V3, hi: V3, cells: V3): string {
  const lines: string[] = [];
  const index = new Map<string, number>();
  const vertex = (i: number, j: number, k: number) => {
    const key = `${i},${j},${k}`;
    if (!index.has(key)) {
      index.set(key, index.size + 1);
      // x from the centre outwards (−x exactly mirrors x), y and z across the box.
      const u = (2 * i - cells[0]) / cells[0];
      lines.push(`v ${u * hi[0]} ${lo[1] + ((hi[1] - lo[1]) * j) / cells[1]} ${lo[2] + ((hi[2] - lo[2]) * k) / cells[2]}`);
    }
    return index.get(key)!;
  };
  const faces: number[][] = [];
  const quad = (a: number, b: number, c: number, d: number) => faces.push([a, b, c], [a, c, d]);
  const [X, Y, Z] = cells;
  for (let j = 0; j < Y; j++) for (let k = 0; k < Z; k++) {
    quad(vertex(0, j, k), vertex(0, j, k + 1), vertex(0, j + 1, k + 1), vertex(0, j + 1, k));
    quad(vertex(X, j, k), vertex(X, j + 1, k), vertex(X, j + 1, k + 1), vertex(X, j, k + 1));
  }
  for (let i = 0; i < X; i++) for (let k = 0; k < Z; k++) {
    quad(vertex(i, 0, k), vertex(i + 1, 0, k), vertex(i + 1, 0, k + 1), vertex(i, 0, k + 1));
    quad(vertex(i, Y, k), vertex(i, Y, k + 1), vertex(i + 1, Y, k + 1), vertex(i + 1, Y, k));
  }
  for (let i = 0; i < X; i++) for (let j = 0; j < Y; j++) {
    quad(vertex(i, j, 0), vertex(i, j + 1, 0), vertex(i + 1, j + 1, 0), vertex(i + 1, j, 0));
    quad(vertex(i, j, Z), vertex(i + 1, j, Z), vertex(i + 1, j + 1, Z), vertex(i, j + 1, Z));
  }
  return lines.join('\n') + '\n' + faces.map((f) => `f ${f.join(' ')}`).join('\n') + '\n';
}

test('mirror X: an S-drag of the left side of a symmetric cage moves the right side by the mirrored displacement; undo reverts both', async ({ page }) => {
  const mesh = readObjFaces('man.obj');
  const lo = [0, 1, 2].map((k) => Math.min(...mesh.positions.filter((_, i) => i % 3 === k)) - 0.05) as V3;
  const hi = [0, 1, 2].map((k) => Math.max(...mesh.positions.filter((_, i) => i % 3 === k)) + 0.05) as V3;
  expect((lo[0] + hi[0]) / 2).toBeCloseTo(0, 12); // the man's box is centred on x = 0
  const obj = symmetricBoxCage(lo, hi, [6, 2, 10]);
  expect(await page.evaluate((text) => window.cageApp.loadFile('box_cage.obj', Array.from(new TextEncoder().encode(text)), 'cage'), obj)).toBe(true);
  await page.evaluate(() => window.cageApp.ready());
  await choose(page, 'Mirror', 'X');
  const partners = await page.evaluate(() => Array.from(window.cageApp.mirrorPartners() ?? []));
  const rest = await exact(page);
  expect(partners.every((m) => m >= 0)).toBe(true);
  for (let v = 0; v < partners.length; v++) expect(rest[3 * partners[v]] + rest[3 * v]).toBe(0);

  // Joint and click on the left side (x < 0), both on the front face as seen.
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const clickable = clickableVertices(rest, screen, eye, WIDTH, HEIGHT).filter((v) => screen[v].x < WIDTH - 300);
  const left = clickable.filter((v) => rest[3 * v] < -0.05);
  const joint = left.find((v) => Math.abs(rest[3 * v + 2]) < 0.15)!;
  const click = left.filter((v) => rest[3 * v + 2] < rest[3 * joint + 2] - 0.2).sort((a, b) => rest[3 * a] - rest[3 * b])[0];
  expect(joint).toBeDefined();
  expect(click).toBeDefined();
  await page.keyboard.down('j');
  await page.mouse.click(screen[joint].x, screen[joint].y);
  await page.keyboard.up('j');
  await page.keyboard.down('s');
  await page.mouse.move(screen[click].x, screen[click].y);
  await page.mouse.down();
  await page.mouse.move(screen[click].x + 40, screen[click].y - 30, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.up('s');
  const group = await selection(page);
  expect(group.length).toBeGreaterThan(0);
  const after = await exact(page);
  const diag = diagonal(rest);
  const inGroup = new Set(group);
  let moved = 0;
  for (const v of group) {
    const d = [0, 1, 2].map((k) => after[3 * v + k] - rest[3 * v + k]);
    if (Math.hypot(...d) > 1e-3 * diag) moved++;
    const m = partners[v];
    if (inGroup.has(m)) continue;
    const e = [0, 1, 2].map((k) => after[3 * m + k] - rest[3 * m + k]);
    expect(Math.abs(e[0] + d[0])).toBeLessThan(1e-6 * diag);
    expect(Math.abs(e[1] - d[1])).toBeLessThan(1e-6 * diag);
    expect(Math.abs(e[2] - d[2])).toBeLessThan(1e-6 * diag);
  }
  expect(moved).toBeGreaterThan(0);
  // Every vertex neither in the group nor a partner of one stays.
  const mirrored = new Set(group.map((v) => partners[v]));
  for (let v = 0; v < partners.length; v++) if (!inGroup.has(v) && !mirrored.has(v)) expect(at(after, v)).toEqual(at(rest, v));
  expect(await page.evaluate(() => window.cageApp.undo())).toBe(true);
  expect(await exact(page)).toEqual(rest);
});

test('Cage → Symmetry "Mirror X" then Generate cage on man: at least 95 % of the cage pairs under Mirror X; an S-drag of a group on the −x arm mirrors onto the +x arm; one undo reverts both', async ({ page }) => {
  test.setTimeout(240_000); // the generator runs in the page's worker on a shared machine
  const mesh = readObjFaces('man.obj');
  const xs = mesh.positions.filter((_, i) => i % 3 === 0);
  const c = (Math.min(...xs) + Math.max(...xs)) / 2; // the man's left-right axis is x; the mirror plane is x = c
  const targetFaces = page.locator('.lil-controller', { hasText: 'Target faces' }).locator('input');
  await targetFaces.fill('400');
  await targetFaces.press('Enter');
  await choose(page, 'Symmetry', 'Mirror X');
  await page.locator('.lil-controller', { hasText: 'Generate cage' }).locator('button').click();
  await page.waitForFunction(() => window.cageApp.state().cage?.source === 'generated', undefined, { timeout: 120_000 });
  await page.evaluate(() => window.cageApp.ready());
  const faces = (await page.evaluate(() => window.cageApp.state())).cage!.triangleCount;

  await choose(page, 'Mirror', 'X');
  const rest = await exact(page);
  const triangles = await page.evaluate(() => Array.from(window.cageApp.cageTriangles()));
  const partners = await page.evaluate(() => Array.from(window.cageApp.mirrorPartners() ?? []));
  expect(partners).toEqual(Array.from(referencePairs(rest, triangles, c)));
  const count = partners.length, paired = partners.filter((m) => m >= 0).length;
  console.log(`man, generated ${faces} faces, symmetry x: ${paired} of ${count} vertices pair`);
  expect(paired).toBeGreaterThanOrEqual(0.95 * count);
  await expect(page.locator('#status')).toContainText(`${paired} of ${count} cage vertices paired, ${count - paired} unpaired`);

  // The arm on the −x side: the click at its clickable vertex farthest out in −x (the elbow in the
  // default view), the joint the clickable −x vertex nearest the click that is 60 px away, with
  // the ball of radius |click − joint| about the click (where the group grows) clear of the plane.
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const half = Math.max(...xs) - c;
  const left = clickableVertices(rest, screen, eye, WIDTH, HEIGHT).filter((v) => rest[3 * v] < c - 0.3 * half);
  const click = left.filter((v) => partners[v] >= 0 && partners[v] !== v).sort((a, b) => rest[3 * a] - rest[3 * b])[0];
  expect(click).toBeDefined();
  const distance = (v: number) => Math.hypot(rest[3 * v] - rest[3 * click], rest[3 * v + 1] - rest[3 * click + 1], rest[3 * v + 2] - rest[3 * click + 2]);
  const joint = left.filter((v) => rest[3 * click] + distance(v) < c - 0.2 * half && Math.hypot(screen[v].x - screen[click].x, screen[v].y - screen[click].y) > 60)
    .sort((a, b) => distance(a) - distance(b))[0];
  expect(joint).toBeDefined();
  await page.keyboard.down('j');
  await page.mouse.click(screen[joint].x, screen[joint].y);
  await page.keyboard.up('j');
  await page.keyboard.down('s');
  await page.mouse.move(screen[click].x, screen[click].y);
  await page.mouse.down();
  await page.mouse.move(screen[click].x + 30, screen[click].y - 40, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.up('s');
  const group = await selection(page);
  expect(group.length).toBeGreaterThan(0);
  expect(group.every((v) => rest[3 * v] < c)).toBe(true); // all of it on the left
  const after = await exact(page);
  const diag = diagonal(rest);
  const inGroup = new Set(group);
  let mirroredMoves = 0;
  for (const v of group) {
    const m = partners[v];
    if (m < 0 || inGroup.has(m)) continue;
    const d = [0, 1, 2].map((k) => after[3 * v + k] - rest[3 * v + k]);
    const e = [0, 1, 2].map((k) => after[3 * m + k] - rest[3 * m + k]);
    if (Math.hypot(...d) > 1e-3 * diag) mirroredMoves++;
    expect(Math.abs(e[0] + d[0])).toBeLessThan(1e-6 * diag);
    expect(Math.abs(e[1] - d[1])).toBeLessThan(1e-6 * diag);
    expect(Math.abs(e[2] - d[2])).toBeLessThan(1e-6 * diag);
  }
  expect(mirroredMoves).toBeGreaterThan(0);
  console.log(`S-drag of ${group.length} vertices on the −x arm, ${mirroredMoves} mirrored onto +x partners`);
  const mirrored = new Set(group.map((v) => partners[v]).filter((m) => m >= 0));
  for (let v = 0; v < count; v++) if (!inGroup.has(v) && !mirrored.has(v)) expect(at(after, v)).toEqual(at(rest, v));
  await page.keyboard.press('Control+z');
  expect(await exact(page)).toEqual(rest);
});

test('soft selection: a move of one vertex with radius r moves each vertex within r by the falloff of its distance, none beyond', async ({ page }) => {
  const [v] = await selectSome(page, 1);
  const r = 0.3;
  await typeNumber(page, 'Soft radius', r);
  await choose(page, 'Falloff', 'Linear');
  const before = await exact(page);
  await page.mouse.move(300, 380);
  await page.keyboard.press('g');
  await page.keyboard.press('y');
  await page.keyboard.type('0.05');
  await page.keyboard.press('Enter');
  const after = await exact(page);
  let inside = 0;
  for (let w = 0; w < before.length / 3; w++) {
    const d = Math.hypot(...[0, 1, 2].map((k) => before[3 * w + k] - before[3 * v + k]));
    const weight = d <= r ? 1 - d / r : 0;
    if (weight > 0) inside++;
    expect(Math.abs(after[3 * w + 1] - before[3 * w + 1] - 0.05 * weight)).toBeLessThan(1e-9);
    expect(after[3 * w]).toBe(before[3 * w]);
    expect(after[3 * w + 2]).toBe(before[3 * w + 2]);
    if (weight === 0) expect(after[3 * w + 1]).toBe(before[3 * w + 1]);
  }
  expect(inside).toBeGreaterThan(3);
  expect(inside).toBeLessThan(before.length / 3);
});

test('Pivot "Active vertex": R Z 90 turns the selection about the vertex clicked last, which stays; the wheel during G changes the soft radius', async ({ page }) => {
  const chosen = await selectSome(page, 3);
  const active = chosen[chosen.length - 1];
  await choose(page, 'Pivot', 'Active vertex');
  const before = await exact(page);
  const P = at(before, active);
  await page.mouse.move(300, 380);
  await page.keyboard.press('r');
  await page.keyboard.press('z');
  await page.keyboard.type('90');
  await page.keyboard.press('Enter');
  const after = await exact(page);
  expect(at(after, active)).toEqual(P);
  for (const v of chosen) {
    const p = at(before, v), q = at(after, v);
    expect(Math.abs(q[0] - (P[0] - (p[1] - P[1])))).toBeLessThan(1e-6);
    expect(Math.abs(q[1] - (P[1] + (p[0] - P[0])))).toBeLessThan(1e-6);
  }

  expect((await page.evaluate(() => window.cageApp.poseTools())).softRadius).toBe(0);
  await page.keyboard.press('g');
  await page.mouse.wheel(0, -100);
  const grown = (await page.evaluate(() => window.cageApp.poseTools())).softRadius;
  expect(grown).toBeGreaterThan(0);
  await page.mouse.wheel(0, -100);
  const larger = (await page.evaluate(() => window.cageApp.poseTools())).softRadius;
  expect(larger).toBeGreaterThan(grown);
  await page.mouse.wheel(0, 100);
  expect((await page.evaluate(() => window.cageApp.poseTools())).softRadius).toBeCloseTo(grown, 12);
  await page.keyboard.press('Escape');
  expect(await exact(page)).toEqual(after);
});

test.describe('on a touch screen', () => {
  test.use({ hasTouch: true });

  test('a finger drag of the gizmo\'s y arrow changes only y, as one undo step', async ({ page }) => {
    const chosen = await selectSome(page, 2);
    await choose(page, 'Gizmo', 'Move');
    const before = await exact(page);
    const centre = [0, 1, 2].map((k) => chosen.reduce((s, v) => s + before[3 * v + k], 0) / chosen.length) as V3;
    const { grab, dir } = await findYHandle(page, centre);
    await page.mouse.move(20, 20); // the mouse leaves; the finger must find the handle itself
    const touch = await page.context().newCDPSession(page);
    await touch.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: grab.x, y: grab.y, id: 1 }] });
    for (let i = 1; i <= 6; i++)
      await touch.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: grab.x + 10 * i * dir.x + 3 * i, y: grab.y + 10 * i * dir.y, id: 1 }] });
    await touch.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await expect(page.locator('#status')).toContainText('gizmo move');
    const after = await exact(page);
    for (let v = 0; v < before.length / 3; v++) {
      expect(after[3 * v]).toBe(before[3 * v]);
      expect(after[3 * v + 2]).toBe(before[3 * v + 2]);
      if (!chosen.includes(v)) expect(after[3 * v + 1]).toBe(before[3 * v + 1]);
    }
    expect(Math.abs(after[3 * chosen[0] + 1] - before[3 * chosen[0] + 1])).toBeGreaterThan(1e-3);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.locator('#handle-toolbar button[aria-label^="Undo"]').tap();
    await expect(page.locator('#status')).toContainText('Undid gizmo move.');
    expect(await exact(page)).toEqual(before);
  });
});
