// A CPU playback frame's wasm passes on one thread and on every core, side by side in one
// headless-chromium page (the built site under `vite preview`, cross-origin isolated), so that
// each variant sees the same load on the machine:
//
//   single    the one-thread core (cagedeform_core.wasm): fixed16 pass + scatter normals
//   threads1  the threaded core (-pthread) at 1 thread: fixed16 pass + scatter normals
//   threads1split  the same with the split normals (their cost without a second thread)
//   threadsN  the threaded core at N = defaultPoolSize() threads: fixed16 pass + split normals
//             (4 face ranges per thread, as web/core/heap_normals.ts plans them)
//
// Each variant also times the pass a frame between two keys runs instead of the fixed16 pass
// (web/core/animation/key_meshes.ts): `blend2`, the blend of two keys' meshes
// (wasm/src/common/blend_positions.h), and `blendFrame` = blend2 + normals.
//
// Sizes: 1,048,576 points × 202 rows (101 fixed16 pairs, every pair non-zero: a full frame of
// the playback bench's 1M sphere), normals of a 1024 × 1024 grid (2,093,058 triangles).
// Variants alternate within each repetition; medians of REPS, in ms, and ratios to `single`.
//
//   npx tsx bench/frame_threads.bench.ts [--port 4303] [--build no] [--reps 9]
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { buildPage, launchChromium, startPreview } from './support/page_server';
import { median } from './support/median';
import { defaultPoolSize } from '../web/core/worker_pool';

const args = new Map<string, string>();
for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
const port = Number(args.get('port') ?? 4303);
const reps = Number(args.get('reps') ?? 9);
const generated = (file: string) => fileURLToPath(new URL('../web/core/generated/' + file, import.meta.url));
const round = (x: number) => Math.round(x * 100) / 100;

interface Sizes {
  side: number;
  rows: number;
  reps: number;
  threads: number;
  assets: { glue: string; wasm: string; worker: string };
}

