// Scale check of `cagedeform bind` on a 1M-vertex mesh: wall time and peak resident memory of
// the real command (node bin/cagedeform.mjs, its worker threads included), the output size
// (must be 4·N·C bytes), a spot check of rows read back from the file (each sums to 1 and
// reproduces its vertex), and whether the peak memory stays well below twice the matrix,
// i.e. whether the rows really stream to disk. Prints one JSON object.
//
//   npx tsx bench/cli_scale.bench.ts [--vertices 1000000] [--cells 7] [--workers 2] [--cage generated] [--keep DIR]
//   npx tsx bench/cli_scale.bench.ts --vertices 164000 --workers 1,2 --reps 5 [--baseline DIR]
//
// --baseline DIR: another checkout of the project (e.g. an older commit, with its own
// node_modules and wasm build) whose bin/cagedeform.mjs runs after this one's at each worker
// count, on the same files: the output adds its medians and the paired speed-ups over it.
//
// With several worker counts the runs alternate (1, 2, 1, 2, …, `--reps` each) and the output
// adds, per count, the median wall time of the whole command and of its binding phase (the
// command's own `seconds`), and the speed-ups over the first count, all from the same run.
//
// The mesh is a torus grid (closed, 2 triangles per vertex); the cage is a box around it with
// each side cut into cells × cells squares (6·cells² + 2 vertices: 296 for 7), or with
// `--cage generated` the output of `cagedeform cage MESH --faces 600`. `--keep DIR` writes the
// files to DIR and leaves them there (the default is a temporary folder, removed).
import { execFileSync, spawnSync } from 'node:child_process';
import { closeSync, existsSync, mkdirSync, mkdtempSync, openSync, readFileSync, readSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { torusObj } from '../tests/support/torus';
import { median } from './support/median';

const args = new Map<string, string>();
for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
const targetVertices = Number(args.get('vertices') ?? 1_000_000);
const cells = Number(args.get('cells') ?? 7);
const workerCounts = (args.get('workers') ?? '2').split(',').map(Number);
const workers = workerCounts[workerCounts.length - 1];
const reps = Number(args.get('reps') ?? 1);
const generatedCage = args.get('cage') === 'generated';
const baselineRoot = args.get('baseline');
const root = fileURLToPath(new URL('..', import.meta.url));
const cli = join(root, 'bin/cagedeform.mjs');

/** The box [lo, hi] with each side cut into k × k squares, two triangles each, outward. */
function boxCageObj(lo: number[], hi: number[], k: number): string {
  const ids = new Map<string, number>();
  const vertices: string[] = [];
  const vertex = (p: number[]) => {
    const key = p.join(',');
    let id = ids.get(key);
    if (id === undefined) {
      id = ids.size + 1;
      ids.set(key, id);
      vertices.push(`v ${p.map((g, axis) => (lo[axis] + ((hi[axis] - lo[axis]) * g) / k).toFixed(6)).join(' ')}`);
    }
    return id;
  };
  const faces: string[] = [];
  for (let a = 0; a < 3; a++) {
    const b = (a + 1) % 3, c = (a + 2) % 3; // e_b × e_c = e_a: counter-clockwise seen from +a
    for (const side of [0, k]) {
      for (let i = 0; i < k; i++)
        for (let j = 0; j < k; j++) {
          const corner = (di: number, dj: number) => {
            const g = [0, 0, 0];
            g[a] = side;
            g[b] = i + di;
            g[c] = j + dj;
            return vertex(g);
          };
          const q = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
          if (side === 0) q.reverse();
          faces.push(`f ${q[0]} ${q[1]} ${q[2]}`, `f ${q[0]} ${q[2]} ${q[3]}`);
        }
    }
  }
  return vertices.join('\n') + '\n' + faces.join('\n') + '\n';
}

function readObjVertices(text: string): number[] {
  const out: number[] = [];
  for (const line of text.split('\n')) if (line.startsWith('v ')) out.push(...line.slice(2).split(' ').map(Number));
  return out;
}

/** Runs a command, returning wall seconds, CPU seconds (user + system, all threads; NaN without /usr/bin/time), peak RSS (KiB) and stdout. */
function measured(command: string[]): { seconds: number; cpuSeconds: number; maxRssKiB: number; stdout: string } {
  const useTime = existsSync('/usr/bin/time');
  // command[0] is node; the wrapper runs command[1] (a script) with the remaining arguments.
  const argv = useTime ? ['/usr/bin/time', '-v', ...command] : [command[0], '--input-type=module', '-e', rssWrapper, ...command.slice(1)];
  const start = performance.now();
  const run = spawnSync(argv[0], argv.slice(1), { encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 });
  const seconds = (performance.now() - start) / 1000;
  if (run.status !== 0) throw new Error(`${command.join(' ')} failed (${run.status}): ${run.stderr}`);
  const rss = useTime ? /Maximum resident set size \(kbytes\): (\d+)/.exec(run.stderr)?.[1] : /maxRssKiB=(\d+)/.exec(run.stderr)?.[1];
  const cpu = useTime ? ['User', 'System'].map((k) => Number(new RegExp(k + ' time \\(seconds\\): ([\\d.]+)').exec(run.stderr)?.[1])) : [NaN];
  return { seconds, cpuSeconds: cpu.reduce((a, b) => a + b, 0), maxRssKiB: Number(rss), stdout: run.stdout };
}
// Without /usr/bin/time: run the command's node script in-process and report its peak RSS at exit.
// With -e, process.argv is [node, script, ...args], as the script expects it.
const rssWrapper = `
process.on('exit', () => process.stderr.write('maxRssKiB=' + process.resourceUsage().maxRSS + '\\n'));
const { pathToFileURL } = await import('node:url');
await import(pathToFileURL(process.argv[1]).href);`;

const keep = args.get('keep');
if (keep) mkdirSync(keep, { recursive: true });
const dir = keep ?? mkdtempSync(join(tmpdir(), 'cli-scale-'));
try {
  const tube = 1000;
  const around = Math.max(3, Math.round(targetVertices / tube));
  const meshPath = join(dir, 'torus.obj');
  let start = performance.now();
  const meshText = torusObj(around, tube);
  writeFileSync(meshPath, meshText);
  const generateSeconds = (performance.now() - start) / 1000;
  const meshVertices = readObjVertices(meshText);
  const N = meshVertices.length / 3;

  const cagePath = join(dir, 'cage.obj');
  let cageSeconds: number | null = null;
  if (generatedCage) {
    start = performance.now();
    execFileSync(process.execPath, [cli, 'cage', meshPath, '--faces', '600', '--out', cagePath], { stdio: ['ignore', 'ignore', 'inherit'] });
    cageSeconds = (performance.now() - start) / 1000;
  } else {
    writeFileSync(cagePath, boxCageObj([-1.45, -1.45, -0.45], [1.45, 1.45, 0.45], cells));
  }
  const cage = readObjVertices(readFileSync(cagePath, 'utf8'));
  const C = cage.length / 3;

  const outPath = join(dir, 'w.f32');
  type Runs = Map<number, { wall: number[]; bind: number[]; cpu: number[] }>;
  const newRuns = (): Runs => new Map(workerCounts.map((w) => [w, { wall: [], bind: [], cpu: [] }]));
  const runs = newRuns(), baseRuns = newRuns();
  let bind!: ReturnType<typeof measured>;
  let summary!: { seconds: number; nsPerPair: number; cageTriangles: number };
  const runOnce = (command: string, w: number, into: Runs) => {
    rmSync(outPath, { force: true }); // every run writes a new file, as a user's first run does
    const run = measured([process.execPath, command, 'bind', meshPath, cagePath, '--out', outPath, '--workers', String(w)]);
    const result = JSON.parse(run.stdout.trim().split('\n').pop()!);
    into.get(w)!.wall.push(run.seconds);
    into.get(w)!.bind.push(result.seconds);
    into.get(w)!.cpu.push(run.cpuSeconds);
    return { run, result };
  };
  for (let rep = 0; rep < reps; rep++) {
    for (const w of workerCounts) {
      if (baselineRoot) runOnce(join(baselineRoot, 'bin/cagedeform.mjs'), w, baseRuns);
      ({ run: bind, result: summary } = runOnce(cli, w, runs)); // this build's last run is the one checked below
    }
  }
  const summarize = (all: Runs) =>
    workerCounts.map((w) => {
      const r = all.get(w)!;
      return { workers: w, wallSeconds: round(median(r.wall), 3), bindSeconds: round(median(r.bind), 3), otherSeconds: round(median(r.wall) - median(r.bind), 3), cpuSeconds: round(median(r.cpu), 3), nsPerPair: round((median(r.bind) * 1e9) / (N * summary.cageTriangles), 2), runsWall: r.wall.map((x) => round(x, 2)), runsBind: r.bind.map((x) => round(x, 2)), runsCpu: r.cpu.map((x) => round(x, 2)) };
    });
  const byWorkers = summarize(runs);
  const baseline = baselineRoot ? summarize(baseRuns) : null;
  const first = byWorkers[0];
  const matrixBytes = 4 * N * C;
  const fileBytes = statSync(outPath).size;

  // Spot check: rows spread over the file sum to 1 and reproduce their vertex.
  const fd = openSync(outPath, 'r');
  const row = new Float32Array(C);
  let worstSum = 0, worstPosition = 0;
  const checked = 2000;
  for (let s = 0; s < checked; s++) {
    const p = Math.floor(((s + 0.5) / checked) * N);
    readSync(fd, new Uint8Array(row.buffer), 0, 4 * C, 4 * p * C);
    let sum = 0;
    const x = [0, 0, 0];
    for (let c = 0; c < C; c++) {
      sum += row[c];
      for (let k = 0; k < 3; k++) x[k] += row[c] * cage[3 * c + k];
    }
    worstSum = Math.max(worstSum, Math.abs(sum - 1));
    for (let k = 0; k < 3; k++) worstPosition = Math.max(worstPosition, Math.abs(x[k] - meshVertices[3 * p + k]));
  }
  closeSync(fd);

  const peakBytes = bind.maxRssKiB * 1024;
  console.log(
    JSON.stringify({
      vertices: N,
      triangles: 2 * N,
      cageVertices: C,
      cageTriangles: summary.cageTriangles,
      cage: generatedCage ? 'generated (--faces 600)' : `subdivided box (${cells}×${cells} per side)`,
      cageSeconds: cageSeconds === null ? undefined : round(cageSeconds, 2),
      meshFileMiB: round(meshText.length / 2 ** 20, 1),
      meshGenerateSeconds: round(generateSeconds, 2),
      workers,
      wallSeconds: round(bind.seconds, 2),
      bindSeconds: summary.seconds,
      nsPerPair: summary.nsPerPair,
      peakRssMiB: round(peakBytes / 2 ** 20, 1),
      matrixMiB: round(matrixBytes / 2 ** 20, 1),
      peakOverMatrix: round(peakBytes / matrixBytes, 3),
      // Streaming to disk: the peak stays below the matrix itself, let alone twice it.
      peakBelowMatrix: peakBytes < matrixBytes,
      peakBelowTwiceMatrix: peakBytes < 2 * matrixBytes,
      outputBytesOk: fileBytes === matrixBytes,
      rowsChecked: checked,
      worstRowSumError: worstSum,
      worstReproductionError: worstPosition,
      rssSource: existsSync('/usr/bin/time') ? '/usr/bin/time -v' : 'process.resourceUsage',
      ...(workerCounts.length > 1 || reps > 1
        ? {
            reps,
            byWorkers,
            bindSpeedup: byWorkers.map((b) => round(first.bindSeconds / b.bindSeconds, 3)),
            wallSpeedup: byWorkers.map((b) => round(first.wallSeconds / b.wallSeconds, 3)),
          }
        : {}),
      ...(baseline
        ? {
            baseline: { root: baselineRoot, byWorkers: baseline, bindSpeedup: baseline.map((b) => round(baseline[0].bindSeconds / b.bindSeconds, 3)), wallSpeedup: baseline.map((b) => round(baseline[0].wallSeconds / b.wallSeconds, 3)) },
            // Per worker count: the baseline's medians over this build's.
            overBaseline: byWorkers.map((b, i) => ({ workers: b.workers, wall: round(baseline[i].wallSeconds / b.wallSeconds, 3), bind: round(baseline[i].bindSeconds / b.bindSeconds, 3), cpu: round(baseline[i].cpuSeconds / b.cpuSeconds, 3) })),
          }
        : {}),
    }),
  );
  if (fileBytes !== matrixBytes) process.exitCode = 1;
} finally {
  if (!keep) rmSync(dir, { recursive: true, force: true });
}


function round(x: number, digits: number): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
