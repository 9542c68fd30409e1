// Playback of dense meshes in the built page (vite preview, headless chromium, software WebGL).
// For each generated UV sphere (251k and 1M vertices, tests/support/sphere.ts) the page opens the
// mesh with a generated cage (target 400 faces, set in the panel; 'auto' picks the weight store):
// load → deformable seconds and the status line's step times (parse, cage, check, bind). Two
// keys are then made through the page (rest at 0 s; Stretch x 1.5 typed into the panel, key at
// 2 s), and a playback frame is timed as the issue measures it:
//
//   setTime(t) + meshPositions()  −  a second meshPositions()
//
// (the second call only copies the mesh out, so the copy is not counted): the curve, the
// interpolation and the normals of one frame before drawing, median of 19 times between the
// keys (and before those, the first frame between the keys once the page was idle for 2 s:
// firstFrameMs, with the hook's key mesh counts where the page has them). Then real playback
// (Space) for a few seconds: the page's own frame-time readout (status line), the main thread's long tasks (PerformanceObserver 'longtask') and the longest
// deformation step of a frame (Animator.tick + Deformer.flush, timed around the viewer's hook).
//
//   npx tsx bench/playback.bench.ts [--sizes 250k,1m] [--port 4302] [--build no] [--play 6] [--baseline URL]
//
// --baseline URL: another build of the page served at URL (e.g. main's `vite preview`) measured
// the same way right before this one, mesh by mesh, so both see the same load on the machine.
//
// GPU frames (web/app/gpu_frames.ts): for --gpu-sizes (default 250k; software WebGL evaluates
// 1M points slowly) the same page is opened with ?frames=gpu and a frame (the row vectors'
// upload, the positions pass, the normals pass) is timed two ways, median of GPU_FRAMES each:
//  - gpuFrameMs: the GPU's own time for the commands setTime(t) + cagePositions() issue (the
//    flush), from an EXT_disjoint_timer_query_webgl2 TIME_ELAPSED query around them, where the
//    context has the extension (gpuFrameClock names which; SwiftShader has none: null there);
//  - mainThreadToFinishedMs: setTime(t) + cagePositions() + a 1-pixel readPixels (waits for the
//    GPU) minus the same without setTime: main-thread time to a finished GPU frame, everywhere.
//
// Prints one JSON line last: per mesh, vertices, cage size, weight store, frame ms (median, p90),
// the frame path the page reports, load → deformable seconds and steps, long tasks while playing.
import type { Page } from 'playwright';
import { buildPage, launchChromium, startPreview } from './support/page_server';
import { statusSteps } from '../tests/support/status_steps';
import { uvSphereObj } from '../tests/support/sphere';
import { median } from './support/median';

const args = new Map<string, string>();
for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
const port = Number(args.get('port') ?? 4302);
const playSeconds = Number(args.get('play') ?? 6);
const TARGET_FACES = 400;
const FRAMES = 19;
const GPU_FRAMES = 7;
/** How long the page is left idle after the keys are made, before the first frame between them is timed. */
const IDLE_MS = 2000;
const IDLE_WAIT_MS = 20_000;
const gpuSizes = (args.get('gpu-sizes') ?? '250k').split(',').filter(Boolean);
/** UV spheres: rings × segments (+ 2 poles). */
const SIZES: Record<string, [number, number]> = { '250k': [479, 525], '1m': [958, 1045] };
const sizes = (args.get('sizes') ?? '250k,1m').split(',');
const baseline = args.get('baseline');
const round = (x: number, digits = 2) => Math.round(x * 10 ** digits) / 10 ** digits;

async function checkError(page: Page, what: string) {
  const error = await page.evaluate(() => window.cageApp.state().error);
  if (error) throw new Error(`${what}: ${error}`);
}

async function typeInto(page: Page, controller: string, value: string) {
  const field = page.locator('.lil-controller', { hasText: controller }).locator('input');
  await field.click();
  await field.press('Control+a');
  await field.pressSequentially(value);
  await field.press('Enter');
}

function quantile(xs: number[], f: number): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(f * s.length))];
}

