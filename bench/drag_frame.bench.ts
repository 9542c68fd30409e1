// Frame time while dragging a group handle, in headless chromium (software WebGL), with real
// mouse and keyboard input. By default the mesh is Spot refined to ~100k vertices (every
// triangle split k×k, flat, so it stays inside Spot's 200-face cage), opened through the page's
// file picker, with spot_cage200.obj opened as its cage.
//
//   npx vite build && npx tsx bench/drag_frame.bench.ts [--vertices 100000] [--moves 120] [--url URL]
//   --vertices 0   use the built-in sample as is (?sample=spot)
//
// Per frame it reports the main-thread work of the frame (pointer handlers + the viewer's
// animation-frame callback: interpolation, normals, upload, draw) with the GPU work forced to
// finish (a 1-pixel readPixels), and the interval between drawn frames.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Page } from 'playwright';
import { launchChromium, startPreview } from './support/page_server';
import { clickableVertices, readObjFaces, referenceGroup, view } from '../tests/e2e/support/cage_gestures';
import { refine, refinedVertexCount, toObj } from './support/refine_mesh';
import { median } from './support/median';

const args = new Map<string, string>();
for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
const targetVertices = Number(args.get('vertices') ?? 100_000);
const moves = Number(args.get('moves') ?? 120);
// Not 4190: the fetch standard blocks that port (sieve).
const port = Number(args.get('port') ?? 4180);
const WIDTH = 1100, HEIGHT = 750;

async function waitFor(page: Page, what: string, test: string, timeoutMs = 600_000) {
  const start = Date.now();
  for (;;) {
    const ok = await page.evaluate(test);
    if (ok) return;
    const error = await page.evaluate(() => window.cageApp.state().error);
    if (error) throw new Error(`${what}: ${error}`);
    if (Date.now() - start > timeoutMs) throw new Error(`${what}: timed out`);
    await new Promise((r) => setTimeout(r, 500));
  }
}

/** Times every animation-frame callback (with a GPU sync) and every pointer event's handlers. */
function instrument() {
  const w = window as unknown as { __frames: { t: number; work: number }[]; __pointer: { type: string; ms: number }[] };
  w.__frames = [];
  w.__pointer = [];
  const canvas = document.querySelector('#viewport canvas') as HTMLCanvasElement;
  const gl = (canvas.getContext('webgl2') ?? canvas.getContext('webgl')) as WebGLRenderingContext;
  const pixel = new Uint8Array(4);
  const raf = window.requestAnimationFrame.bind(window);
  const timed = (cb: FrameRequestCallback) =>
    raf((ts) => {
      const t0 = performance.now();
      cb(ts);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      w.__frames.push({ t: t0, work: performance.now() - t0 });
    });
  // While paused, frames are held back (so a measurement can flush the deformation itself).
  const held: FrameRequestCallback[] = [];
  const control = window as unknown as { __pauseFrames: (on: boolean) => void };
  let paused = false;
  control.__pauseFrames = (on) => {
    paused = on;
    if (!on) for (const cb of held.splice(0)) timed(cb);
  };
  window.requestAnimationFrame = (cb) => (paused ? (held.push(cb), 0) : timed(cb));
  let started = 0;
  // A press the interaction layer takes ends with setPointerCapture (and stops propagation), so
  // its handler time (pick, group growth, highlight) is read there.
  const capture = canvas.setPointerCapture.bind(canvas);
  canvas.setPointerCapture = (id) => {
    w.__pointer.push({ type: 'press', ms: performance.now() - started });
    capture(id);
  };
  for (const type of ['pointerdown', 'pointermove', 'pointerup']) {
    window.addEventListener(type, () => (started = performance.now()), { capture: true });
    window.addEventListener(type, () => w.__pointer.push({ type, ms: performance.now() - started }));
  }
}

function stats(xs: number[]): string {
  if (xs.length === 0) return 'n/a';
  const s = [...xs].sort((a, b) => a - b);
  const q = (f: number) => s[Math.min(s.length - 1, Math.floor(f * s.length))];
  return `median ${q(0.5).toFixed(1)} ms, p90 ${q(0.9).toFixed(1)} ms, max ${s[s.length - 1].toFixed(1)} ms (${s.length})`;
}

