// The import fuzzer in the page, on a sample of its cases (tests/unit/import_fuzz.test.ts runs
// them all on the readers): each damaged file is dropped on the page as a user would drop it.
// It is refused with a message, the mesh shown before staying as it was, or it opens as a
// mesh; nothing throws past the reader (no uncaught page error). The counts are printed.
import { expect, test } from '@playwright/test';
import { appState, openApp, positions } from './support/page';
import { dropAs } from './support/files';
import { mutate, seedKind } from '../unit/support/mutate';
import { fuzzSeeds } from '../unit/support/fuzz_seeds';

const SAMPLE = ['spot_cage200.obj', 'spot_cage200_binary.ply', 'spot_cage200.off', 'spot_cage200.glb', 'spot_cage200.gltf', 'tetrahedron.glb'];
const MUTATIONS = 3; // seeds 1..3 of each: the unit test's first cases of these files

test('damaged files dropped on the page: each is refused with a message (the mesh shown stays) or opens', async ({ page }) => {
  test.setTimeout(600_000);
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await openApp(page);
  const seeds = (await fuzzSeeds()).filter((s) => SAMPLE.includes(s.name));
  expect(seeds.map((s) => s.name).sort()).toEqual([...SAMPLE].sort());
  const counts = { refused: 0, opened: 0, other: 0 };
  const others: string[] = [];
  for (const seed of seeds) {
    for (let k = 1; k <= MUTATIONS; k++) {
      const { bytes, what } = mutate(seed.bytes, seedKind(seed.name), k);
      const name = `fuzz${k}_${seed.name}`;
      const before = await appState(page);
      const shown = await positions(page, 'mesh');
      await dropAs(page, name, bytes, 'mesh');
      await expect.poll(async () => {
        const now = await appState(page);
        return now.actions > before.actions && !now.busy;
      }, { timeout: 60_000 }).toBe(true);
      const after = await appState(page);
      if (after.mesh?.name === name && after.error === null) counts.opened++;
      else if (after.error && after.mesh?.name === before.mesh?.name && (await positions(page, 'mesh')).every((x, i) => x === shown[i])) {
        counts.refused++;
        await expect(page.locator('#message')).toBeVisible();
      } else {
        counts.other++;
        others.push(`${name} (${what}): mesh ${after.mesh?.name}, error ${after.error}`);
      }
    }
  }
  console.log(`import fuzzer in the page: ${seeds.length} files × ${MUTATIONS} mutations: ${counts.refused} refused, ${counts.opened} opened, ${counts.other} other`);
  expect(others).toEqual([]);
  expect(errors).toEqual([]);
});
