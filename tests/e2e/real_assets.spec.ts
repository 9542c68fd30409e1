// Real assets, dropped as a user drops them: a textured, two-material, vertex-coloured glTF with
// a node hierarchy and a camera (built here with gltf-transform, tests/support/textured_asset.ts)
// shows its texture and its second material's colour (pixel checks), the UV checker replaces
// them, and the exported animation keeps the file (read back with gltf-transform: materials,
// byte-identical image, nodes and hierarchy, camera, COLOR_0, targets on both primitives),
// passes the Khronos validator and plays in three.js's GLTFLoader + AnimationMixer within 1e-4
// of the diagonal of what the page shows. Meshopt- and Draco-compressed inputs open.
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import validator from 'gltf-validator';
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { draco, meshopt, quantize } from '@gltf-transform/functions';
import { MeshoptDecoder, MeshoptEncoder } from 'meshoptimizer';
import draco3d from 'draco3dgltf';
import { appStarted, canvasPixels, openApp, positions } from './support/page';
import { dropAs, fixture, relativeDifference } from './support/files';
import { clickableVertices, projectCage, view } from './support/cage_gestures';
import { SECOND_COLOR, TEXTURE_PNG, pngBytes, texturedGlb } from '../support/textured_asset';
import { threePlayer } from '../support/gltf_playback';
import { readGltf } from '../../web/core/gltf/gltf_reader';

const WIDTH = 1100, HEIGHT = 750;

async function codecs(): Promise<NodeIO> {
  await MeshoptEncoder.ready;
  await MeshoptDecoder.ready;
  return new NodeIO().registerExtensions(ALL_EXTENSIONS).registerDependencies({
    'meshopt.encoder': MeshoptEncoder, 'meshopt.decoder': MeshoptDecoder,
    'draco3d.encoder': await draco3d.createEncoderModule(), 'draco3d.decoder': await draco3d.createDecoderModule(),
  });
}

/** Drops `bytes` as the mesh and waits until the page shows it, bound and idle. */
async function openMesh(page: Page, name: string, bytes: Uint8Array): Promise<void> {
  await dropAs(page, name, bytes, 'mesh');
  await page.waitForFunction((name) => { const s = window.cageApp.state(); return s.mesh?.name === name && !s.busy; }, name, { timeout: 90_000 });
}

/** Drags the clickable cage vertex nearest to the mesh's centre (so the mesh moves visibly) 80 px. */
async function dragNearestVertex(page: Page, cage: number[]): Promise<void> {
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const mesh = await positions(page, 'mesh');
  const centre = [0, 1, 2].map((c) => mesh.filter((_, i) => i % 3 === c).reduce((a, b) => a + b, 0) / (mesh.length / 3));
  const distance = (i: number) => Math.hypot(cage[3 * i] - centre[0], cage[3 * i + 1] - centre[1], cage[3 * i + 2] - centre[2]);
  const v = clickableVertices(cage, screen, eye, WIDTH, HEIGHT).sort((a, b) => distance(a) - distance(b))[0];
  await page.mouse.move(screen[v].x, screen[v].y);
  await page.mouse.down();
  await page.mouse.move(screen[v].x + 60, screen[v].y - 50, { steps: 8 });
  await page.mouse.up();
  expect(await positions(page, 'cage')).not.toEqual(cage);
}

/** Canvas pixels by colour class: the texture's four texels, the second material (magenta), grey. */
async function colourCounts(page: Page): Promise<Record<string, number>> {
  const data = await canvasPixels(page);
  const counts: Record<string, number> = { red: 0, green: 0, blue: 0, yellow: 0, magenta: 0, grey: 0, total: data.length / 4 };
  for (let i = 0; i < data.length; i += 4) {
    const r = data[i], g = data[i + 1], b = data[i + 2];
    const hi = Math.max(r, g, b), lo = Math.min(r, g, b);
    if (hi < 40) continue;
    const strong = (x: number) => x > 0.6 * hi, weak = (x: number) => x < 0.25 * hi;
    if (strong(r) && weak(g) && weak(b)) counts.red++;
    else if (weak(r) && strong(g) && weak(b)) counts.green++;
    else if (weak(r) && weak(g) && strong(b)) counts.blue++;
    else if (strong(r) && strong(g) && weak(b)) counts.yellow++;
    else if (strong(r) && weak(g) && strong(b)) counts.magenta++;
    else if (hi - lo < 0.08 * hi) counts.grey++;
  }
  return counts;
}

