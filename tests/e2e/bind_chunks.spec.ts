import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { openApp } from './support/page';
import { parseMeshFile } from '../../web/core/parse_mesh';
import { computeWeights } from '../../web/core/mvc';
import { loadCoreModule } from '../../web/core/wasm_module';
import { bindChunkPoints } from '../../web/core/bind';

// The page binds in chunks spread over its workers and stores them in the order they finish;
// the weights it ends up with must be the kernel's for the whole mesh in one call, bit for bit
// (here: the man sample, 17,495 vertices, 16 chunks over 2 workers, against its 162-vertex cage,
// the kernel run in Node on the same wasm build).
test('the weights bound in the page in many chunks equal the kernel run on the whole mesh, bit for bit', async ({ page }) => {
  await openApp(page, '?sample=man');
  const sample = (name: string) => readFileSync(fileURLToPath(new URL('../../public/samples/' + name, import.meta.url)));
  const mesh = parseMeshFile('man.obj', new Uint8Array(sample('man.obj')));
  const cage = parseMeshFile('man_cage320.obj', new Uint8Array(sample('man_cage320.obj')));
  const n = mesh.positions.length / 3;
  const workers = await page.evaluate(() => navigator.hardwareConcurrency);
  expect(Math.ceil(n / bindChunkPoints(n, Math.min(8, workers)))).toBeGreaterThanOrEqual(8);

  const bound = await page.evaluate(() => {
    const v = window.cageApp.coordinateValues()!;
    const bytes = new Uint8Array(v.values.buffer, v.values.byteOffset, v.values.byteLength);
    let binary = '';
    for (let i = 0; i < bytes.length; i += 8192) binary += String.fromCharCode(...bytes.subarray(i, i + 8192));
    return { kind: v.kind, rows: v.rows, base64: btoa(binary) };
  });
  expect(bound.kind).toBe('mvc');
  expect(bound.rows).toBe(cage.positions.length / 3);
  const core = await loadCoreModule({ wasmBinary: readFileSync(fileURLToPath(new URL('../../web/core/generated/cagedeform_core.wasm', import.meta.url))) });
  const expected = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
  const bytes = Buffer.from(bound.base64, 'base64');
  const got = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
  expect(got.length).toBe(expected.length);
  let differing = 0;
  for (let i = 0; i < got.length; i++) if (Object.is(got[i], expected[i]) === false) differing++;
  expect(differing).toBe(0);
});