async function measure(page: Page, url: string, name: string, obj: string) {
  await page.route(`**/bench-mesh/${name}`, (route) => route.fulfill({ body: obj, contentType: 'text/plain' }));
  await page.goto(url + '/?sample=spot');
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  await typeInto(page, 'Target faces', String(TARGET_FACES));
  const loadSeconds = await page.evaluate(async (file) => {
    const bytes = new Uint8Array(await (await fetch('/bench-mesh/' + file)).arrayBuffer());
    const start = performance.now();
    await window.cageApp.loadFile(file, bytes, 'mesh');
    await window.cageApp.ready();
    return (performance.now() - start) / 1000;
  }, name);
  await checkError(page, `opening ${name}`);
  const steps = Object.fromEntries(statusSteps((await page.locator('#status').textContent()) ?? '').map(([k, s]) => [k.split(':')[0], round(s)]));
  const state = await page.evaluate(() => window.cageApp.state());
  const store = await page.evaluate(() => window.cageApp.weightStore());
  // Two keys: the rest pose at 0 s, the whole cage stretched along x at 2 s (every cage vertex moves).
  await page.evaluate(() => window.cageApp.addKey(0));
  await page.evaluate(() => window.cageApp.setTime(2));
  await typeInto(page, 'Stretch x', '1.5');
  await page.evaluate(() => window.cageApp.meshPositions());
  await page.evaluate(() => window.cageApp.addKey(2));
  await checkError(page, 'making the keys');
  const keys = await page.evaluate(() => window.cageApp.keys().length);
  if (keys !== 2) throw new Error(`expected 2 keys, got ${keys}`);

  // The first frame between the keys after the page was idle for IDLE_MS (the keys' meshes
  // computed ahead where the page does that, else inside this frame), timed the same way.
  await page.waitForTimeout(IDLE_MS);
  // Where the page computes them ahead: until it holds both (a loaded machine's idle time comes late), at most IDLE_WAIT_MS more.
  const waitStart = Date.now();
  const keysHeldAfterMs = await page.waitForFunction(() => !window.cageApp.keyMeshes || (window.cageApp.keyMeshes()?.held ?? 2) >= 2, undefined, { timeout: IDLE_WAIT_MS, polling: 250 }) // not every frame: a pending frame shortens idle periods
    .then(() => IDLE_MS + Date.now() - waitStart, (error: Error) => (console.error('key meshes not held:', error.message), null));
  const firstFrameMs = await page.evaluate(() => {
    const t0 = performance.now();
    window.cageApp.setTime(1);
    window.cageApp.meshPositions();
    const t1 = performance.now();
    window.cageApp.meshPositions();
    return t1 - t0 - (performance.now() - t1);
  });
  const keyMeshes = await page.evaluate(() => (window.cageApp.keyMeshes ? window.cageApp.keyMeshes() : undefined));

  // The measurement: curve + interpolation + normals of one frame, the copy subtracted.
  const frames: number[] = [];
  for (let i = 0; i <= FRAMES; i++) {
    const t = (2 * (i + 0.5)) / (FRAMES + 1);
    const ms = await page.evaluate((time) => {
      const t0 = performance.now();
      window.cageApp.setTime(time);
      window.cageApp.meshPositions();
      const t1 = performance.now();
      window.cageApp.meshPositions();
      return t1 - t0 - (performance.now() - t1);
    }, t);
    if (i > 0) frames.push(ms); // the first one warms up
  }

  // Real playback: long tasks, the longest deformation step, the page's readout.
  await page.evaluate(() => {
    const w = window as unknown as { longTasks: number[] };
    w.longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.longTasks.push(e.duration);
    }).observe({ type: 'longtask' });
  });
  await page.evaluate(() => window.cageApp.setTime(0));
  await page.evaluate(() => window.cageApp.play());
  await new Promise((r) => setTimeout(r, playSeconds * 1000));
  const readout = (await page.locator('#status [data-testid=frame-time]').textContent().catch(() => null))?.trim() ?? null;
  await page.evaluate(() => window.cageApp.pause());
  const longTasks = await page.evaluate(() => (window as unknown as { longTasks: number[] }).longTasks);
  await page.unroute(`**/bench-mesh/${name}`);
  return {
    vertices: state.mesh!.vertexCount,
    cageVertices: state.cage!.vertexCount,
    cageFaces: state.cage!.triangleCount,
    store,
    firstFrameMs: round(firstFrameMs),
    keyMeshes,
    keysHeldAfterMs,
    frameMsMedian: round(median(frames)),
    frameMsP90: round(quantile(frames, 0.9)),
    loadToDeformableSeconds: round(loadSeconds),
    steps,
    playback: { seconds: playSeconds, readout, longTasksOver50ms: longTasks.filter((d) => d > 50).length, longestTaskMs: longTasks.length ? round(Math.max(...longTasks), 0) : 0 },
  };
}