/** Runs in the page: both cores, their blocks, the timed passes. */
async function timePasses({ side, rows, reps, threads, assets }: Sizes): Promise<Record<string, number[]>> {
  type Core = { HEAPU8: Uint8Array; _malloc(n: number): number } & Record<string, (...a: number[]) => number>;
  const single: Core = await (await import('/bench-single/cagedeform_core.mjs' as string)).default({});
  const glue = new URL(assets.glue, location.href).href;
  const threaded: Core = await (await import(glue)).default({
    threadWorkers: threads - 1,
    mainScriptUrlOrBlob: glue,
    locateFile: (f: string) => new URL(f.endsWith('.wasm') ? assets.wasm : assets.worker, location.href).href,
  });
  const n = side * side, pairs = Math.ceil(rows / 2), triangleCount = 2 * (side - 1) * (side - 1);
  const setUp = (core: Core, split: boolean) => {
    const at = (bytes: number) => core._malloc(bytes) >>> 0;
    const b = { codes: at(4 * pairs * n), scales: at(4 * Math.ceil(n / 1024) * rows), vectors: at(48 * pairs), base: at(12 * n), out: at(12 * n),
      blendSources: at(8), blendWeights: at(16), blendOut: at(12 * n), triangles: at(12 * triangleCount), scratch: at(16 * n), normals: at(12 * n), bounds: at(24), firstFace: split ? at(4 * n) : 0, deferred: split ? at(4 * triangleCount) : 0, deferredCount: 0 };
    const codes = new Int16Array(core.HEAPU8.buffer, b.codes, 2 * pairs * n);
    for (let i = 0; i < codes.length; i++) codes[i] = ((i * 2654435761) >>> 16) % 20000 - 10000;
    new Float32Array(core.HEAPU8.buffer, b.scales, Math.ceil(n / 1024) * rows).fill(1e-5);
    new Float64Array(core.HEAPU8.buffer, b.vectors, 6 * pairs).forEach((_, i, v) => (v[i] = Math.sin(i + 1)));
    const base = new Float32Array(core.HEAPU8.buffer, b.base, 3 * n);
    for (let i = 0; i < n; i++) base.set([i % side, Math.floor(i / side), Math.sin(i)], 3 * i);
    const t = new Int32Array(core.HEAPU8.buffer, b.triangles, 3 * triangleCount);
    let k = 0;
    for (let r = 0; r + 1 < side; r++)
      for (let c = 0; c + 1 < side; c++) {
        const a = r * side + c;
        t.set([a, a + 1, a + side + 1, a, a + side + 1, a + side], k);
        k += 6;
      }
    new Uint32Array(core.HEAPU8.buffer, b.blendSources, 2).set([b.base, b.out]);
    new Float64Array(core.HEAPU8.buffer, b.blendWeights, 2).set([0.4, 0.6]);
    if (split) b.deferredCount = core._cd_plan_split_normals(b.triangles, triangleCount, n, 4 * threads, b.firstFace, b.deferred);
    return b;
  };
  const s = setUp(single, false), m = setUp(threaded, true);
  const frame = (core: Core, b: typeof s, split: boolean) => {
    const t0 = performance.now();
    core._cd_fixed16_add_pairs(b.codes, b.scales, n, rows, 0, pairs, b.vectors, b.base, b.out);
    const t1 = performance.now();
    if (split) core._cd_vertex_normals_split(b.out, n, b.triangles, triangleCount, 4 * threads, b.firstFace, b.deferred, b.deferredCount, b.scratch, b.normals, b.bounds);
    else core._cd_vertex_normals(b.out, n, b.triangles, triangleCount, b.scratch, b.normals, b.bounds);
    const t2 = performance.now();
    core._cd_blend_positions(b.blendSources, b.blendWeights, 2, 3 * n, b.blendOut);
    return [t1 - t0, t2 - t1, performance.now() - t2];
  };
  const out: Record<string, number[]> = {};
  const record = (name: string, [a, b, c]: number[]) => {
    (out[name + ' fixed16'] ??= []).push(a);
    (out[name + ' normals'] ??= []).push(b);
    (out[name + ' frame'] ??= []).push(a + b);
    (out[name + ' blend2'] ??= []).push(c);
    (out[name + ' blendFrame'] ??= []).push(c + b);
  };
  for (let rep = 0; rep <= reps; rep++) {
    const first = rep === 0; // warm-up
    const one = frame(single, s, false);
    // Stopped pthreads give their Worker back when this thread next runs its event loop.
    const settle = () => new Promise((r) => setTimeout(r, 30));
    threaded._cd_set_thread_count(1);
    await settle();
    const t1 = frame(threaded, m, false);
    const t1s = frame(threaded, m, true);
    threaded._cd_set_thread_count(threads);
    await settle();
    const tn = frame(threaded, m, true);
    if (first) continue;
    record('single', one), record('threads1', t1), record('threads1split', t1s), record(`threads${threads}`, tn);
  }
  return out;
}

async function main() {
  if (args.get('build') !== 'no') buildPage();
  const assetsDir = fileURLToPath(new URL('../dist/assets/', import.meta.url));
  const find = (pattern: RegExp) => './assets/' + readdirSync(assetsDir).find((f) => pattern.test(f));
  const assets = { glue: find(/^cagedeform_core_threads-.*\.mjs$/), wasm: find(/^cagedeform_core_threads-.*\.wasm$/), worker: find(/^cagedeform_core_threads\.worker-.*\.js$/) };
  const { url, server } = await startPreview(port, args.get('url'));
  const browser = await launchChromium();
  try {
    const page = await browser.newPage();
    for (const file of ['cagedeform_core.mjs', 'cagedeform_core.wasm'])
      await page.route('**/bench-single/' + file, (route) =>
        route.fulfill({ body: readFileSync(generated(file)), contentType: file.endsWith('.wasm') ? 'application/wasm' : 'text/javascript', headers: { 'Cross-Origin-Resource-Policy': 'same-origin' } }),
      );
    await page.goto(url + '/?sample=spot');
    await page.evaluate('globalThis.__name = (f) => f'); // tsx keeps function names with a helper the page lacks
    const threads = defaultPoolSize(await page.evaluate(() => navigator.hardwareConcurrency));
    const times = await page.evaluate(timePasses, { side: 1024, rows: 202, reps, threads, assets });
    const medians = Object.fromEntries(Object.entries(times).map(([k, v]) => [k, round(median(v))]));
    const ratios = Object.fromEntries(
      Object.keys(medians).filter((k) => !k.startsWith('single')).map((k) => [k, round(medians[k] / medians['single ' + k.split(' ')[1]])]),
    );
    console.log(JSON.stringify({ points: 1024 * 1024, rows: 202, threads, reps, medianMs: medians, ratioToSingle: ratios }));
  } finally {
    await browser.close();
    server?.kill();
  }
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
