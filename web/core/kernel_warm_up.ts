// V8 compiles wasm with its baseline compiler first and swaps in optimized code for a function
// only once it has run a while, and only for the next call: a call already running stays in
// the slower code. A bind chunk is one long kernel call, so a fresh worker's first chunk (up to
// MAX_BIND_CHUNK_POINTS, 8,192 points: bind.ts) would run entirely in baseline code, about 2.4× slower (Node 20, 2,704 points
// × 200 cage faces: 22 ms for the first two calls, 9 ms after). Running the kernel on a tiny
// problem for a few milliseconds before the first real call gets the optimized code in place
// (the same first call then took 6.5 ms).
import type { CoreModule } from './wasm_module';
import type { CoordinateKind } from './coordinate_kind';
import { computeWeights } from './mvc';
import { computeGreenCoordinates } from './green';

/** How long each kernel is run on the small problem (about 4 calls after the first). */
const WARM_UP_MS = 10;

const warmed = new WeakMap<CoreModule, Set<CoordinateKind>>();

/** An octahedron cage around the origin and 256 points inside it. */
const OCTAHEDRON = new Float64Array([1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1]);
const OCTAHEDRON_FACES = new Int32Array([0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5]);
const POINTS = new Float64Array(3 * 256).map((_, i) => 0.3 * Math.sin(12.9898 * (i + 1)));

/** Runs `kind`'s kernel on a small problem once per module, so later calls start optimized. */
export function warmUpKernel(core: CoreModule, kind: CoordinateKind): void {
  let kinds = warmed.get(core);
  if (!kinds) warmed.set(core, (kinds = new Set()));
  if (kinds.has(kind)) return;
  kinds.add(kind);
  const kernel = kind === 'green' ? computeGreenCoordinates : computeWeights;
  const start = performance.now();
  for (let calls = 0; calls < 2 || performance.now() - start < WARM_UP_MS; calls++) kernel(core, POINTS, OCTAHEDRON, OCTAHEDRON_FACES);
}
