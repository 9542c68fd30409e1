// A million vertices through the real page: a generated 1,000,000-vertex torus is read, gets a
// generated cage (the panel's default target), is bound in the workers and then deformed by a
// real mouse drag of a cage vertex. Asserted: the rest pose is the input bit for bit (as
// float32); after the drag the mesh is rest + w_v · δ for the dragged vertex v, with w_v
// computed here, in Node, by the wasm kernel for a sample of points (within the fixed16
// store's bound, which 'auto' picks at this size), and every point moved along δ; the peak memory footprint (page and worker
// wasm heaps plus the JavaScript heaps) stays within 1.2 GB, both as the page reports it in its
// status line and as measured here with performance.measureUserAgentSpecificMemory() (which
// counts the page's and workers' JavaScript heaps but not wasm memories, so the wasm heaps the
// page reports are added).
//
// Printed as JSON, never asserted: load → deformable seconds (from the fetch, and from the
// file handed to the page), the page's step times, the
// memory breakdown, and the main thread's long tasks while binding. Software-rendered headless
// chromium on 2 cores draws 1M vertices in about a second, hence the long timeout and the few
// drag steps; drawing is not what this test is about.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, test } from '@playwright/test';
import config from '../../playwright.config';
import { statusSteps } from '../support/status_steps';
import { torusObj } from '../support/torus';
import { loadCoreModule } from '../../web/core/wasm_module';
import { computeWeights } from '../../web/core/mvc';
import { parseObj } from '../../web/core/obj_parser';
import { at, clickableVertices, diagonal, norm, projectCage, sub, view, type V3 } from './support/cage_gestures';
import { cpuFramePath } from './support/page';

const AROUND = 1000, TUBE = 1000;
const N = AROUND * TUBE;
const PEAK_BUDGET_BYTES = 1.2e9;
const WIDTH = 1100, HEIGHT = 750;

// Memory measurement answers at once instead of at the next garbage collection.
test.use({
  launchOptions: { ...config.use!.launchOptions, args: [...config.use!.launchOptions!.args!, '--enable-blink-features=ForceEagerMeasureMemory'] },
});

interface Footprint {
  pageWasmBytes: number;
  workerWasmBytes: number[];
  jsHeapBytes: number | null;
  totalBytes: number;
}
interface Sample {
  t: number;
  /** measureUserAgentSpecificMemory: JavaScript (and DOM) of the page and its workers. */
  uaBytes: number;
  wasm: number;
}

