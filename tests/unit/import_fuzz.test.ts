// The import fuzzer (tests/unit/support/mutate.ts) over every seed file (fuzz_seeds.ts): each
// damaged copy is either refused with a MeshFormatError naming the file, or read into a valid
// mesh (finite coordinates, at least one triangle, every index in range). Anything else (another
// exception, a hang, a mesh with NaN or a bad index) fails the test with the case to reproduce:
// the seed file, the mutation's seed and what it did. Fixed seeds and counts: the same cases
// every run. The counts are printed (files × mutations, refused / opened / other).
import { describe, expect, it } from 'vitest';
import { MeshFormatError, type ParsedMesh } from '../../web/core/mesh_types';
import { readMeshFile } from '../../web/core/parse_mesh';
import { mutate, seedKind } from './support/mutate';
import { fuzzSeeds, type Seed } from './support/fuzz_seeds';

/** Damaged copies per seed file; seeds 1..MUTATIONS (a text file over 100 kB gets 3: each read is long). */
const MUTATIONS = 40;
const LARGE_FILE_MUTATIONS = 3;
const LARGE = 100_000;

/** Why a read mesh is not valid, or null. */
export function meshProblem(mesh: ParsedMesh): string | null {
  const v = mesh.positions.length / 3;
  if (!Number.isInteger(v) || v === 0) return `${mesh.positions.length} coordinates`;
  if (mesh.triangles.length === 0 || mesh.triangles.length % 3 !== 0) return `${mesh.triangles.length} triangle indices`;
  for (const x of mesh.positions) if (!Number.isFinite(x)) return 'a coordinate is not finite';
  for (const i of mesh.triangles) if (!Number.isInteger(i) || i < 0 || i >= v) return `index ${i} out of range (${v} vertices)`;
  return null;
}

type Outcome = 'refused' | 'opened';

async function outcome(name: string, bytes: Uint8Array): Promise<Outcome> {
  let mesh: ParsedMesh;
  try {
    mesh = await readMeshFile(name, bytes);
  } catch (error) {
    if (error instanceof MeshFormatError && error.message.startsWith(name)) return 'refused';
    throw error;
  }
  const problem = meshProblem(mesh);
  if (problem) throw new Error('read into an invalid mesh: ' + problem);
  return 'opened';
}

const seeds: Seed[] = await fuzzSeeds();
const totals = { files: seeds.length, mutations: 0, refused: 0, opened: 0, other: 0 };

describe('import fuzzer: damaged files are refused with a message or read as valid meshes', () => {
  for (const seed of seeds) {
    const count = seed.bytes.length > LARGE && seedKind(seed.name) === 'text' ? LARGE_FILE_MUTATIONS : MUTATIONS;
    it(`${seed.name} (${seed.bytes.length} bytes) × ${count}`, async () => {
      const failures: string[] = [];
      for (let k = 1; k <= count; k++) {
        const { bytes, what } = mutate(seed.bytes, seedKind(seed.name), k);
        totals.mutations++;
        try {
          totals[await outcome(seed.name, bytes)]++;
        } catch (error) {
          totals.other++;
          failures.push(`seed ${k} (${what}): ${error instanceof Error ? error.stack?.split('\n').slice(0, 3).join(' | ') : String(error)}`);
        }
      }
      expect(failures).toEqual([]);
    }, 120_000);
  }

  it('reports the counts, with nothing but refusals and valid meshes', () => {
    console.log(`import fuzzer: ${totals.files} files, ${totals.mutations} mutations: ${totals.refused} refused, ${totals.opened} opened, ${totals.other} other`);
    expect(totals.other).toBe(0);
    expect(totals.refused + totals.opened).toBe(totals.mutations);
    // Both outcomes occur: the mutations reach past the first check and not every one is fatal.
    expect(totals.refused).toBeGreaterThan(totals.mutations / 10);
    expect(totals.opened).toBeGreaterThan(totals.mutations / 10);
  });
});
