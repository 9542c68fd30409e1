// Keyframe animation, driven with real keyboard and mouse input on the man sample: S-drags pose
// two limbs at three keys (K), the timeline is scrubbed by clicking it, Space plays and pauses.
// The test recomputes the expected mesh itself — MVC weights from the wasm core in Node and its
// own Catmull–Rom spline through the key cages — and checks the exported GLB with the Khronos
// validator and with three.js's GLTFLoader + AnimationMixer (what a web viewer plays).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, test, type Page } from '@playwright/test';
import validator from 'gltf-validator';
import { AnimationMixer, LoopOnce, type BufferAttribute, type Mesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { openApp, positions } from './support/page';
import { dropFile } from './support/files';
import {
  at, clickableVertices, diagonal, maxAbsDiff, projectCage, readObjFaces, referenceGroup, view, type Screen,
} from './support/cage_gestures';
import { loadCoreModule } from '../../web/core/wasm_module';
import { computeWeights } from '../../web/core/mvc';
import { parseObj } from '../../web/core/obj_parser';
import { encodeShareLink, openPayload, sealPayload } from '../../web/core/share_link';

const WIDTH = 1100, HEIGHT = 750;
const sample = (f: string) => fileURLToPath(new URL('../../public/samples/' + f, import.meta.url));

/** Clicks the timeline's track at time t (a real click: the app scrubs there, snapped to frames). */
async function clickTimeline(page: Page, t: number, duration: number): Promise<void> {
  const box = (await page.locator('.timeline-track').boundingBox())!;
  await page.mouse.click(box.x + (t / duration) * box.width, box.y + box.height / 2);
}

async function sDrag(page: Page, joint: Screen, from: Screen, degrees: number): Promise<void> {
  await page.keyboard.down('j');
  await page.mouse.click(joint.x, joint.y);
  await page.keyboard.up('j');
  const a = (degrees * Math.PI) / 180;
  const dx = from.x - joint.x, dy = from.y - joint.y;
  const to = { x: joint.x + Math.cos(a) * dx - Math.sin(a) * dy, y: joint.y + Math.sin(a) * dx + Math.cos(a) * dy };
  await page.keyboard.down('s');
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 10 });
  await page.mouse.up();
  await page.keyboard.up('s');
}

/** Two joint / click pairs whose groups (computed here from the served cage) are small and disjoint: two limbs. */
async function twoLimbs(page: Page) {
  const file = readObjFaces('man_cage320.obj');
  const cage = await positions(page, 'cage');
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const clickable = clickableVertices(cage, screen, eye, WIDTH, HEIGHT);
  const n = cage.length / 3, diag = diagonal(cage);
  const pairs: { joint: number; click: number; group: number[] }[] = [];
  for (const c of clickable) {
    for (const j of clickable) {
      if (j === c || Math.hypot(screen[j].x - screen[c].x, screen[j].y - screen[c].y) < 60) continue;
      const ref = referenceGroup(cage, file.triangles, j, at(cage, c));
      if (ref.group.length < 4 || ref.group.length > n / 5 || ref.margin < 1e-3 * diag) continue;
      if (pairs.some((p) => p.group.some((v) => ref.group.includes(v) || v === j) || ref.group.includes(p.joint))) continue;
      pairs.push({ joint: j, click: c, group: ref.group });
      if (pairs.length === 2) return { pairs, screen };
    }
  }
  throw new Error('no two disjoint limbs on screen');
}

/**
 * The spline written out here from its definition (not the app's code): cubic Hermite through
 * the keys with Catmull–Rom tangents m_k = (P_{k+1} − P_{k−1}) / (t_{k+1} − t_{k−1}), zero
 * tangents at the first and last key, held before and after them.
 */