test('a 1M-vertex mesh loads, gets a cage, binds and follows a mouse drag; peak memory ≤ 1.2 GB', async ({ page }) => {
  test.setTimeout(900_000);
  const objText = torusObj(AROUND, TUBE);
  const obj = Buffer.from(objText);
  const rest = parseObj('torus1m.obj', obj).positions; // what the file says, read here
  await page.route('**/scale-test/torus1m.obj', (route) => route.fulfill({ body: obj, contentType: 'text/plain' }));

  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(true);

  // Long tasks and memory, recorded by the page from now on. The threaded core's heap is a
  // SharedArrayBuffer, which measureUserAgentSpecificMemory counts in the page and again in each
  // pthread worker holding it (web/core/wasm_module.ts); it is taken out of those figures here,
  // then counted once with the wasm heaps.
  const sharedHeap = (await cpuFramePath(page)) !== 'CPU, 1 thread';
  await page.evaluate((shared) => {
    const w = window as unknown as { longTasks: [number, number][]; memorySamples: Sample[]; stopSampling: () => void };
    w.longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.longTasks.push([e.startTime, e.duration]);
    }).observe({ type: 'longtask' });
    w.memorySamples = [];
    let running = true;
    w.stopSampling = () => (running = false);
    type Measured = { bytes: number; breakdown: { bytes: number; attribution: { url: string }[] }[] };
    const measure = (performance as unknown as { measureUserAgentSpecificMemory(): Promise<Measured> }).measureUserAgentSpecificMemory.bind(performance);
    void (async () => {
      while (running) {
        const t = performance.now();
        const { bytes, breakdown } = await measure();
        const { pageWasmBytes, workerWasmBytes } = window.cageApp.memory().current;
        const pthreads = breakdown.filter((b) => b.attribution.some((a) => a.url.includes('cagedeform_core_threads.worker'))).length;
        const sharedCounted = shared ? 1 + pthreads : 0;
        w.memorySamples.push({ t, uaBytes: bytes - sharedCounted * pageWasmBytes, wasm: pageWasmBytes + workerWasmBytes.reduce((a, b) => a + b, 0) });
        await new Promise((r) => setTimeout(r, 1000));
      }
    })();
  }, sharedHeap);

  const start = Date.now();
  // Handed over through the hook, as the 250k test does: this measures loading, not input.
  // fileToDeformableSeconds leaves out the fetch (Playwright hands the route's 72 MB over slowly).
  const { ok, fileToDeformableSeconds } = await page.evaluate(async () => {
    const bytes = new Uint8Array(await (await fetch('/scale-test/torus1m.obj')).arrayBuffer());
    const given = performance.now();
    const loaded = await window.cageApp.loadFile('torus1m.obj', bytes, 'mesh');
    await window.cageApp.ready();
    return { ok: loaded, fileToDeformableSeconds: (performance.now() - given) / 1000 };
  });
  const loadToDeformableSeconds = (Date.now() - start) / 1000;
  const state = await page.evaluate(() => window.cageApp.state());
  expect(ok, state.error ?? '').toBe(true);
  expect(state.mesh).toEqual({ name: 'torus1m.obj', vertexCount: N, triangleCount: 2 * N });
  expect(state.cage?.source).toBe('generated');
  expect(state.error).toBeNull();
  const status = (await page.locator('#status').textContent()) ?? '';
  expect(status).toMatch(/bound 1000000×\d+, mean value \([\d.]+ MiB, fixed16\)/);
  expect(status).toMatch(/peak memory \d+ MiB \(page wasm \d+ MiB, worker wasm [\d +]+ MiB, page JS \d+ MiB\)/);

  // Rest pose: the displayed mesh is the file's positions as float32, bit for bit (sampled).
  const sample: number[] = [];
  for (let p = 0; p < N; p += 997) sample.push(p);
  const meshAt = (indices: number[]) => page.evaluate((ix) => {
    const m = window.cageApp.meshPositions();
    return ix.flatMap((p) => [m[3 * p], m[3 * p + 1], m[3 * p + 2]]);
  }, indices);
  const restShown = await meshAt(sample);
  sample.forEach((p, k) => {
    for (let d = 0; d < 3; d++) expect(restShown[3 * k + d]).toBe(Math.fround(rest[3 * p + d]));
  });

  // A real drag of one cage vertex in the view plane.
  const cageBefore = await page.evaluate(() => Array.from(window.cageApp.cagePositions()));
  const cageTriangles = await page.evaluate(() => Array.from(window.cageApp.cageTriangles()));
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const clickable = clickableVertices(cageBefore, screen, eye, WIDTH, HEIGHT);
  expect(clickable.length).toBeGreaterThan(0);
  const v = clickable[0];
  const from = screen[v], to = { x: screen[v].x + 60, y: screen[v].y - 40 };
  await page.evaluate(() => {
    (window as unknown as { meshBefore: Float32Array }).meshBefore = window.cageApp.meshPositions();
  });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 3 });
  await page.mouse.up();

  const cageAfter = await page.evaluate(() => Array.from(window.cageApp.cagePositions()));
  for (let u = 0; u < cageAfter.length / 3; u++) if (u !== v) expect(at(cageAfter, u)).toEqual(at(cageBefore, u));
  const delta = sub(at(cageAfter, v), at(cageBefore, v));
  const diag = diagonal(rest);
  expect(norm(delta)).toBeGreaterThan(1e-3 * diag);

  // Every point moved along δ (MVC: mesh − rest = w_v · δ), and some moved a lot.
  const along = await page.evaluate((d) => {
    const before = (window as unknown as { meshBefore: Float32Array }).meshBefore;
    const after = window.cageApp.meshPositions();
    const len = Math.hypot(d[0], d[1], d[2]);
    const u = [d[0] / len, d[1] / len, d[2] / len];
    let maxAcross = 0, maxAlong = 0;
    for (let i = 0; i < after.length; i += 3) {
      const x = after[i] - before[i], y = after[i + 1] - before[i + 1], z = after[i + 2] - before[i + 2];
      const a = x * u[0] + y * u[1] + z * u[2];
      maxAlong = Math.max(maxAlong, Math.abs(a));
      maxAcross = Math.max(maxAcross, Math.hypot(x - a * u[0], y - a * u[1], z - a * u[2]));
    }
    return { maxAcross, maxAlong };
  }, delta);
  expect(along.maxAlong).toBeGreaterThan(0.05 * norm(delta));
  expect(along.maxAcross).toBeLessThan(1e-5 * diag);

  // Against w_v from the kernel run here, on the points nearest the dragged vertex and a strided sample.
  const cv = at(cageBefore, v);
  const byDistance = Array.from({ length: N }, (_, p) => p)
    .filter((p) => p % 7 === 0)
    .map((p) => [norm(sub(at(rest, p), cv)), p] as const)
    .sort((a, b) => a[0] - b[0])
    .slice(0, 1000)
    .map(([, p]) => p);
  const checked = [...byDistance, ...sample];
  const points = new Float64Array(checked.flatMap((p) => at(rest, p)));
  const core = await loadCoreModule({ wasmBinary: readFileSync(fileURLToPath(new URL('../../web/core/generated/cagedeform_core.wasm', import.meta.url))) });
  const W = computeWeights(core, points, Float64Array.from(cageBefore), Int32Array.from(cageTriangles)); // W[c * count + k]
  const shown = await meshAt(checked);
  let worst = 0;
  checked.forEach((p, k) => {
    const w = W[v * checked.length + k];
    // fixed16 rounding (wasm/src/mvc/fixed16_weights.h: (2^-16 + 2^-13) · M · |δ| with M, the
    // largest weight of the row in the point's block, at most 1 inside the cage) plus float32
    // rounding of the result.
    const bound = (2 ** -16 + 2 ** -13) * norm(delta) + 1e-6 * diag;
    const expected: V3 = [0, 1, 2].map((d) => Math.fround(rest[3 * p + d]) + w * delta[d]) as V3;
    const error = norm(sub(at(shown, k), expected));
    worst = Math.max(worst, error / bound);
  });
  expect(worst).toBeLessThanOrEqual(1);
  expect(Math.max(...byDistance.map((_, k) => W[v * checked.length + k]))).toBeGreaterThan(0.05);

  // Memory: the page's own figure and the one measured here.
  const { memory, samples, longTasks, bind } = await page.evaluate(() => {
    const w = window as unknown as { longTasks: [number, number][]; memorySamples: Sample[]; stopSampling: () => void };
    w.stopSampling();
    const [bindEntry] = performance.getEntriesByName('cagedeform bind').slice(-1);
    return { memory: window.cageApp.memory(), samples: w.memorySamples, longTasks: w.longTasks, bind: { start: bindEntry.startTime, end: bindEntry.startTime + bindEntry.duration } };
  });
  const pagePeak = memory.peak as Footprint;
  expect(samples.length).toBeGreaterThan(2);
  const measuredPeak = samples.reduce((m, s) => (s.uaBytes + s.wasm > m.uaBytes + m.wasm ? s : m));

  const whileBinding = longTasks.filter(([t, d]) => t < bind.end && t + d > bind.start);
  const steps = Object.fromEntries(statusSteps(status));
  const mib = (b: number) => Math.round(b / 2 ** 20);
  console.log(
    JSON.stringify({
      million: { vertices: N, cageVertices: state.cage!.vertexCount, cageTriangles: state.cage!.triangleCount, fileMiB: mib(obj.length) },
      loadToDeformableSeconds,
      fileToDeformableSeconds,
      stepSeconds: steps,
      bindSeconds: (bind.end - bind.start) / 1000,
      longTasksWhileBinding: { count: whileBinding.length, maxMs: Math.round(Math.max(0, ...whileBinding.map(([, d]) => d))), durationsMs: whileBinding.map(([, d]) => Math.round(d)) },
      peakMiB: {
        page: { total: mib(pagePeak.totalBytes), pageWasm: mib(pagePeak.pageWasmBytes), workerWasm: pagePeak.workerWasmBytes.map(mib), pageJs: mib(pagePeak.jsHeapBytes ?? 0) },
        samples: samples.map((s) => [Math.round(s.t), mib(s.uaBytes), mib(s.wasm)]),
        measured: { total: mib(measuredPeak.uaBytes + measuredPeak.wasm), userAgentSpecificMemory: mib(measuredPeak.uaBytes), wasmHeaps: mib(measuredPeak.wasm), samples: samples.length },
      },
      dragCheck: { worstOverBound: worst, maxAcrossOverDiag: along.maxAcross / diag },
      status,
    }),
  );
  expect(pagePeak.jsHeapBytes).not.toBeNull();
  expect(pagePeak.totalBytes).toBeLessThanOrEqual(PEAK_BUDGET_BYTES);
  expect(measuredPeak.uaBytes + measuredPeak.wasm).toBeLessThanOrEqual(PEAK_BUDGET_BYTES);
  expect(errors).toEqual([]);
});
