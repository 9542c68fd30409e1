// The malformed glTF corpus of tests/fixtures/malformed_gltf/: files the glTF reader must refuse,
// each with the message fragment it must give. They are small variations of one valid GLB (a
// tetrahedron), assembled byte by byte here so that each carries exactly one fault. The
// committed files and EXPECTED.json are this module's output; regenerate them with
//   npx tsx tests/unit/support/malformed_gltf_corpus.ts
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export interface MalformedGltfCase {
  file: string;
  about: string;
  message: string;
  bytes: Uint8Array;
}

type Json = Record<string, unknown>;

const tetraPositions = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
const tetraIndices = [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3];

function tetraBin(): Uint8Array {
  const bin = new Uint8Array(48 + 24);
  new Float32Array(bin.buffer, 0, 12).set(tetraPositions);
  new Uint16Array(bin.buffer, 48, 12).set(tetraIndices);
  return bin;
}

/** The valid tetrahedron's JSON; `edit` changes one thing. */
function tetraJson(edit: (j: Json) => void = () => undefined): Json {
  const json: Json = {
    asset: { version: '2.0' },
    buffers: [{ byteLength: 72 }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: 48 }, { buffer: 0, byteOffset: 48, byteLength: 24 }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: 4, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 1] },
      { bufferView: 1, componentType: 5123, count: 12, type: 'SCALAR' },
    ],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
    nodes: [{ mesh: 0 }],
    scenes: [{ nodes: [0] }],
    scene: 0,
  };
  edit(json);
  return json;
}

const pad = (b: Uint8Array, fill: number): Uint8Array => {
  const out = new Uint8Array(Math.ceil(b.length / 4) * 4).fill(fill);
  out.set(b);
  return out;
};

