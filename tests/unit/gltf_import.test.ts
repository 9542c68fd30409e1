// The glTF reader: what it reads (merged primitives, node transforms, UVs) and what it refuses.
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { Document, WebIO } from '@gltf-transform/core';
import { MeshFormatError } from '../../web/core/mesh_types';
import { readMeshFile } from '../../web/core/parse_mesh';
import { malformedGltfCases, malformedGltfDir, validTetraGlb } from './support/malformed_gltf_corpus';

async function refusal(name: string, bytes: Uint8Array): Promise<MeshFormatError> {
  try {
    await readMeshFile(name, bytes);
  } catch (e) {
    if (e instanceof MeshFormatError) return e;
    throw e;
  }
  throw new Error(`${name} was read without complaint`);
}

describe('glTF reader', () => {
  it('merges every primitive of the default scene with node transforms applied, keeping UVs and orientation', async () => {
    const doc = new Document();
    const buffer = doc.createBuffer();
    const tri = (uv: number[]) => doc.createPrimitive()
      .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0])).setBuffer(buffer))
      .setAttribute('TEXCOORD_0', doc.createAccessor().setType('VEC2').setArray(new Float32Array(uv)).setBuffer(buffer));
    const a = doc.createNode('a').setMesh(doc.createMesh().addPrimitive(tri([0, 0, 1, 0, 0, 1])).addPrimitive(tri([0, 1, 1, 1, 0, 0])));
    const child = doc.createNode('mirrored').setTranslation([0, 0, 5]).setScale([-1, 1, 1])
      .setMesh(doc.createMesh().addPrimitive(tri([0.5, 0.5, 0.5, 0.5, 0.5, 0.5])));
    const parent = doc.createNode('parent').setTranslation([10, 0, 0]).addChild(child);
    const other = doc.createNode('other scene').setMesh(doc.createMesh().addPrimitive(tri([0, 0, 0, 0, 0, 0])));
    const scene = doc.createScene().addChild(a).addChild(parent);
    doc.createScene().addChild(other);
    doc.getRoot().setDefaultScene(scene);
    const bytes = await new WebIO().writeBinary(doc);

    const mesh = await readMeshFile('scene.glb', bytes);
    expect(mesh.positions.length / 3).toBe(9); // the other scene's node is not in the default scene
    expect(Array.from(mesh.positions.subarray(18))).toEqual([10, 0, 5, 9, 0, 5, 10, 1, 5]);
    // The mirrored copy's triangle is flipped back: its normal still points along +z.
    const t = mesh.triangles.subarray(6, 9);
    const p = (i: number) => Array.from(mesh.positions.subarray(3 * i, 3 * i + 3));
    const [A, B, C] = [p(t[0]), p(t[1]), p(t[2])];
    const nz = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
    expect(nz).toBeGreaterThan(0);
    expect(Array.from(mesh.triangles.subarray(0, 6))).toEqual([0, 1, 2, 3, 4, 5]);
    // UVs come back per corner with v flipped to the OBJ convention.
    const o = mesh.obj!;
    expect(o.texcoords[2 * o.cornerTexcoord[1]]).toBe(1);
    expect(o.texcoords[2 * o.cornerTexcoord[1] + 1]).toBe(1);
    expect(mesh.project).toBeUndefined();
  });

  it('reads the tetrahedron every malformed file is made from', async () => {
    const cases = malformedGltfCases();
    expect(cases.length).toBeGreaterThanOrEqual(20);
    const mesh = await readMeshFile('tetra.glb', validTetraGlb());
    expect(mesh.positions.length).toBe(12);
    expect(mesh.triangles.length).toBe(12);
  });
});

describe('malformed glTF corpus (tests/fixtures/malformed_gltf/, see EXPECTED.json)', () => {
  const expected: Record<string, { about: string; message: string }> = JSON.parse(readFileSync(malformedGltfDir + 'EXPECTED.json', 'utf8'));
  const files = readdirSync(malformedGltfDir).filter((f) => f !== 'EXPECTED.json').sort();

  it('matches its generator', () => {
    expect(files).toEqual(Object.keys(expected).sort());
    for (const c of malformedGltfCases()) {
      expect(new Uint8Array(readFileSync(malformedGltfDir + c.file)), c.file).toEqual(c.bytes);
      expect(expected[c.file].message).toBe(c.message);
    }
  });

  for (const file of files) {
    it(`${file} (${expected[file]?.about}): "${expected[file]?.message}"`, async () => {
      const e = await refusal(file, new Uint8Array(readFileSync(malformedGltfDir + file)));
      expect(e.message.startsWith(file + ': ')).toBe(true);
      expect(e.reason).toContain(expected[file].message);
    });
  }
});

const khronos = fileURLToPath(new URL('../../../shared/data/gltf-validator/', import.meta.url));

describe.skipIf(!existsSync(khronos))('the Khronos validator\'s own test files (../shared/data/gltf-validator)', () => {
  const files: string[] = [];
  for (const dir of ['glb', 'buffer', 'buffer_view', 'mesh', 'mesh_data']) {
    for (const f of readdirSync(join(khronos, dir))) if (/\.(glb|gltf)$/.test(f)) files.push(join(dir, f));
  }

  it('each is read or refused with a message, never anything else; broken containers are refused', async () => {
    let read = 0, refused = 0;
    for (const file of files) {
      const bytes = new Uint8Array(readFileSync(join(khronos, file)));
      const report = JSON.parse(readFileSync(join(khronos, file + '.report.json'), 'utf8'));
      const codes: string[] = report.issues.messages.filter((m: { severity: number }) => m.severity === 0).map((m: { code: string }) => m.code);
      try {
        const mesh = await readMeshFile(file.split('/').pop()!, bytes);
        read++;
        expect(mesh.triangles.length, file).toBeGreaterThan(0);
        // Damage to the container or the byte ranges is never read through.
        expect(codes.filter((c) => /^GLB_(?!EXTRA_DATA|CHUNK_LENGTH_UNALIGNED)|ACCESSOR_TOO_LONG|BUFFER_VIEW_TOO_LONG|INDEX_OUT/.test(c)), file).toEqual([]);
      } catch (e) {
        if (process.env.SHOW_REFUSALS) console.log(file, '→', (e as Error).message);
        expect(e, file).toBeInstanceOf(MeshFormatError);
        expect((e as MeshFormatError).reason.length, file).toBeGreaterThan(10);
        refused++;
      }
    }
    console.log(`Khronos validator samples: ${read} read, ${refused} refused with a message`);
    expect(refused).toBeGreaterThan(20);
  });
});