function spline(times: number[], keys: number[][], t: number): number[] {
  const K = times.length;
  if (t <= times[0]) return keys[0];
  if (t >= times[K - 1]) return keys[K - 1];
  let k = 0;
  while (times[k + 1] <= t) k++;
  const tangent = (i: number) => keys[i].map((_, d) => (i === 0 || i === K - 1 ? 0 : (keys[i + 1][d] - keys[i - 1][d]) / (times[i + 1] - times[i - 1])));
  const h = times[k + 1] - times[k], s = (t - times[k]) / h;
  const m0 = tangent(k), m1 = tangent(k + 1);
  return keys[k].map((p0, d) =>
    (2 * s ** 3 - 3 * s ** 2 + 1) * p0 + h * (s ** 3 - 2 * s ** 2 + s) * m0[d] + (-2 * s ** 3 + 3 * s ** 2) * keys[k + 1][d] + h * (s ** 3 - s ** 2) * m1[d]);
}

async function mvcWeights() {
  const core = await loadCoreModule({ wasmBinary: readFileSync(fileURLToPath(new URL('../../web/core/generated/cagedeform_core.wasm', import.meta.url))) });
  const mesh = parseObj('man.obj', readFileSync(sample('man.obj')));
  const cage = parseObj('man_cage320.obj', readFileSync(sample('man_cage320.obj')));
  const W = computeWeights(core, mesh.positions, cage.positions, cage.triangles); // W[c * N + p]
  const N = mesh.positions.length / 3, C = cage.positions.length / 3;
  return (cagePositions: number[]): Float64Array => {
    const out = new Float64Array(3 * N);
    for (let c = 0; c < C; c++) {
      const x = cagePositions[3 * c], y = cagePositions[3 * c + 1], z = cagePositions[3 * c + 2];
      for (let p = 0; p < N; p++) {
        const w = W[c * N + p];
        out[3 * p] += w * x; out[3 * p + 1] += w * y; out[3 * p + 2] += w * z;
      }
    }
    return out;
  };
}

