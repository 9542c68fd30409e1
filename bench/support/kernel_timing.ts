// The MVC kernel alone, timed the same way in two engines: Node (this process) and a dedicated
// worker in the page's Chromium. Both run the one timing loop below, compiled from the same
// source text in each (new Function), so the only difference is the engine: the same wasm
// build, the same heap copies outside the timing, the same calls. page_bind.bench.ts sets the
// page's binding against both.
import type { Page } from 'playwright';
import { paddedRowStride } from '../../web/core/cage_kernel';
import type { CoreModule } from '../../web/core/wasm_module';

/** What one timing gives: median wall ns per point–triangle pair over the samples, and the counts to turn CPU seconds measured outside into ns per pair. */
export interface KernelTiming {
  /** Median over the samples of wall ns per pair. */
  wallNsPerPair: number;
  /** Kernel calls timed (the samples), and calls made in all (with the warm-up). */
  timedCalls: number;
  allCalls: number;
  pairsPerCall: number;
}

/**
 * Body of `(core, points, cage, triangles, samples, kernel, rowStride) => KernelTiming` (kernel
 * 'mvc' or 'green': which of the two coordinate kernels, one C signature; rowStride as the
 * page's workers lay their blocks out, cage_kernel.ts paddedRowStride): copies the inputs into the
 * heap, runs the kernel once to warm up (V8 tiers wasm up from its baseline compiler on the
 * next call), then `samples` runs of ≥ 250 ms each.
 */
const TIMING_BODY = `
  const n = points.length / 3, c = cage.length / 3, t = triangles.length / 3;
  const copy = (a) => {
    const p = core._malloc(a.byteLength) >>> 0;
    core.HEAPU8.set(new Uint8Array(a.buffer, a.byteOffset, a.byteLength), p);
    return p;
  };
  const pp = copy(points), cp = copy(cage), tp = copy(triangles);
  const green = kernel === 'green';
  const out = core._malloc(4 * rowStride * (green ? c + t : c)) >>> 0;
  const call = green ? core._cd_green_coordinates : core._cd_mvc_weights;
  const run = () => {
    if (call(pp, n, cp, c, tp, t, out, rowStride) !== 0) throw new Error('kernel failed');
  };
  run();
  let allCalls = 1, timedCalls = 0;
  const ns = [];
  for (let s = 0; s < samples; s++) {
    let calls = 0;
    const start = performance.now();
    let now = start;
    do {
      run();
      calls++;
      now = performance.now();
    } while (now - start < 250);
    ns.push(((now - start) * 1e6) / (calls * n * t));
    timedCalls += calls;
    allCalls += calls;
  }
  for (const p of [pp, cp, tp, out]) core._free(p);
  ns.sort((a, b) => a - b);
  const m = ns.length % 2 ? ns[(ns.length - 1) / 2] : (ns[ns.length / 2 - 1] + ns[ns.length / 2]) / 2;
  return { wallNsPerPair: m, timedCalls, allCalls, pairsPerCall: n * t };
`;

/** Every `stride`-th point, about `count` of them: the sample the kernel is timed on. */
export function strided(positions: Float64Array, count: number): Float64Array {
  const n = positions.length / 3;
  const stride = Math.max(1, Math.floor(n / count));
  const out = new Float64Array(3 * Math.ceil(n / stride));
  for (let i = 0, k = 0; i < n; i += stride, k++) out.set(positions.subarray(3 * i, 3 * i + 3), 3 * k);
  return out;
}

/** The kernel timed: the MVC weights (what page_bind.bench.ts compares with) or Green coordinates. */
export type TimedKernel = 'mvc' | 'green';

type TimingFunction = (core: CoreModule, points: Float64Array, cage: Float64Array, triangles: Int32Array, samples: number, kernel: TimedKernel, rowStride: number) => KernelTiming;