async function main() {
  const { url, server } = await startPreview(port, args.get('url'));
  const browser = await launchChromium();
  try {
    const page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT } });
    page.on('pageerror', (e) => console.error('page error:', e.message));
    await page.goto(url + '/?sample=spot');
    await page.waitForFunction(() => 'cageApp' in window);
    await page.evaluate(() => window.cageApp.ready());

    if (targetVertices > 0) {
      const spot = readObjFaces('spot.obj');
      let k = 1;
      while (refinedVertexCount(spot.positions.length / 3, spot.triangles.length / 3, k) < targetVertices) k++;
      const dense = refine(spot.positions, spot.triangles, k);
      const vertexCount = dense.positions.length / 3;
      console.log(`mesh: spot refined ${k}×${k}: ${vertexCount} vertices, ${dense.triangles.length / 3} triangles`);
      // Opening a mesh generates a cage for it first: ask for a coarse one (the default
      // sparseness would make a cage far too fine to bind 100k vertices to).
      const targetFaces = page.locator('.lil-controller', { hasText: 'Target faces' }).locator('input');
      await targetFaces.click();
      await targetFaces.press('Control+a');
      await targetFaces.pressSequentially('200');
      await targetFaces.press('Enter');
      const t0 = Date.now();
      await page.setInputFiles('input[data-testid=file-picker]', { name: 'spot_dense.obj', mimeType: 'text/plain', buffer: Buffer.from(toObj(dense)) });
      await waitFor(page, 'opening the dense mesh', `(() => { const s = window.cageApp.state(); return !s.busy && s.mesh && s.mesh.vertexCount === ${vertexCount}; })()`);
      console.log(`opened and bound to a generated cage in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
      const t1 = Date.now();
      const chooser = page.waitForEvent('filechooser');
      await page.locator('.lil-gui button', { hasText: 'Open cage' }).click();
      const cageFile = fileURLToPath(new URL('../public/samples/spot_cage200.obj', import.meta.url));
      await (await chooser).setFiles({ name: 'spot_cage200.obj', mimeType: 'text/plain', buffer: readFileSync(cageFile) });
      await waitFor(page, 'opening the cage', `(() => { const s = window.cageApp.state(); return !s.busy && s.cage && s.cage.name === 'spot_cage200.obj'; })()`);
      console.log(`bound to spot_cage200.obj in ${((Date.now() - t1) / 1000).toFixed(1)} s`);
    }
    const state = await page.evaluate(() => window.cageApp.state());
    console.log(`drag on ${state.mesh!.vertexCount} vertices × ${state.cage!.vertexCount} cage vertices, viewport ${WIDTH}×${HEIGHT}`);

    // Joint and group as in the browser tests: clickable vertices, a proper part of the cage.
    const cage = Array.from(await page.evaluate(() => window.cageApp.cagePositions()));
    const screen = await page.evaluate(() => Array.from({ length: window.cageApp.state().cage!.vertexCount }, (_, i) => window.cageApp.project('cage', i)));
    const { eye } = await view(page);
    const clickable = clickableVertices(cage, screen, eye, WIDTH, HEIGHT);
    const { triangles } = readObjFaces('spot_cage200.obj');
    let pair: { j: number; c: number; size: number } | null = null;
    for (const c of clickable)
      for (const j of clickable) {
        if (pair || j === c || Math.hypot(screen[j].x - screen[c].x, screen[j].y - screen[c].y) < 120) continue;
        const size = referenceGroup(cage, triangles, j, [cage[3 * c], cage[3 * c + 1], cage[3 * c + 2]]).group.length;
        if (size >= 8 && size <= cage.length / 9) pair = { j, c, size };
      }
    if (!pair) throw new Error('no joint / group pair on screen');
    // tsx keeps function names with a __name helper that page-side code does not have.
    await page.evaluate('window.__name = (f) => f');
    await page.evaluate(instrument);
    await page.keyboard.down('j');
    await page.mouse.click(screen[pair.j].x, screen[pair.j].y);
    await page.keyboard.up('j');
    const sc = screen[pair.c], sj = screen[pair.j];
    const arc = (i: number) => {
      const a = (Math.PI / 4) * Math.sin((2 * Math.PI * i) / moves);
      const s = 1 + 0.2 * Math.sin((4 * Math.PI * i) / moves);
      const dx = sc.x - sj.x, dy = sc.y - sj.y;
      return { x: sj.x + s * (Math.cos(a) * dx - Math.sin(a) * dy), y: sj.y + s * (Math.sin(a) * dx + Math.cos(a) * dy) };
    };
    type Recorded = { frames: { t: number; work: number }[]; pointer: { type: string; ms: number }[] };
    const take = () =>
      page.evaluate(() => {
        const w = window as unknown as Recorded & { __frames: unknown[]; __pointer: unknown[] };
        const out = { frames: w.__frames, pointer: w.__pointer } as Recorded;
        w.__frames = [];
        w.__pointer = [];
        return out;
      });
    const now = () => page.evaluate(() => performance.now());

    // 1. The drag as the user sees it: each move is drawn (interpolation, normals, upload, draw).
    await page.keyboard.down('s');
    await page.mouse.move(sc.x, sc.y);
    await page.mouse.down();
    const selected = await page.evaluate(() => window.cageApp.selection().length);
    const presses = (await take()).pointer.filter((p) => p.type === 'press').map((p) => p.ms);
    const dragStart = await now();
    for (let i = 1; i <= moves; i++) {
      const p = arc(i);
      await page.mouse.move(p.x, p.y);
      await new Promise((r) => setTimeout(r, 8));
    }
    const dragEnd = await now();
    await page.mouse.up();
    await page.keyboard.up('s');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
    const drag = await take();

    // 2. The deformation alone: after each move, flush through the hook (moved-columns update and
    //    normals, before any drawing); a second call, with nothing left to update, is subtracted.
    await page.keyboard.down('s');
    await page.mouse.move(sc.x, sc.y);
    await page.mouse.down();
    const flushes: number[] = [];
    await page.evaluate(() => (window as unknown as { __pauseFrames: (on: boolean) => void }).__pauseFrames(true));
    for (let i = 1; i <= Math.min(moves, 40); i++) {
      const p = arc(i);
      await page.mouse.move(p.x, p.y);
      flushes.push(
        await page.evaluate(() => {
          const t0 = performance.now();
          window.cageApp.meshPositions();
          const t1 = performance.now();
          window.cageApp.meshPositions();
          return t1 - t0 - (performance.now() - t1);
        }),
      );
    }
    await page.evaluate(() => (window as unknown as { __pauseFrames: (on: boolean) => void }).__pauseFrames(false));
    await page.mouse.up();
    await page.keyboard.up('s');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
    const pressAfterDrag = (await take()).pointer.filter((p) => p.type === 'press').map((p) => p.ms);

    // 3. Drawing alone: orbit the camera (nothing deforms) from a spot without cage markers.
    let empty: { x: number; y: number } | null = null;
    for (let y = 150; y < HEIGHT - 150 && !empty; y += 25)
      for (let x = 150; x < WIDTH - 400 && !empty; x += 25) if (screen.every((p) => Math.hypot(p.x - x, p.y - y) > 30)) empty = { x, y };
    let orbitFrames: number[] = [];
    if (empty) {
      await page.mouse.move(empty.x, empty.y);
      await page.mouse.down();
      const orbitStart = await now();
      for (let i = 1; i <= Math.min(moves, 40); i++) {
        await page.mouse.move(empty.x + 3 * i, empty.y + (i % 2));
        await new Promise((r) => setTimeout(r, 8));
      }
      const orbitEnd = await now();
      await page.mouse.up();
      orbitFrames = (await take()).frames.filter((f) => f.t >= orbitStart && f.t <= orbitEnd).map((f) => f.work);
    }

    const frames = drag.frames.filter((f) => f.t >= dragStart && f.t <= dragEnd);
    const intervals = frames.slice(1).map((f, i) => f.t - frames[i].t);
    const moveHandlers = drag.pointer.filter((p) => p.type === 'pointermove').map((p) => p.ms);
    const release = drag.pointer.filter((p) => p.type === 'pointerup').map((p) => p.ms);
    console.log(`group: ${selected} of ${state.cage!.vertexCount} cage vertices (joint ${pair.j}, click ${pair.c})`);
    console.log(`drag frame (all main-thread work, GPU finished): ${stats(frames.map((f) => f.work))}`);
    console.log(`  of which deformation (interpolate + normals): ${stats(flushes)}`);
    console.log(`  drawing alone (orbit frame, same view):        ${stats(orbitFrames)}`);
    console.log(`J+click, then S+press (pick, group):            ${presses.map((ms) => ms.toFixed(1) + ' ms').join(', ')}`);
    console.log(`S+press after a drag (refit if stale, pick):    ${pressAfterDrag.map((ms) => ms.toFixed(1) + ' ms').join(', ')}`);
    console.log(`pointermove handler:                            ${stats(moveHandlers)}`);
    console.log(`interval between drawn frames while dragging:   ${stats(intervals)}`);
    console.log(`release (full W·cage recompute):                ${stats(release)}`);
    console.log(`${frames.length} frames drawn for ${moves} pointer moves in ${((dragEnd - dragStart) / 1000).toFixed(2)} s`);
    console.log(
      JSON.stringify({
        meshVertices: state.mesh!.vertexCount,
        cageVertices: state.cage!.vertexCount,
        groupVertices: selected,
        frameMsMedian: frames.length ? median(frames.map((f) => f.work)) : null,
        deformMsMedian: flushes.length ? median(flushes) : null,
        drawOnlyMsMedian: median(orbitFrames),
        frameIntervalMsMedian: median(intervals),
        pointerMoveMsMedian: median(moveHandlers),
        releaseFullRecomputeMs: median(release),
      }),
    );
  } finally {
    await browser.close();
    server?.kill();
  }
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