/** three.js's own loader and mixer: the mesh a web viewer shows at each time. */
async function threePlayer(bytes: Uint8Array) {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  const gltf = await new Promise<import('three/examples/jsm/loaders/GLTFLoader.js').GLTF>((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
  let mesh: Mesh | undefined;
  gltf.scene.traverse((o) => { if ((o as Mesh).isMesh) mesh = o as Mesh; });
  const mixer = new AnimationMixer(gltf.scene);
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  return {
    duration: gltf.animations[0].duration,
    at(t: number): Float64Array {
      mixer.setTime(t);
      const position = mesh!.geometry.getAttribute('position') as BufferAttribute;
      const targets = mesh!.geometry.morphAttributes.position as BufferAttribute[];
      const influences = mesh!.morphTargetInfluences!;
      const out = new Float64Array(position.count * 3);
      for (let i = 0; i < position.count; i++)
        for (let k = 0; k < 3; k++) {
          let x = position.getComponent(i, k);
          for (let j = 0; j < targets.length; j++) x += influences[j] * targets[j].getComponent(i, k);
          out[3 * i + k] = x;
        }
      return out;
    },
  };
}

test('three keys posed with S-drags on two limbs play as W · spline(keys), and the GLB plays the same in three.js', async ({ page }) => {
  test.setTimeout(240_000);
  await openApp(page, '?sample=man');
  const duration = await page.evaluate(() => Number((document.querySelector('.timeline-tick:last-child') as HTMLElement).textContent));
  expect(duration).toBe(4);
  const { pairs, screen } = await twoLimbs(page);

  // Key 1: the rest pose at 0 s.
  await page.keyboard.press('k');
  const keyCages: number[][] = [await positions(page, 'cage')];
  // Key 2 at 1 s: the first limb turned.
  await clickTimeline(page, 1, duration);
  expect(await page.evaluate(() => window.cageApp.time())).toBe(1);
  await sDrag(page, screen[pairs[0].joint], screen[pairs[0].click], 35);
  const groups = [await page.evaluate(() => window.cageApp.selection())];
  await page.keyboard.press('k');
  keyCages.push(await positions(page, 'cage'));
  // Key 3 at 2 s: the second limb turned too (the curve holds key 2 after it).
  await clickTimeline(page, 2, duration);
  expect(maxAbsDiff(await positions(page, 'cage'), keyCages[1])).toBe(0);
  await sDrag(page, screen[pairs[1].joint], screen[pairs[1].click], -30);
  groups.push(await page.evaluate(() => window.cageApp.selection()));
  await page.keyboard.press('k');
  keyCages.push(await positions(page, 'cage'));
  const times = [0, 1, 2];
  expect(await page.evaluate(() => window.cageApp.keys())).toEqual(times.map((time, index) => ({ time, index })));
  const diag = diagonal(keyCages[0]);
  // Key 2 moved the first limb only, key 3 the second one as well.
  const movedIn = (a: number[], b: number[]) => Array.from({ length: a.length / 3 }, (_, v) => v).filter((v) => maxAbsDiff(a.slice(3 * v, 3 * v + 3), b.slice(3 * v, 3 * v + 3)) > 1e-9 * diag);
  for (let k = 0; k < 2; k++) {
    expect(groups[k].length).toBeGreaterThanOrEqual(3);
    expect(groups[k].every((v) => pairs[k].group.includes(v))).toBe(true); // the limb, not more
    expect(movedIn(keyCages[k + 1], keyCages[k])).toEqual(groups[k]);
  }

  // Play from 0 s and pause between keys (software rendering is slow: retry if the pause lands
  // on a key or after the last one).
  let paused = -1;
  for (let attempt = 0; attempt < 5; attempt++) {
    await clickTimeline(page, 0, duration);
    await page.keyboard.press(' ');
    await page.waitForFunction(() => window.cageApp.time() > 0.1, undefined, { polling: 'raf' });
    await page.keyboard.press(' ');
    paused = await page.evaluate(() => window.cageApp.time());
    if (paused < 1.95 && times.every((t) => Math.abs(t - paused) > 0.02)) break;
  }
  await page.waitForTimeout(100);
  expect(await page.evaluate(() => window.cageApp.time())).toBe(paused); // paused means paused
  expect(paused).toBeGreaterThan(0);
  expect(paused).toBeLessThan(1.95);
  expect(times.every((t) => Math.abs(t - paused) > 0.02)).toBe(true);
  const W = await mvcWeights();
  const expectedCage = spline(times, keyCages, paused);
  const shownCage = await positions(page, 'cage');
  expect(maxAbsDiff(shownCage, expectedCage) / diag).toBeLessThan(1e-6); // the hook gives float32
  const shownMesh = await positions(page, 'mesh');
  const meshDiag = diagonal(shownMesh);
  const expectedMesh = W(expectedCage);
  const error = maxAbsDiff(shownMesh, expectedMesh) / meshDiag;
  console.log(`paused at ${paused.toFixed(3)} s: mesh vs W · spline(keys) ${error.toExponential(2)} of the diagonal`);
  expect(error).toBeLessThan(1e-4);
  // The pose between keys is not a key's: the spline really moved.
  expect(maxAbsDiff(shownMesh, W(keyCages[0])) / meshDiag).toBeGreaterThan(1e-3);

  // Export with the File folder's button; the download is the GLB.
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByText('Export animation (GLB)').click()]);
  expect(download.suggestedFilename()).toBe('man-animation.glb');
  const bytes = new Uint8Array(readFileSync((await download.path())!));
  const report = await validator.validateBytes(bytes);
  expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
  expect(report.issues.numErrors).toBe(0);
  const player = await threePlayer(bytes);
  expect(player.duration).toBeCloseTo(duration, 5);
  let worst = 0;
  for (let i = 0; i < 20; i++) {
    const t = (i / 19) * duration;
    await page.evaluate((t) => window.cageApp.setTime(t), t);
    const app = await positions(page, 'mesh');
    worst = Math.max(worst, maxAbsDiff(player.at(t).subarray(0, app.length), app) / diagonal(app));
  }
  console.log(`GLB in three.js vs the app at 20 times: ${worst.toExponential(2)} of the diagonal`);
  expect(worst).toBeLessThan(1e-4);
});