test('a textured two-material glTF shows its texture and colours, and its exported animation keeps the file and plays in three.js', async ({ page }) => {
  test.setTimeout(240_000);
  await openApp(page);
  const input = await texturedGlb();
  await openMesh(page, 'asset.glb', input);
  expect((await page.evaluate(() => window.cageApp.state())).error).toBeNull();
  // The panel says which meshes the cage deforms.
  expect(await page.locator('body').textContent()).toContain('deformed: child (2 parts)');

  // Hide the cage so only the mesh is measured; the texture's four texels and the magenta part show.
  await page.getByText('Show cage').click();
  const shown = await colourCounts(page);
  console.log('asset colours:', JSON.stringify(shown));
  for (const c of ['red', 'green', 'blue', 'yellow', 'magenta']) expect(shown[c], c).toBeGreaterThan(0.002 * shown.total);
  // The UV checker replaces both materials with grey squares.
  await page.getByText('UV checker').click();
  const checker = await colourCounts(page);
  for (const c of ['red', 'green', 'blue', 'yellow', 'magenta']) expect(checker[c], c).toBeLessThan(0.1 * shown[c] + 10);
  expect(checker.grey).toBeGreaterThan(shown.grey + 0.01 * shown.total);
  await page.getByText('UV checker').click();
  expect((await colourCounts(page)).magenta).toBeGreaterThan(0.5 * shown.magenta);
  await page.getByText('Show cage').click();

  // Two keys: the rest pose at 0 s, a dragged cage vertex at 2 s.
  const cage0 = await positions(page, 'cage');
  await page.evaluate(() => window.cageApp.addKey(0));
  await page.evaluate(() => window.cageApp.setTime(2));
  await dragNearestVertex(page, cage0);
  expect(await page.evaluate(() => window.cageApp.addKey(2))).toBe(1);

  const [download] = await Promise.all([page.waitForEvent('download'), page.getByText('Export animation (GLB)', { exact: true }).click()]);
  const bytes = new Uint8Array(readFileSync((await download.path())!));
  const report = await validator.validateBytes(bytes);
  expect(report.issues.messages.filter((m: { severity: number }) => m.severity === 0)).toEqual([]);
  expect(report.issues.numErrors).toBe(0);

  const doc = await new NodeIO().registerExtensions(ALL_EXTENSIONS).readBinary(bytes);
  const root = doc.getRoot();
  expect(root.listMaterials().map((m) => m.getName())).toEqual(['textured', 'magenta']);
  expect(root.listMaterials()[1].getBaseColorFactor()).toEqual(SECOND_COLOR);
  expect(Buffer.from(root.listTextures()[0].getImage()!).equals(Buffer.from(TEXTURE_PNG))).toBe(true);
  expect(root.listNodes().map((n) => [n.getName(), n.listChildren().map((c) => c.getName())])).toEqual([['child', []], ['camera node', []], ['root', ['child']]]);
  expect(root.listNodes()[1].getCamera()?.getName()).toBe('camera');
  const primitives = root.listMeshes()[0].listPrimitives();
  expect(primitives[0].getAttribute('COLOR_0')?.getCount()).toBe(150);
  expect(primitives.map((p) => p.listTargets().length)).toEqual([2, 2]);

  const { mesh } = await readGltf('asset.glb', input);
  const player = await threePlayer(bytes, mesh.gltf!, mesh.positions.length / 3);
  let worst = 0, moved = 0;
  for (const t of [0, 0.5, 1.2, 2, 3.5]) {
    await page.evaluate((t) => window.cageApp.setTime(t), t);
    const shownMesh = await positions(page, 'mesh');
    worst = Math.max(worst, relativeDifference(shownMesh, player.at(t)));
    moved = Math.max(moved, relativeDifference(shownMesh, mesh.positions));
  }
  console.log(`exported asset in three.js vs the page at 5 times: ${worst.toExponential(2)} of the diagonal (the pose moves ${moved.toExponential(2)})`);
  expect(moved).toBeGreaterThan(1e-3);
  expect(worst).toBeLessThan(1e-4);

  // The compressed export: its note gives both sizes.
  const [small] = await Promise.all([page.waitForEvent('download'), page.getByText('Export animation (compressed GLB)').click()]);
  const smallBytes = new Uint8Array(readFileSync((await small.path())!));
  expect(small.suggestedFilename()).toBe('asset-animation-compressed.glb');
  expect((await validator.validateBytes(smallBytes)).issues.numErrors).toBe(0);
  await expect(page.locator('#status')).toContainText('uncompressed');
});

