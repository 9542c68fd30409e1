// The MVC (or, --kernel green, the Green) kernel alone in Node and in workers of headless Chromium started with other V8 flags
// (--js-flags), turn about, in CPU time: to trace a gap between the engines to a compiler
// setting, or to see how a change to the kernel's code shape fares in each engine (--wasm2:
// another build's .wasm, run beside this one's in every engine; it must match this build's
// cagedeform_core.mjs, i.e. the same C ABI). This is how Chromium 156
// was found to spend 1.2× Node 20's time on the kernel for its v128.const handling
// (wasm/src/mvc/mean_value_coordinates.cpp says what and why).
//
//   npx tsx bench/kernel_engines.bench.ts [--flags "|--no-foo|--bar"] [--wasm2 OTHER.wasm] [--reps 7]
//        [--kernel mvc|green] [--mesh torus | --mesh FIXTURE --cage FIXTURE] [--points 8192]
//
// Each flag set in --flags ("|"-separated, "" the defaults) is one chromium; "app:FLAGS" opens the
// built page at --app URL (a `vite preview`) first and times the kernel in a worker beside its
// own. The mesh defaults to the 43k torus of page_bind.bench.ts with a generated 400-face cage.
// Prints a line per engine and build on stderr, then one JSON object: CPU ns per pair (median)
// and, for each chromium, the median of its ratios to Node's same build in the same round.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type Page } from 'playwright';
import { loadCoreModule, type CoreModule } from '../web/core/wasm_module';
import { parseObj } from '../web/core/obj_parser';
import { generateCage } from '../web/core/cage';
import { torusObj } from '../tests/support/torus';
import { nodeKernelTiming, pageKernelTiming, startPageKernelWorker, strided, type TimedKernel } from './support/kernel_timing';
import { pageCpuSeconds } from './support/page_cpu';
import { median } from './support/median';

const args = new Map<string, string>();
for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
const reps = Number(args.get('reps') ?? 7);
const flagSets = (args.get('flags') ?? '').split('|');
const appUrl = args.get('app');
const meshName = args.get('mesh') ?? 'torus';
const kernel = (args.get('kernel') ?? 'mvc') as TimedKernel;
if (kernel !== 'mvc' && kernel !== 'green') throw new Error('--kernel mvc|green');
const generated = (file: string) => fileURLToPath(new URL(`../web/core/generated/${file}`, import.meta.url));
const builds = [generated('cagedeform_core.wasm'), ...(args.get('wasm2') ? [args.get('wasm2')!] : [])];
const moduleSource = readFileSync(generated('cagedeform_core.mjs'), 'utf8');
const fixture = (name: string) => readFileSync(fileURLToPath(new URL(`../tests/fixtures/${name}.obj`, import.meta.url)), 'utf8');

/** A chromium with `spec`'s flags and a kernel worker loaded with `wasm`, in a blank page of its own origin or in the app. */
async function engine(spec: string, wasm: Uint8Array): Promise<{ browser: Browser; page: Page }> {
  const app = spec.startsWith('app:');
  const flags = app ? spec.slice(4) : spec;
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', ...(flags ? [`--js-flags=${flags}`] : [])],
  });
  const page = await browser.newPage();
  if (app) {
    if (!appUrl) throw new Error('app: needs --app URL');
    await page.goto(appUrl + '/?sample=spot');
    await page.waitForFunction(() => 'cageApp' in window);
    await page.evaluate(() => (window as unknown as { cageApp: { ready(): Promise<void> } }).cageApp.ready());
  } else {
    const headers = { 'Cross-Origin-Embedder-Policy': 'require-corp', 'Cross-Origin-Opener-Policy': 'same-origin' };
    await page.route('http://kernel.test/', (route) => route.fulfill({ body: '<!doctype html><title>kernel</title>', contentType: 'text/html', headers }));
    await page.goto('http://kernel.test/');
  }
  await startPageKernelWorker(page, moduleSource, wasm);
  return { browser, page };
}

async function main() {
  const wasms = builds.map((b) => new Uint8Array(readFileSync(b)));
  const cores: CoreModule[] = [];
  for (const w of wasms) cores.push(await loadCoreModule({ wasmBinary: w }));
  const mesh = parseObj('mesh.obj', meshName === 'torus' ? torusObj(208, 208) : fixture(meshName));
  const cage =
    meshName === 'torus'
      ? generateCage(cores[0], mesh.positions, mesh.triangles, { kind: 'faces', value: 400 })
      : parseObj('cage.obj', fixture(args.get('cage') ?? `${meshName}_cage200`));
  const sample = strided(mesh.positions, Number(args.get('points') ?? 8192));
  const engines: { flags: string; build: number; page: Page; browser: Browser }[] = [];
  for (const flags of flagSets) for (let b = 0; b < wasms.length; b++) engines.push({ flags, build: b, ...(await engine(flags, wasms[b])) });
  const node: number[][] = wasms.map(() => []);
  const inPage: number[][] = engines.map(() => []);
  try {
    for (let r = 0; r < reps; r++) {
      for (let b = 0; b < wasms.length; b++) node[b].push(nodeKernelTiming(cores[b], sample, cage.positions, cage.triangles, 1, kernel).cpuNsPerPair);
      for (let e = 0; e < engines.length; e++) {
        // Only this engine's kernel worker runs meanwhile: the renderers' worker CPU is its.
        const before = pageCpuSeconds();
        const t = await pageKernelTiming(engines[e].page, sample, cage.positions, cage.triangles, 1, kernel);
        const after = pageCpuSeconds();
        if (!before || !after) throw new Error('thread CPU times need Linux /proc');
        inPage[e].push(((after.workers - before.workers) * 1e9) / (t.allCalls * t.pairsPerCall));
      }
    }
  } finally {
    for (const e of engines) await e.browser.close();
  }
  const round = (x: number, digits = 2) => Math.round(x * 10 ** digits) / 10 ** digits;
  const rows = [
    ...wasms.map((_, b) => ({ engine: 'node', build: builds[b], cpuNsPerPair: round(median(node[b])), samples: node[b].map((x) => round(x)) })),
    ...engines.map((e, i) => ({
      engine: `chromium ${e.flags || '(default flags)'}`,
      build: builds[e.build],
      cpuNsPerPair: round(median(inPage[i])),
      overNode: round(median(inPage[i].map((x, r) => x / node[e.build][r])), 3),
      samples: inPage[i].map((x) => round(x)),
    })),
  ];
  for (const row of rows) console.error(JSON.stringify(row));
  console.log(JSON.stringify({ benchmark: 'kernel_engines', kernel, unit: 'CPU ns per point-triangle pair, median of the rounds; overNode: median ratio to Node (same build, same round)', mesh: meshName, points: sample.length / 3, cageTriangles: cage.triangles.length / 3, reps, rows }));
}

await main();