test('keys round-trip: export GLB → open it in a fresh page; link with keys → fresh context; key edits undo', async ({ page, browser }) => {
  test.setTimeout(240_000);
  await openApp(page);
  const cage0 = await positions(page, 'cage');
  // Two keys on Spot: the rest pose at 0 s and a dragged vertex at 1.5 s.
  await page.keyboard.press('k');
  await clickTimeline(page, 1.5, 4);
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const v = clickableVertices(cage0, screen, eye, WIDTH, HEIGHT)[0];
  await page.mouse.move(screen[v].x, screen[v].y);
  await page.mouse.down();
  await page.mouse.move(screen[v].x + 40, screen[v].y - 25, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.press('k');
  const keyed = await positions(page, 'cage');
  expect(maxAbsDiff(keyed, cage0)).toBeGreaterThan(0);

  // A drag while the playhead sits on a key updates that key; Ctrl+Z reverts the drag and the key.
  await page.mouse.move(screen[v].x + 40, screen[v].y - 25);
  await page.mouse.down();
  await page.mouse.move(screen[v].x + 70, screen[v].y - 40, { steps: 6 });
  await page.mouse.up();
  const updated = await positions(page, 'cage');
  await clickTimeline(page, 3, 4); // after the last key the curve holds it
  expect(maxAbsDiff(await positions(page, 'cage'), updated)).toBe(0);
  await page.keyboard.press('Control+z');
  await clickTimeline(page, 3, 4);
  expect(maxAbsDiff(await positions(page, 'cage'), keyed)).toBe(0);

  // Delete removes the selected key (a click on its marker selects it); Ctrl+Z brings it back.
  await page.locator('.timeline-key[data-index="1"]').click();
  expect(await page.evaluate(() => window.cageApp.time())).toBe(1.5);
  await page.keyboard.press('Delete');
  expect(await page.evaluate(() => window.cageApp.keys().length)).toBe(1);
  await page.keyboard.press('Control+z');
  expect(await page.evaluate(() => window.cageApp.keys())).toEqual([{ time: 0, index: 0 }, { time: 1.5, index: 1 }]);
  // Dragging a marker retimes its key (snapped to the 30 fps frame grid).
  const marker = (await page.locator('.timeline-key[data-index="1"]').boundingBox())!;
  const track = (await page.locator('.timeline-track').boundingBox())!;
  await page.mouse.move(marker.x + marker.width / 2, marker.y + marker.height / 2);
  await page.mouse.down();
  await page.mouse.move(track.x + (2.5 / 4) * track.width, marker.y + marker.height / 2, { steps: 8 });
  await page.mouse.up();
  const retimed = await page.evaluate(() => window.cageApp.keys());
  expect(retimed[1].time).toBeCloseTo(2.5, 1);
  expect(Math.abs(retimed[1].time * 30 - Math.round(retimed[1].time * 30))).toBeLessThan(1e-9);
  const probe = retimed[1].time / 2;
  await page.evaluate((t) => window.cageApp.setTime(t), probe);
  const meshAtProbe = await positions(page, 'mesh');
  const cageAtProbe = await positions(page, 'cage');

  // GLB → a fresh page: dropped like an OBJ, it brings back the mesh, cage, keys and times.
  const bytes = await page.evaluate(async () => Array.from(await window.cageApp.exportGlb('animation')));
  const glbPath = test.info().outputPath('spot-animation.glb');
  (await import('node:fs')).writeFileSync(glbPath, Uint8Array.from(bytes));
  const fresh = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT } });
  await openApp(fresh, '?sample=camel');
  await dropFile(fresh, glbPath);
  await fresh.locator('dialog button[data-role="mesh"]').click();
  await fresh.waitForFunction(() => window.cageApp.state().mesh?.name === 'spot-animation.glb' && !window.cageApp.state().busy);
  expect((await fresh.evaluate(() => window.cageApp.state())).cage).toMatchObject({ vertexCount: 102, triangleCount: 200 });
  expect(await fresh.evaluate(() => window.cageApp.keys())).toEqual(retimed);
  await fresh.evaluate((t) => window.cageApp.setTime(t), probe);
  expect(maxAbsDiff(await positions(fresh, 'cage'), cageAtProbe)).toBe(0);
  expect(maxAbsDiff(await positions(fresh, 'mesh'), meshAtProbe) / diagonal(meshAtProbe)).toBeLessThan(1e-5);
  await fresh.close();

  // A link with the keys → a fresh browser context shows the same animation.
  const link = await page.evaluate(() => window.cageApp.shareLink());
  expect(link).toMatch(/#v2\./);
  const context = await browser.newContext({ viewport: { width: WIDTH, height: HEIGHT } });
  const other = await context.newPage();
  await openApp(other, link.slice(link.indexOf('/', 8) + 1));
  expect(await other.evaluate(() => window.cageApp.keys())).toEqual(retimed);
  await other.evaluate((t) => window.cageApp.setTime(t), probe);
  expect(maxAbsDiff(await positions(other, 'mesh'), meshAtProbe) / diagonal(meshAtProbe)).toBeLessThan(1e-5);
  await context.close();

  // A reload restores keys, times and the playhead.
  await page.waitForTimeout(1200); // the session is saved shortly after a change
  await page.goto('/');
  await page.evaluate(() => window.cageApp.ready());
  expect(await page.evaluate(() => window.cageApp.keys())).toEqual(retimed);
  expect(await page.evaluate(() => window.cageApp.time())).toBeCloseTo(probe, 9);
});