test('meshopt- and Draco-compressed glTF files open', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page);
  const io = await codecs();
  const plain = await texturedGlb();
  for (const [name, transforms] of [['meshopt.glb', [quantize(), meshopt({ encoder: MeshoptEncoder })]], ['draco.glb', [draco()]]] as const) {
    const doc = await io.readBinary(plain);
    await doc.transform(...transforms);
    await openMesh(page, name, await io.writeBinary(doc));
    const state = await page.evaluate(() => window.cageApp.state());
    expect(state.error).toBeNull();
    expect(state.mesh).toMatchObject({ name, vertexCount: 300, triangleCount: 384 });
    await expect(page.locator('#status')).not.toContainText('could not');
  }
  // A texture whose image is damaged: the mesh opens and one message names the texture.
  const broken = await io.readBinary(plain);
  broken.getRoot().listTextures()[0].setImage(new Uint8Array([0x89, 0x50, 0x4e, 0x47, 1, 2, 3, 4]));
  await openMesh(page, 'broken.glb', await io.writeBinary(broken));
  expect((await page.evaluate(() => window.cageApp.state())).mesh?.triangleCount).toBe(384);
  await expect(page.locator('#message')).toContainText("broken.glb opened, but not all of it can be shown: texture 'checker' could not be loaded");
  // An extension three.js does not know (used, not required): the mesh opens with its look, and the message names it.
  await openMesh(page, 'future.glb', withJson(plain, (json) => { json.extensionsUsed = ['EXT_future_look']; }));
  expect((await page.evaluate(() => window.cageApp.state())).error).toBeNull();
  await expect(page.locator('#message')).toContainText('future.glb opened, but not all of it can be shown: the extension EXT_future_look is not shown');
});

/** A GLB with its JSON chunk changed by `edit` (the BIN chunk as it was). */
function withJson(glb: Uint8Array, edit: (json: Record<string, unknown>) => void): Uint8Array {
  const view = Buffer.from(glb);
  const jsonLength = view.readUInt32LE(12);
  const json = JSON.parse(view.subarray(20, 20 + jsonLength).toString('utf8'));
  edit(json);
  let text = Buffer.from(JSON.stringify(json));
  text = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const rest = view.subarray(20 + jsonLength);
  const header = Buffer.alloc(20);
  header.write('glTF', 0, 'latin1');
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(20 + text.length + rest.length, 8);
  header.writeUInt32LE(text.length, 12);
  header.writeUInt32LE(0x4e4f534a, 16);
  return new Uint8Array(Buffer.concat([header, text, rest]));
}

/** Drops several files at once (as a user drags an .obj with its .mtl and image). */
async function dropFiles(page: Page, files: Array<{ name: string; bytes: Uint8Array }>): Promise<void> {
  const transfer = await page.evaluateHandle((files) => {
    const t = new DataTransfer();
    for (const f of files) {
      const binary = atob(f.base64);
      const bytes = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
      t.items.add(new File([bytes], f.name));
    }
    return t;
  }, files.map((f) => ({ name: f.name, base64: Buffer.from(f.bytes).toString('base64') })));
  await page.dispatchEvent('#viewport', 'dragenter', { dataTransfer: transfer });
  await page.dispatchEvent('#viewport', 'drop', { dataTransfer: transfer });
  await page.locator('dialog button[data-role="mesh"]').click();
}