/** The GPU path's frame: open with ?frames=gpu, two keys as above, GPU_FRAMES timed frames. */
async function measureGpu(page: Page, url: string, name: string, obj: string) {
  await page.route(`**/bench-mesh/${name}`, (route) => route.fulfill({ body: obj, contentType: 'text/plain' }));
  await page.goto(url + '/?sample=spot&frames=gpu');
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  await typeInto(page, 'Target faces', String(TARGET_FACES));
  await page.evaluate(async (file) => {
    const bytes = new Uint8Array(await (await fetch('/bench-mesh/' + file)).arrayBuffer());
    await window.cageApp.loadFile(file, bytes, 'mesh');
    await window.cageApp.ready();
  }, name);
  await checkError(page, `opening ${name}`);
  const path = await page.evaluate(() => window.cageApp.framePath());
  if (path !== 'GPU') return { path, frameMsMedian: null };
  await page.evaluate(() => window.cageApp.addKey(0));
  await page.evaluate(() => window.cageApp.setTime(2));
  await typeInto(page, 'Stretch x', '1.5');
  await page.evaluate(() => window.cageApp.addKey(2));
  const timerQuery = await page.evaluate(() => {
    const gl = (document.querySelector('#viewport canvas') as HTMLCanvasElement).getContext('webgl2')!;
    return gl.getExtension('EXT_disjoint_timer_query_webgl2') !== null;
  });
  const frames: number[] = [], gpuTimes: number[] = [];
  for (let i = 0; i <= GPU_FRAMES; i++) {
    const t = (2 * (i + 0.5)) / (GPU_FRAMES + 1);
    const gpuMs = timerQuery ? await gpuElapsedMs(page, t) : null;
    if (i > 0 && gpuMs !== null) gpuTimes.push(gpuMs);
    const ms = await page.evaluate((time) => {
      const gl = (document.querySelector('#viewport canvas') as HTMLCanvasElement).getContext('webgl2')!;
      const pixel = new Uint8Array(4);
      const t0 = performance.now();
      window.cageApp.setTime(time);
      window.cageApp.cagePositions();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      const t1 = performance.now();
      window.cageApp.cagePositions();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      return t1 - t0 - (performance.now() - t1);
    }, t);
    if (i > 0) frames.push(ms);
  }
  await page.unroute(`**/bench-mesh/${name}`);
  const gpuFrameClock = gpuTimes.length ? 'EXT_disjoint_timer_query_webgl2' : null;
  return { path, gpuFrameClock, gpuFrameMs: gpuTimes.length ? round(median(gpuTimes)) : null, mainThreadToFinishedMs: round(median(frames)), frames: frames.length };
}

/** The GPU time of the commands one flush to `time` issues (TIME_ELAPSED query), or null when the GPU reported a disjoint interval. */
function gpuElapsedMs(page: Page, time: number): Promise<number | null> {
  return page.evaluate(async (t) => {
    const gl = (document.querySelector('#viewport canvas') as HTMLCanvasElement).getContext('webgl2')!;
    const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2')!;
    window.cageApp.cagePositions(); // anything pending goes before the query
    const query = gl.createQuery()!;
    gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
    window.cageApp.setTime(t);
    window.cageApp.cagePositions();
    gl.endQuery(ext.TIME_ELAPSED_EXT);
    // Results arrive frames later; the page keeps drawing meanwhile.
    for (let i = 0; i < 600 && !gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE); i++) await new Promise(requestAnimationFrame);
    const ok = gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE) && !gl.getParameter(ext.GPU_DISJOINT_EXT);
    const ns = ok ? (gl.getQueryParameter(query, gl.QUERY_RESULT) as number) : NaN;
    gl.deleteQuery(query);
    return Number.isNaN(ns) ? null : ns / 1e6;
  }, time);
}

async function main() {
  if (args.get('build') !== 'no') buildPage();
  const { url, server } = await startPreview(port, args.get('url'));
  const browser = await launchChromium();
  const rows: Record<string, unknown> = {};
  try {
    for (const size of sizes) {
      const [rings, segments] = SIZES[size];
      const obj = uvSphereObj(rings, segments);
      for (const [which, at] of baseline ? [['baseline', baseline], ['this', url]] : [['this', url]]) {
        const page = await browser.newPage({ viewport: { width: 1100, height: 750 } });
        page.on('pageerror', (e) => console.error('page error:', e.message));
        const row = await measure(page, at, `sphere${size}.obj`, obj);
        console.error(`sphere${size} (${at}):`, JSON.stringify(row));
        rows[baseline ? `${size} ${which}` : size] = row;
        await page.close();
      }
      if (gpuSizes.includes(size)) {
        const page = await browser.newPage({ viewport: { width: 1100, height: 750 } });
        page.on('pageerror', (e) => console.error('page error:', e.message));
        const row = await measureGpu(page, url, `sphere${size}.obj`, obj);
        console.error(`sphere${size} GPU frames (${url}):`, JSON.stringify(row));
        rows[`${size} gpu`] = row;
        await page.close();
      }
    }
  } finally {
    await browser.close();
    server?.kill();
  }
  console.log(JSON.stringify({ cores: (await import('node:os')).cpus().length, framesPerMedian: FRAMES, rows }));
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