test('a link with malformed keys gets a message and leaves the animation and the pose alone', async ({ page }) => {
  await openApp(page);
  await page.keyboard.press('k');
  const before = { keys: await page.evaluate(() => window.cageApp.keys()), mesh: await positions(page, 'mesh') };
  // A good link with two keys, then key 2's time (1.5 s) edited to 9 s, beyond the 4 s clip.
  const rest = parseObj('spot_cage200.obj', readFileSync(sample('spot_cage200.obj'))).positions;
  const moved = rest.map((x, i) => (i < 30 ? x + 0.05 : x));
  const keys = [{ time: 0, pose: rest, stretch: [1, 1, 1] as [number, number, number] }, { time: 1.5, pose: moved, stretch: [1, 1, 1] as [number, number, number] }];
  const good = await encodeShareLink({
    version: 2, mesh: { kind: 'sample', id: 'spot' }, cage: { kind: 'sample', id: 'spot' }, restCage: rest, cagePositions: moved,
    camera: { position: [0, 0, 3], target: [0, 0, 0] }, animation: { settings: { duration: 4, fps: 30, loop: true, interpolation: 'spline' }, playhead: 0, keys },
  });
  const payload = await openPayload(good);
  const f64 = (x: number) => new Uint8Array(Float64Array.of(x).buffer);
  let at = -1;
  for (let i = 0; i + 8 <= payload.length && at < 0; i++) if (f64(1.5).every((b, k) => payload[i + k] === b)) at = i;
  expect(at).toBeGreaterThan(0);
  payload.set(f64(9), at);
  await page.evaluate((fragment) => (location.hash = fragment), await sealPayload(payload, 2));
  await expect(page.locator('#message')).toContainText('the animation in the link is not valid: key 2 is at 9 s, outside the clip');
  expect(await page.evaluate(() => window.cageApp.keys())).toEqual(before.keys);
  expect(maxAbsDiff(await positions(page, 'mesh'), before.mesh)).toBe(0);
  // The good link still opens, with its keys.
  await page.evaluate((fragment) => (location.hash = fragment), good);
  await expect.poll(() => page.evaluate(() => window.cageApp.keys().map((k) => k.time))).toEqual([0, 1.5]);
});

