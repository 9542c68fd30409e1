// Binding in the page against the kernel alone, same run. For each generated torus (43k, 164k
// and 1M vertices) the built page (vite preview, headless chromium, 2 workers on this machine)
// opens the mesh, which generates a cage (target 400 faces, set in the panel): that first bind
// runs the cage check beside it (before it at 1M: scene_builder.ts CHECK_FIRST_ABOVE_BYTES), and
// that opening gives load → deformable seconds and its peak memory (cageApp.memory()). The same cage is then opened again as a cage file several
// times (the check's report is reused: the bind alone), and each bind's time is read from the
// page's own status line ("bound N×C … in X s"; parsing, cage generation and the cage check are
// separate steps). Before every bind and after the last, the MVC kernel alone is timed on the
// same wasm build (1 thread, heap copies outside the timing, as bench/mvc_wasm.bench.ts does) on
// a strided sample of the same mesh's points against the same cage, in Node and in a dedicated
// worker of the page, turn about (support/kernel_timing.ts: one timing loop for both), so the
// engine's share of the gap (the same kernel in Chromium's V8 against Node's) is measured too.
//
//   npx tsx bench/page_bind.bench.ts [--sizes 43k,164k,1m] [--reps 5] [--port 4301] [--build no] [--baseline URL]
//
// --baseline URL: another build of the page served at URL (e.g. an older commit's `vite
// preview`) is opened beside this one, given the same mesh and then this page's cage, and each
// repetition binds in both pages (taking turns going first), then times the kernel: the same load hits
// both, and the row adds the baseline's binds, ratios and CPU and the speed-up over it.
//
// It builds the page first (vite build) unless --build no. Prints one JSON line last: per mesh,
// pairs, kernel ns/pair (1 worker), page ns/pair with the page's workers, and
// page ÷ (kernel ÷ workers) — the goal is ≤ 1.3 — as the median of each bind's ratio to
// the kernel figures measured either side of it; the same against the page worker's kernel; and
// the CPU per pair of the page's workers (Linux /proc) against both kernels' CPU.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Browser, Page } from 'playwright';
import { buildPage, launchChromium, startPreview } from './support/page_server';
import { loadCoreModule } from '../web/core/wasm_module';
import { parseObj } from '../web/core/obj_parser';
import { statusSteps } from '../tests/support/status_steps';
import { BIND_MEASURE } from '../web/core/bind';
import { torusObj } from '../tests/support/torus';
import { pageCpuSeconds } from './support/page_cpu';
import { nodeKernelTiming, pageKernelTiming, startPageKernelWorker, stopPageKernelWorker, strided } from './support/kernel_timing';
import { median } from './support/median';

const args = new Map<string, string>();
for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
const port = Number(args.get('port') ?? process.env.E2E_PORT ?? 4181);
const reps = Number(args.get('reps') ?? 5);
const TARGET_FACES = 400;
/** Torus grids: around × tube vertices. */
const SIZES: Record<string, [number, number]> = { '43k': [208, 208], '164k': [405, 405], '1m': [1000, 1000] };
const sizes = (args.get('sizes') ?? '43k,164k,1m').split(',');
const baselineUrl = args.get('baseline');

const round = (x: number, digits = 2) => Math.round(x * 10 ** digits) / 10 ** digits;

/** Waits until the page is idle, with the new scene drawn (software WebGL: drawing a large mesh
 *  takes a few hundred ms of CPU, which must not overlap the next kernel timing or bind). */
async function waitIdle(page: Page, what: string) {
  await page.evaluate(() => window.cageApp.ready());
  const error = await page.evaluate(() => window.cageApp.state().error);
  if (error) throw new Error(`${what}: ${error}`);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  // The page builds its picking trees in idle callbacks after a bind (about a second of CPU at
  // 1M vertices): two idle periods in a row mean that work is done and cannot overlap the next
  // timing (the other page's bind, with --baseline).
  for (let i = 0; i < 2; i++) await page.evaluate(() => new Promise((r) => requestIdleCallback(() => r(null), { timeout: 10_000 })));
  await new Promise((r) => setTimeout(r, 500));
}

/** Seconds of the last status-line step starting with `prefix` ("bound …", "cage checked"), or null. */
async function stepSeconds(page: Page, prefix: string): Promise<number | null> {
  const status = (await page.locator('#status').textContent()) ?? '';
  const step = statusSteps(status).filter(([label]) => label.startsWith(prefix)).pop();
  return step ? step[1] : null;
}
async function boundSeconds(page: Page): Promise<number> {
  const s = await stepSeconds(page, 'bound ');
  if (s === null) throw new Error('no bind step in the status line');
  return s;
}