/** GLB bytes: header, JSON chunk, BIN chunk (each padded to 4 bytes as the format asks). */
export function glb(json: Json | Uint8Array, bin: Uint8Array | null = tetraBin(), header: { magic?: number; version?: number } = {}): Uint8Array {
  const jsonBytes = pad(json instanceof Uint8Array ? json : new TextEncoder().encode(JSON.stringify(json)), 0x20);
  const binBytes = bin ? pad(bin, 0) : null;
  const total = 12 + 8 + jsonBytes.length + (binBytes ? 8 + binBytes.length : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, header.magic ?? 0x46546c67, true);
  view.setUint32(4, header.version ?? 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonBytes.length, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(jsonBytes, 20);
  if (binBytes) {
    const o = 20 + jsonBytes.length;
    view.setUint32(o, binBytes.length, true);
    view.setUint32(o + 4, 0x004e4942, true);
    out.set(binBytes, o + 8);
  }
  return out;
}

/** A .gltf with the tetrahedron's buffer as a base64 data: URI. */
function gltfText(edit: (j: Json) => void): Uint8Array {
  const json = tetraJson((j) => {
    (j.buffers as Json[])[0].uri = 'data:application/octet-stream;base64,' + Buffer.from(tetraBin()).toString('base64');
    edit(j);
  });
  return new TextEncoder().encode(JSON.stringify(json, null, 1));
}

const primitive = (j: Json): Json => ((j.meshes as Json[])[0].primitives as Json[])[0];

/** The valid tetrahedron every case is a variation of. */
export function validTetraGlb(): Uint8Array {
  return glb(tetraJson());
}

export function malformedGltfCases(): MalformedGltfCase[] {
  const valid = glb(tetraJson());
  const cases: MalformedGltfCase[] = [
    { file: 'wrong_magic.glb', about: "first four bytes are not 'glTF'", message: "not a GLB file (it does not start with 'glTF')", bytes: glb(tetraJson(), tetraBin(), { magic: 0x46546c66 }) },
    { file: 'header_cut.glb', about: 'only 8 bytes of the 12-byte header', message: 'the GLB header is cut off (8 of 12 bytes)', bytes: valid.slice(0, 8) },
    { file: 'version_1.glb', about: 'GLB container version 1', message: 'GLB version 1 is not supported', bytes: glb(tetraJson(), tetraBin(), { version: 1 }) },
    { file: 'truncated.glb', about: 'cut in the middle of the BIN chunk', message: `the file is truncated: its header says ${valid.length} bytes, it has ${valid.length - 30}`, bytes: valid.slice(0, valid.length - 30) },
    {
      file: 'chunk_past_end.glb', about: "the BIN chunk's length runs past the file's length", message: 'chunk 2 (1000 bytes) runs past the end of the file',
      bytes: (() => { const b = valid.slice(); const v = new DataView(b.buffer); v.setUint32(20 + v.getUint32(12, true), 1000, true); return b; })(),
    },
    { file: 'json_garbage.glb', about: 'the JSON chunk is not JSON', message: 'the glTF JSON cannot be read', bytes: glb(new TextEncoder().encode('{"asset": {"version": "2.0"}, meshes: ['), tetraBin()) },
    { file: 'gltf_1.glb', about: 'asset.version 1.0', message: 'glTF version 1.0 is not supported', bytes: glb(tetraJson((j) => (j.asset = { version: '1.0' }))) },
    {
      file: 'accessor_out_of_range.glb', about: 'POSITION accessor of 40 vertices in a 48-byte view', message: 'accessor 0 (primitive 0 of mesh 0 POSITION, 40 elements) reads past the end of buffer view 0',
      bytes: glb(tetraJson((j) => ((j.accessors as Json[])[0].count = 40))),
    },
    {
      file: 'view_out_of_range.glb', about: 'buffer view beyond its buffer', message: 'buffer view 1 (bytes 48..96) runs past the end of buffer 0 (72 bytes)',
      bytes: glb(tetraJson((j) => ((j.bufferViews as Json[])[1].byteLength = 48))),
    },
    {
      file: 'index_out_of_range.glb', about: 'a triangle names vertex 9 of 4', message: 'triangle 0 of primitive 0 names vertex 9, but the primitive has 4 vertices',
      bytes: (() => { const bin = tetraBin(); new Uint16Array(bin.buffer, 48, 12)[1] = 9; return glb(tetraJson(), bin); })(),
    },
    { file: 'lines.glb', about: 'a primitive of mode LINES', message: 'primitive 0 of mesh 0 holds lines; the app reads triangle lists only', bytes: glb(tetraJson((j) => (primitive(j).mode = 1))) },
    { file: 'points.glb', about: 'a primitive of mode POINTS', message: 'holds points; the app reads triangle lists only', bytes: glb(tetraJson((j) => (primitive(j).mode = 0))) },
    { file: 'triangle_strip.glb', about: 'a primitive of mode TRIANGLE_STRIP', message: 'holds triangle strips; the app reads triangle lists only', bytes: glb(tetraJson((j) => (primitive(j).mode = 5))) },
    {
      file: 'huge_count.glb', about: 'an accessor claiming 2 billion vertices', message: 'has 2,000,000,000 elements, more than the 5,000,000 the app reads',
      bytes: glb(tetraJson((j) => ((j.accessors as Json[])[0].count = 2_000_000_000))),
    },
    { file: 'no_position.glb', about: 'a primitive without POSITION', message: 'primitive 0 of mesh 0 has no POSITION attribute', bytes: glb(tetraJson((j) => (primitive(j).attributes = {}))) },
    { file: 'no_scene.glb', about: 'nodes and meshes but no scene', message: 'the file has no scene', bytes: glb(tetraJson((j) => { delete j.scenes; delete j.scene; })) },
    {
      file: 'unknown_required.glb', about: 'requires an extension the app does not know', message: 'needs the extension EXT_future_geometry, which this app cannot read',
      bytes: glb(tetraJson((j) => { j.extensionsUsed = ['EXT_future_geometry']; j.extensionsRequired = ['EXT_future_geometry']; })),
    },
    {
      file: 'meshopt_huge.glb', about: 'a meshopt buffer view claiming 4 GB decoded', message: 'the compressed data decodes to more than 1024 MiB',
      bytes: glb(tetraJson((j) => {
        j.extensionsUsed = ['EXT_meshopt_compression'];
        j.extensionsRequired = ['EXT_meshopt_compression'];
        (j.bufferViews as Json[])[0].extensions = { EXT_meshopt_compression: { buffer: 0, byteLength: 48, byteStride: 4, count: 1_000_000_000, mode: 'ATTRIBUTES' } };
      })),
    },
    {
      file: 'draco_garbage.glb', about: 'a Draco primitive whose data is not Draco', message: 'the glTF data cannot be read',
      bytes: glb(tetraJson((j) => {
        j.extensionsUsed = ['KHR_draco_mesh_compression'];
        j.extensionsRequired = ['KHR_draco_mesh_compression'];
        primitive(j).extensions = { KHR_draco_mesh_compression: { bufferView: 0, attributes: { POSITION: 0 } } };
      })),
    },
    {
      file: 'node_cycle.glb', about: 'node 0 and node 1 are each other\'s child', message: 'node 0 is its own ancestor (the node tree has a cycle)',
      bytes: glb(tetraJson((j) => { j.nodes = [{ mesh: 0, children: [1] }, { children: [0] }]; })),
    },
    {
      file: 'external_buffer.gltf', about: 'the buffer is a separate .bin file', message: "buffer 0 is in another file ('tetra.bin'): open a .glb, or a .gltf with embedded buffers",
      bytes: gltfText((j) => ((j.buffers as Json[])[0].uri = 'tetra.bin')),
    },
    {
      file: 'short_data_uri.gltf', about: "a data: URI shorter than the buffer's byteLength", message: 'buffer 0 needs 720 bytes, its data URI holds 72',
      bytes: gltfText((j) => ((j.buffers as Json[])[0].byteLength = 720)),
    },
    {
      file: 'bad_project_keys.glb', about: "this app's project data with keys out of order", message: 'its cagedeform project cannot be read: key 2 is at 0.5 s, not after the previous key',
      bytes: glb(tetraJson((j) => (j.extras = { cagedeform: project([1, 0.5]) }))),
    },
    {
      file: 'newer_project.glb', about: 'project data of a newer format', message: 'the project was saved by a newer version of the app (project format 99',
      bytes: glb(tetraJson((j) => (j.extras = { cagedeform: { ...project([0.5]), format: 99 } }))),
    },
  ];
  return cases;
}

/** Project data for the tetrahedron (its own 4 vertices as the cage). */
function project(times: number[]): Json {
  return {
    format: 1,
    coordinates: 'mvc',
    mesh: { vertexCount: 4, seamSource: [] },
    cage: { positions: tetraPositions.map((x) => 2 * x - 0.5), triangles: tetraIndices },
    animation: {
      duration: 2, fps: 30, loop: true, interpolation: 'spline',
      keys: times.map((time) => ({ time, pose: tetraPositions.map((x) => 2 * x - 0.5), stretch: [1, 1, 1] })),
    },
  };
}

export const malformedGltfDir = fileURLToPath(new URL('../../fixtures/malformed_gltf/', import.meta.url));

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  mkdirSync(malformedGltfDir, { recursive: true });
  const expected: Record<string, { about: string; message: string }> = {};
  for (const c of malformedGltfCases()) {
    writeFileSync(malformedGltfDir + c.file, c.bytes);
    expected[c.file] = { about: c.about, message: c.message };
  }
  writeFileSync(malformedGltfDir + 'EXPECTED.json', JSON.stringify(expected, null, 2) + '\n');
  console.log(`wrote ${Object.keys(expected).length} files to ${malformedGltfDir}`);
}