test('an opened GLB project: as a cage it gives its stored cage; its link asks for the GLB in a fresh context and restores mesh, cage and keys', async ({ page, browser }) => {
  test.setTimeout(240_000);
  await openApp(page);
  const cage0 = await positions(page, 'cage');
  await page.keyboard.press('k');
  await clickTimeline(page, 2, 4);
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const v = clickableVertices(cage0, screen, eye, WIDTH, HEIGHT)[0];
  await page.mouse.move(screen[v].x, screen[v].y);
  await page.mouse.down();
  await page.mouse.move(screen[v].x + 45, screen[v].y - 30, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.press('k');
  const keys = await page.evaluate(() => window.cageApp.keys());
  expect(keys).toEqual([{ time: 0, index: 0 }, { time: 2, index: 1 }]);

  // Export animation (GLB) from the panel: the file the browser saves.
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.locator('.lil-controller', { hasText: 'Export animation (GLB)' }).locator('button').click(),
  ]);
  const glbPath = test.info().outputPath('spot-project.glb');
  await download.saveAs(glbPath);

  // Dropped as a cage for the shown mesh, the project file gives the cage stored in it (102
  // vertices at rest), not its own mesh (2,930 vertices), and says so.
  await dropFile(page, glbPath);
  await page.locator('dialog button[data-role="cage"]').click();
  await page.waitForFunction(() => window.cageApp.state().cage?.name === 'cage of spot-project.glb' && !window.cageApp.state().busy);
  expect((await page.evaluate(() => window.cageApp.state())).cage).toMatchObject({ vertexCount: 102, triangleCount: 200, source: 'file' });
  await expect(page.locator('#status')).toContainText('the cage stored in it (102 vertices) is used, not its mesh');
  expect(maxAbsDiff(await positions(page, 'cage'), cage0)).toBeLessThan(1e-6);

  // A fresh context opens the GLB as a mesh (a real drop), then Copy link.
  const first = await browser.newContext({ viewport: { width: WIDTH, height: HEIGHT } });
  const opener = await first.newPage();
  await openApp(opener);
  await dropFile(opener, glbPath);
  await opener.locator('dialog button[data-role="mesh"]').click();
  await opener.waitForFunction(() => window.cageApp.state().mesh?.name === 'spot-project.glb' && !window.cageApp.state().busy);
  expect(await opener.evaluate(() => window.cageApp.keys())).toEqual(keys);
  await expect(opener.locator('#status')).toContainText('spot-project.glb: project restored (2 keys)');
  await opener.evaluate(() => window.cageApp.setTime(1.3));
  const mesh = await positions(opener, 'mesh');
  const cage = await positions(opener, 'cage');
  await opener.locator('.lil-controller', { hasText: 'Copy link' }).locator('button').click();
  await opener.waitForURL(/#v2\./);
  const link = opener.url();
  await first.close();

  // Another fresh context: the link asks for the GLB (named, fingerprinted); dropping it
  // restores the mesh, the project's cage (from the same file, not asked again) and the keys.
  const second = await browser.newContext({ viewport: { width: WIDTH, height: HEIGHT } });
  const other = await second.newPage();
  await other.goto(link.replace(/^https?:\/\/[^/]+/, ''));
  await expect(other.locator('#message')).toContainText('Drop it on the page');
  await expect(other.locator('#message')).toContainText('spot-project.glb');
  await dropFile(other, glbPath);
  await other.waitForFunction(() => window.cageApp.state().mesh?.name === 'spot-project.glb' && !window.cageApp.state().busy);
  await other.evaluate(() => window.cageApp.ready());
  expect((await other.evaluate(() => window.cageApp.state())).cage).toMatchObject({ vertexCount: 102, triangleCount: 200, source: 'file' });
  expect(await other.evaluate(() => window.cageApp.keys())).toEqual(keys);
  expect(await other.evaluate(() => window.cageApp.time())).toBeCloseTo(1.3, 9);
  expect(maxAbsDiff(await positions(other, 'cage'), cage) / diagonal(cage)).toBeLessThan(1e-5);
  expect(maxAbsDiff(await positions(other, 'mesh'), mesh) / diagonal(mesh)).toBeLessThan(1e-5);
  await second.close();
});