/** The kernel in this process (Node), with its CPU ns per pair over the timed samples and the warm-up. */
export function nodeKernelTiming(core: CoreModule, points: Float64Array, cage: Float64Array, triangles: Int32Array, samples: number, kernel: TimedKernel = 'mvc'): KernelTiming & { cpuNsPerPair: number } {
  const time = new Function('core', 'points', 'cage', 'triangles', 'samples', 'kernel', 'rowStride', TIMING_BODY) as TimingFunction;
  const cpu = process.cpuUsage();
  const timing = time(core, points, cage, triangles, samples, kernel, paddedRowStride(points.length / 3));
  const used = process.cpuUsage(cpu);
  return { ...timing, cpuNsPerPair: ((used.user + used.system) * 1e3) / (timing.allCalls * timing.pairsPerCall) };
}

/**
 * A dedicated worker in `page` that loads the same wasm build (the Emscripten module's own
 * source and the .wasm bytes, given here) and answers timing requests with the same loop.
 * The page's Content-Security-Policy runs only its own origin's scripts and no eval, so both
 * scripts are served at `/bench-kernel/` of the page's origin (routed here), the loop written
 * into the worker's source. It stays up, so later timings find the kernel compiled
 * (stopPageKernelWorker ends it).
 */
export async function startPageKernelWorker(page: Page, moduleSource: string, wasm: Uint8Array): Promise<void> {
  const workerSource = `import createCoreModule from './core.mjs';
    function time(core, points, cage, triangles, samples, kernel, rowStride) {${TIMING_BODY}}
    let core;
    onmessage = async (e) => {
      if (e.data.wasm) { core = await createCoreModule({ wasmBinary: e.data.wasm }); postMessage('ready'); return; }
      const { points, cage, triangles, samples, kernel, rowStride } = e.data;
      postMessage(time(core, points, cage, triangles, samples, kernel, rowStride));
    };`;
  // The page is cross-origin isolated (vite.config.ts): a worker script must say it embeds under the same policy.
  const headers = { 'Cross-Origin-Embedder-Policy': 'require-corp', 'Cross-Origin-Resource-Policy': 'same-origin' };
  await page.route('**/bench-kernel/worker.mjs', (route) => route.fulfill({ body: workerSource, contentType: 'text/javascript', headers }));
  await page.route('**/bench-kernel/core.mjs', (route) => route.fulfill({ body: moduleSource, contentType: 'text/javascript', headers }));
  await page.evaluate(async (wasmBase64) => {
    const worker = new Worker('/bench-kernel/worker.mjs', { type: 'module', name: 'bench-kernel' });
    const wasm = Uint8Array.from(atob(wasmBase64), (ch) => ch.charCodeAt(0));
    await new Promise<void>((resolve, reject) => {
      worker.onmessage = () => resolve();
      worker.onerror = (e) => reject(new Error('bench kernel worker: ' + (e.message || 'failed to start')));
      worker.postMessage({ wasm });
    });
    (window as unknown as { benchKernelWorker: Worker }).benchKernelWorker = worker;
  }, Buffer.from(wasm).toString('base64'));
}

/** One timing in the page's kernel worker (startPageKernelWorker first). */
export function pageKernelTiming(page: Page, points: Float64Array, cage: Float64Array, triangles: Int32Array, samples: number, kernel: TimedKernel = 'mvc'): Promise<KernelTiming> {
  return page.evaluate(
    ({ points, cage, triangles, samples, kernel, rowStride }) =>
      new Promise<KernelTiming>((resolve, reject) => {
        const worker = (window as unknown as { benchKernelWorker: Worker }).benchKernelWorker;
        worker.onmessage = (e) => resolve(e.data);
        worker.onerror = (e) => reject(new Error('bench kernel worker: ' + e.message));
        worker.postMessage({ points: new Float64Array(points), cage: new Float64Array(cage), triangles: new Int32Array(triangles), samples, kernel, rowStride });
      }),
    { points: [...points], cage: [...cage], triangles: [...triangles], samples, kernel, rowStride: paddedRowStride(points.length / 3) },
  );
}

export function stopPageKernelWorker(page: Page): Promise<void> {
  return page.evaluate(() => (window as unknown as { benchKernelWorker: Worker }).benchKernelWorker.terminate());
}