/** A page of the app at `url` with `name` (served from `obj`) opened in it with a generated cage; how long that took and its peak memory. */
async function openMesh(browser: Browser, url: string, name: string, obj: string) {
  const page = await browser.newPage({ viewport: { width: 1100, height: 750 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.route(`**/bench-mesh/${name}`, (route) => route.fulfill({ body: obj, contentType: 'text/plain' }));
  await page.goto(url + '/?sample=spot');
  await page.waitForFunction(() => 'cageApp' in window);
  await waitIdle(page, 'opening the page');
  const target = page.locator('.lil-controller', { hasText: 'Target faces' }).locator('input');
  await target.fill(String(TARGET_FACES));
  await target.press('Enter');
  // Load → deformable: from handing the file over to the page being ready for a drag.
  const opened = await page.evaluate(async (file) => {
    const bytes = new Uint8Array(await (await fetch('/bench-mesh/' + file)).arrayBuffer());
    const start = performance.now();
    await window.cageApp.loadFile(file, bytes, 'mesh');
    await window.cageApp.ready();
    return { seconds: (performance.now() - start) / 1000, peak: window.cageApp.memory().peak };
  }, name);
  await waitIdle(page, `opening ${name}`);
  return { page, opened };
}

/** Opens `cageObj` again in `page` (the check's report is reused: the bind alone); its bind step, the blocks' time and the page's CPU meanwhile. */
async function rebind(page: Page, cageObj: string) {
  const before = pageCpuSeconds();
  const ok = await page.evaluate((text) => window.cageApp.loadFile('cage.obj', new TextEncoder().encode(text), 'cage'), cageObj);
  if (!ok) throw new Error('opening the cage again failed');
  await page.evaluate(() => window.cageApp.ready());
  const after = pageCpuSeconds(); // before the new scene is drawn (waitIdle)
  await waitIdle(page, 'binding again');
  return {
    seconds: await boundSeconds(page),
    blocks: await page.evaluate((measure) => performance.getEntriesByName(measure).pop()!.duration / 1000, BIND_MEASURE),
    cpu: before && after ? { workers: after.workers - before.workers, main: after.main - before.main } : null,
  };
}

async function main() {
  if (args.get('build') !== 'no') buildPage();
  const wasm = readFileSync(fileURLToPath(new URL('../web/core/generated/cagedeform_core.wasm', import.meta.url)));
  const moduleSource = readFileSync(fileURLToPath(new URL('../web/core/generated/cagedeform_core.mjs', import.meta.url)), 'utf8');
  const core = await loadCoreModule({ wasmBinary: wasm });
  const { url } = await startPreview(port, args.get('url'));
  const browser = await launchChromium();
  const rows: Record<string, unknown>[] = [];
  try {
    for (const size of sizes) {
      const [around, tube] = SIZES[size];
      const obj = torusObj(around, tube);
      const name = `torus${size}.obj`;
      const { page, opened } = await openMesh(browser, url, name, obj);
      const state = (await page.evaluate(() => window.cageApp.state()))!;
      const cageObj = await page.evaluate(() => window.cageApp.exportObj('cage'));
      // The baseline build binds the same mesh to this page's cage (its first bind, with the check, is not counted).
      const baseline = baselineUrl ? (await openMesh(browser, baselineUrl, name, obj)).page : null;
      if (baseline) await rebind(baseline, cageObj);
      const cage = parseObj('cage.obj', cageObj);
      const mesh = parseObj(name, obj);
      const workers = await page.evaluate(() => navigator.hardwareConcurrency);
      const n = state.mesh!.vertexCount, t = state.cage!.triangleCount;
      const pairs = n * t;
      // The kernel is timed before every bind and after the last one, in Node and in a worker
      // of this page (the same wasm and timing loop in both: support/kernel_timing.ts); each
      // bind's ratio is taken against the mean of the kernel figures on either side of it, so
      // load from other processes hits both alike (the median of those ratios is reported).
      const sample = strided(mesh.positions, 8192);
      await startPageKernelWorker(page, moduleSource, wasm);
      // Node and the page worker take turns, one sample of ≥ 250 ms each, three times: both see
      // the same load from other processes.
      const kernel = async () => {
        const node: number[] = [], nodeCpu: number[] = [], inPage: number[] = [], inPageCpu: (number | null)[] = [];
        for (let turn = 0; turn < 3; turn++) {
          const k = nodeKernelTiming(core, sample, cage.positions, cage.triangles, 1);
          node.push(k.wallNsPerPair), nodeCpu.push(k.cpuNsPerPair);
          const before = pageCpuSeconds();
          const p = await pageKernelTiming(page, sample, cage.positions, cage.triangles, 1);
          const after = pageCpuSeconds(); // the page's own workers are idle meanwhile
          inPage.push(p.wallNsPerPair);
          inPageCpu.push(before && after ? ((after.workers - before.workers) * 1e9) / (p.allCalls * p.pairsPerCall) : null);
        }
        const known = inPageCpu.every((x) => x !== null);
        return { wall: median(node), cpu: median(nodeCpu), pageWall: median(inPage), pageCpu: known ? median(inPageCpu as number[]) : null };
      };
      // The first bind of a new cage runs the cage check beside it (one worker busy with it);
      // opening the same cage again reuses the check's report: the bind alone.
      const first = await boundSeconds(page);
      const check = await stepSeconds(page, 'cage checked');
      // 1M binds take seconds each in this software-rendered page: fewer repetitions.
      const count = n > 500_000 ? Math.max(2, Math.ceil(reps / 2)) : reps;
      const seconds: number[] = [], blockSeconds: number[] = [];
      const kernels = [await kernel()];
      const ratios: number[] = [], pageKernelRatios: number[] = [];
      let workerCpu = 0, mainCpu = 0, cpuKnown = true;
      const baseSeconds: number[] = [], baseBlocks: number[] = [], baseRatios: number[] = [];
      let baseWorkerCpu = 0, baseMainCpu = 0;
      for (let r = 0; r < count; r++) {
        // With a baseline the two pages take turns going first.
        const baseFirst = baseline && r % 2 === 1 ? await rebind(baseline, cageObj) : null;
        const bind = await rebind(page, cageObj);
        if (bind.cpu) (workerCpu += bind.cpu.workers), (mainCpu += bind.cpu.main);
        else cpuKnown = false;
        const s = bind.seconds;
        seconds.push(s);
        blockSeconds.push(bind.blocks);
        const base = baseFirst ?? (baseline ? await rebind(baseline, cageObj) : null);
        if (base) {
          baseSeconds.push(base.seconds), baseBlocks.push(base.blocks);
          if (base.cpu) (baseWorkerCpu += base.cpu.workers), (baseMainCpu += base.cpu.main);
          else cpuKnown = false;
        }
        kernels.push(await kernel());
        const around = (kernels[r].wall + kernels[r + 1].wall) / 2;
        const aroundInPage = (kernels[r].pageWall + kernels[r + 1].pageWall) / 2;
        ratios.push((s * 1e9) / pairs / (around / workers));
        pageKernelRatios.push((s * 1e9) / pairs / (aroundInPage / workers));
        if (base) baseRatios.push((base.seconds * 1e9) / pairs / (around / workers));
        console.error(
          `${name}: bind ${r + 1}/${count}: ${s} s (blocks ${blockSeconds[r].toFixed(3)} s), kernel ${kernels[r + 1].wall.toFixed(2)} ns/pair in Node, ` +
            `${kernels[r + 1].pageWall.toFixed(2)} in a page worker; ratio ${ratios[r].toFixed(2)} (${pageKernelRatios[r].toFixed(2)} to the page worker's kernel)` +
            (base ? `; baseline ${base.seconds} s, ratio ${baseRatios[r].toFixed(2)}` : ''),
        );
      }
      await stopPageKernelWorker(page);
      const kernelNs = kernels.map((k) => k.wall);
      const pageKernelNs = kernels.map((k) => k.pageWall);
      const kernelCpuNs = median(kernels.map((k) => k.cpu));
      const pageKernelCpu = kernels.map((k) => k.pageCpu);
      const pageKernelCpuNs = pageKernelCpu.every((x) => x !== null) ? median(pageKernelCpu as number[]) : null;
      await page.close();
      await baseline?.close();
      const pageNs = (median(seconds) * 1e9) / pairs;
      const workerCpuNs = (workerCpu * 1e9) / (count * pairs);
      const row = {
        mesh: name,
        vertices: n,
        cage_vertices: state.cage!.vertexCount,
        cage_triangles: t,
        pairs,
        workers,
        kernel_ns_per_pair_1_worker: round(median(kernelNs)),
        kernel_ns_per_pair_samples: kernelNs.map((k) => round(k)),
        // The same kernel and timing loop in a dedicated worker of the page (Chromium's V8).
        kernel_in_page_worker_ns_per_pair_1_worker: round(median(pageKernelNs)),
        kernel_in_page_worker_ns_per_pair_samples: pageKernelNs.map((k) => round(k)),
        kernel_in_page_worker_over_node: round(median(kernels.map((k) => k.pageWall / k.wall)), 3),
        page_bind_s: seconds.map((x) => round(x, 3)),
        page_bind_s_median: round(median(seconds), 3),
        // From the request to the last block in place (the "cagedeform bind" measure): the
        // status line's bind step also builds the views (first full frame, normals).
        page_blocks_s_median: round(median(blockSeconds), 3),
        page_ns_per_pair: round(pageNs),
        page_over_kernel_per_workers: round(median(ratios), 3),
        page_over_kernel_per_workers_each: ratios.map((x) => round(x, 2)),
        page_over_page_worker_kernel_per_workers: round(median(pageKernelRatios), 3),
        page_over_page_worker_kernel_per_workers_each: pageKernelRatios.map((x) => round(x, 2)),
        first_bind_with_cage_check_s: first,
        first_bind_ns_per_pair: round((first * 1e9) / pairs),
        cage_check_s: check,
        load_to_deformable_s: round(opened.seconds, 2),
        load_peak_memory_mib: opened.peak && {
          total: Math.round(opened.peak.totalBytes / 2 ** 20),
          page_wasm: Math.round(opened.peak.pageWasmBytes / 2 ** 20),
          worker_wasm: opened.peak.workerWasmBytes.map((b) => Math.round(b / 2 ** 20)),
          page_js: opened.peak.jsHeapBytes === null ? null : Math.round(opened.peak.jsHeapBytes / 2 ** 20),
        },
        // CPU time (Linux /proc): what the page's workers spent per pair against the kernel's
        // CPU per pair (in Node, and in the page's kernel worker), and the page main thread's
        // CPU during the binds, per bind.
        kernel_cpu_ns_per_pair: round(kernelCpuNs),
        kernel_in_page_worker_cpu_ns_per_pair: pageKernelCpuNs === null ? null : round(pageKernelCpuNs),
        page_workers_cpu_ns_per_pair: cpuKnown ? round(workerCpuNs) : null,
        page_workers_cpu_over_kernel_cpu: cpuKnown ? round(workerCpuNs / kernelCpuNs, 3) : null,
        page_workers_cpu_over_page_worker_kernel_cpu: cpuKnown && pageKernelCpuNs !== null ? round(workerCpuNs / pageKernelCpuNs, 3) : null,
        page_main_thread_cpu_s_per_bind: cpuKnown ? round(mainCpu / count, 3) : null,
        ...(baseline
          ? {
              baseline: {
                url: baselineUrl,
                page_bind_s: baseSeconds.map((x) => round(x, 3)),
                page_bind_s_median: round(median(baseSeconds), 3),
                page_blocks_s_median: round(median(baseBlocks), 3),
                page_over_kernel_per_workers: round(median(baseRatios), 3),
                page_over_kernel_per_workers_each: baseRatios.map((x) => round(x, 2)),
                page_workers_cpu_ns_per_pair: cpuKnown ? round((baseWorkerCpu * 1e9) / (count * pairs)) : null,
                page_workers_cpu_over_kernel_cpu: cpuKnown ? round((baseWorkerCpu * 1e9) / (count * pairs) / kernelCpuNs, 3) : null,
                page_main_thread_cpu_s_per_bind: cpuKnown ? round(baseMainCpu / count, 3) : null,
              },
              // Paired: each repetition's baseline bind over this page's, median.
              speedup_over_baseline: round(median(baseSeconds.map((b, i) => b / seconds[i])), 3),
            }
          : {}),
      };
      console.error(JSON.stringify(row));
      rows.push(row);
    }
  } finally {
    await browser.close();
  }
  console.log(
    JSON.stringify({
      benchmark: 'page_bind',
      unit: `page bind seconds (median of ${reps}; fewer at 1M) from the status line; ns per point-triangle pair`,
      goal: 'page_over_kernel_per_workers <= 1.3',
      meshes: rows,
    }),
  );
  process.exit(0);
}

void main().catch((error) => {
  console.error(error);
  process.exit(1);
});