test('overlapping key markers on a long clip: a click takes the key nearest to the pointer', async ({ page }) => {
  await openApp(page);
  const duration = page.locator('.lil-controller', { hasText: 'Duration' }).locator('input');
  await duration.fill('60');
  await duration.press('Enter');
  await clickTimeline(page, 20, 60);
  await page.keyboard.press('k');
  const track = (await page.locator('.timeline-track').boundingBox())!;
  const x = (t: number) => track.x + (t / 60) * track.width;
  // A click at 20.5 s would land on the first key's marker: scrub there from empty track instead.
  await page.mouse.move(x(30), track.y + track.height / 2);
  await page.mouse.down();
  await page.mouse.move(x(20.5), track.y + track.height / 2, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.press('k');
  const [first, second] = await page.evaluate(() => window.cageApp.keys().map((k) => k.time));
  expect(first).toBe(20);
  expect(second).toBeCloseTo(20.5, 1);
  // The timeline redraws its markers (new elements) when the keys or the selection change, so a
  // marker found by one call can be gone by the next: find and measure it in one step.
  await expect(page.locator('.timeline-key')).toHaveCount(2);
  const markerY = await page.evaluate(() => {
    const r = document.querySelector('.timeline-key')!.getBoundingClientRect();
    return { y: r.y, height: r.height };
  });
  // The markers (12 px) are about 6 px apart here, so they overlap; each side selects its own key.
  expect(x(second) - x(first)).toBeLessThan(12);
  await page.mouse.click(x(first) - 3, markerY.y + markerY.height / 2);
  expect(await page.evaluate(() => window.cageApp.time())).toBe(20);
  // Where both markers cover the point (the selected one drawn on top), the nearer key wins.
  await page.mouse.click(x(second) - 1, markerY.y + markerY.height / 2);
  expect(await page.evaluate(() => window.cageApp.time())).toBe(second);
  await page.mouse.click(x(first) + 1, markerY.y + markerY.height / 2);
  expect(await page.evaluate(() => window.cageApp.time())).toBe(20);
});

test('a Green export bakes in slices: its progress shows, Cancel stops it with nothing downloaded or changed, and a second export completes', async ({ page }) => {
  test.setTimeout(240_000);
  await openApp(page, '?sample=man');
  await page.locator('.lil-controller', { hasText: 'Coordinates' }).locator('select').selectOption({ label: 'Green' });
  await page.waitForFunction(() => window.cageApp.coordinates() === 'green' && !window.cageApp.state().busy);
  const duration = await page.evaluate(() => Number((document.querySelector('.timeline-tick:last-child') as HTMLElement).textContent));
  const { pairs, screen } = await twoLimbs(page);
  await page.keyboard.press('k');
  await clickTimeline(page, 1, duration);
  await sDrag(page, screen[pairs[0].joint], screen[pairs[0].click], 35);
  await page.keyboard.press('k');
  const keys = await page.evaluate(() => window.cageApp.keys());
  expect(keys).toHaveLength(2);
  const cage = await positions(page, 'cage');
  const mesh = await positions(page, 'mesh');

  let downloads = 0;
  page.on('download', () => downloads++);
  const exportButton = page.locator('.lil-controller', { hasText: 'Export animation (GLB)' }).locator('button');
  await exportButton.click();
  // The bake reports itself in the status line and leaves the page free to take a key press.
  await expect(page.locator('#status')).toContainText('Baking the animation for Green coordinates', { timeout: 60_000 });
  await page.locator('#cancel').click();
  await expect(page.locator('#status')).toContainText('cancelled');
  await expect(page.locator('#cancel')).toBeHidden();
  await page.waitForTimeout(500);
  expect(downloads).toBe(0);
  expect(await page.evaluate(() => window.cageApp.keys())).toEqual(keys);
  expect(await positions(page, 'cage')).toEqual(cage);
  expect(await positions(page, 'mesh')).toEqual(mesh);
  expect((await page.evaluate(() => window.cageApp.state())).error).toBeNull();

  // The same export left to finish: a GLB of baked samples that the validator accepts.
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 120_000 }), exportButton.click()]);
  const bytes = new Uint8Array(readFileSync((await download.path())!));
  expect((await validator.validateBytes(bytes)).issues.numErrors).toBe(0);
  await expect(page.locator('#status')).toContainText('baked as');
  expect(await positions(page, 'mesh')).toEqual(mesh); // the pose shown is untouched by the bake
});