/** A 64×64 PNG in four solid quadrants: red, green / blue, yellow. */
function quadrantPng(): Uint8Array {
  const rgba: number[] = [];
  for (let y = 0; y < 64; y++) for (let x = 0; x < 64; x++) {
    const q = (y < 32 ? 0 : 2) + (x < 32 ? 0 : 1);
    rgba.push(...[[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0]][q], 255);
  }
  return pngBytes(64, 64, rgba);
}

test('an OBJ dropped with its .mtl and .png shows the texture, and the exported animation embeds it and plays in three.js', async ({ page }) => {
  test.setTimeout(240_000);
  await openApp(page);
  const png = quadrantPng();
  const obj = new TextEncoder().encode('mtllib hide.mtl\nusemtl hide\n' + readFileSync(fixture('spot.obj'), 'utf8'));
  const mtl = new TextEncoder().encode('newmtl hide\nKd 1 1 1\nmap_Kd -s 1 1 1 textures/Hide.png\n');
  await dropFiles(page, [{ name: 'hide.mtl', bytes: mtl }, { name: 'cow.obj', bytes: obj }, { name: 'Hide.png', bytes: png }]);
  await page.waitForFunction(() => { const s = window.cageApp.state(); return s.mesh?.name === 'cow.obj' && !s.busy; }, undefined, { timeout: 90_000 });
  await page.getByText('Show cage').click();
  const shown = await colourCounts(page);
  console.log('OBJ + MTL colours:', JSON.stringify(shown));
  for (const c of ['red', 'green', 'blue', 'yellow']) expect(shown[c], c).toBeGreaterThan(0.002 * shown.total);

  await page.getByText('Show cage').click();

  // The .mtl and the image are kept with the session: after a reload the texture is there again.
  expect((await page.evaluate(() => window.cageApp.saved())).failing).toBe(false);
  await page.reload();
  await appStarted(page);
  expect((await page.evaluate(() => window.cageApp.state())).mesh?.name).toBe('cow.obj');
  await page.getByText('Show cage').click();
  const restored = await colourCounts(page);
  console.log('OBJ + MTL colours after a reload:', JSON.stringify(restored));
  for (const c of ['red', 'green', 'blue', 'yellow']) expect(restored[c], c).toBeGreaterThan(0.002 * restored.total);
  await page.getByText('Show cage').click();

  const cage0 = await positions(page, 'cage');
  await page.evaluate(() => window.cageApp.addKey(0));
  await page.evaluate(() => window.cageApp.setTime(2));
  await dragNearestVertex(page, cage0);
  expect(await page.evaluate(() => window.cageApp.addKey(2))).toBe(1);

  const [download] = await Promise.all([page.waitForEvent('download'), page.getByText('Export animation (GLB)', { exact: true }).click()]);
  const bytes = new Uint8Array(readFileSync((await download.path())!));
  expect((await validator.validateBytes(bytes)).issues.numErrors).toBe(0);
  const root = (await new NodeIO().registerExtensions(ALL_EXTENSIONS).readBinary(bytes)).getRoot();
  expect(root.listMaterials().map((m) => m.getName())).toEqual(['hide']);
  expect(Buffer.from(root.listMaterials()[0].getBaseColorTexture()!.getImage()!).equals(Buffer.from(png))).toBe(true);
  const back = await readGltf('cow-animation.glb', bytes);
  const n = back.mesh.positions.length / 3;
  const player = await threePlayer(bytes, back.mesh.gltf!, back.mesh.gltf!.fileVertexCount);
  let worst = 0, moved = 0;
  for (const t of [0, 0.5, 1.2, 2, 3.5]) {
    await page.evaluate((t) => window.cageApp.setTime(t), t);
    const shownMesh = await positions(page, 'mesh');
    worst = Math.max(worst, relativeDifference(shownMesh, player.at(t).subarray(0, 3 * n)));
    moved = Math.max(moved, relativeDifference(shownMesh, back.mesh.positions));
  }
  console.log(`exported OBJ + MTL in three.js vs the page at 5 times: ${worst.toExponential(2)} of the diagonal (the pose moves ${moved.toExponential(2)})`);
  expect(moved).toBeGreaterThan(1e-3);
  expect(worst).toBeLessThan(1e-4);
});
