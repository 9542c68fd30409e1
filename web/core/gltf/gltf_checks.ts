// Checks a glTF 2.0 file before anything reads it, so that a damaged file is refused with a
// reason instead of crashing or hanging a reader: the GLB container (header, chunks), the JSON,
// and every index, count and byte range the mesh reader and the animation player follow
// (buffers, buffer views, accessors, meshes, nodes, scenes, animations). Buffers must be
// embedded (the GLB's BIN chunk or data: URIs): a page cannot read a file's neighbours.
import { MAX_FACES, MAX_VERTICES, MeshFormatError } from '../mesh_types';

export type GltfJson = Record<string, unknown> & {
  buffers?: Array<{ byteLength?: unknown; uri?: unknown }>;
  bufferViews?: Array<{ buffer?: unknown; byteOffset?: unknown; byteLength?: unknown; byteStride?: unknown }>;
  accessors?: Array<Record<string, unknown>>;
  meshes?: Array<{ name?: unknown; primitives?: Array<Record<string, unknown>>; weights?: unknown }>;
  nodes?: Array<Record<string, unknown>>;
  scenes?: Array<{ nodes?: unknown }>;
  scene?: unknown;
  animations?: Array<{ samplers?: Array<Record<string, unknown>>; channels?: Array<Record<string, unknown>> }>;
  extensionsRequired?: unknown;
  extensionsUsed?: unknown;
  extras?: unknown;
};

export interface GltfContainer {
  json: GltfJson;
  /** The GLB's BIN chunk, if any. */
  bin: Uint8Array | null;
  binary: boolean;
  /** The GLB's bytes up to its declared length (bytes after it are ignored), or the text file. */
  bytes: Uint8Array;
}

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

const MODE_NAMES: Record<number, string> = { 0: 'points', 1: 'lines', 2: 'line loops', 3: 'line strips', 5: 'triangle strips', 6: 'triangle fans' };
const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_SIZE: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

/**
 * Extensions a file may require and still open: the geometry ones the reader decodes
 * (gltf_io.ts) and the material and texture ones that only change the look (the view shows
 * what three.js shows of them; the export keeps them as read).
 */
const READABLE_REQUIRED = new Set<string>([
  'EXT_meshopt_compression', 'KHR_draco_mesh_compression', 'KHR_mesh_quantization',
  'KHR_texture_transform', 'KHR_texture_basisu', 'EXT_texture_webp', 'EXT_texture_avif',
  'KHR_materials_unlit', 'KHR_materials_pbrSpecularGlossiness', 'KHR_materials_emissive_strength',
  'KHR_materials_ior', 'KHR_materials_specular', 'KHR_materials_clearcoat', 'KHR_materials_sheen',
  'KHR_materials_transmission', 'KHR_materials_volume', 'KHR_materials_iridescence', 'KHR_materials_anisotropy',
  'KHR_materials_dispersion', 'KHR_materials_variants', 'KHR_lights_punctual',
]);

const isInt = (x: unknown): x is number => typeof x === 'number' && Number.isInteger(x) && x >= 0;

/**
 * Splits a GLB into JSON and BIN, or parses glTF JSON text.
 * @throws MeshFormatError with the file name and the reason
 */
export function openGltfContainer(name: string, bytes: Uint8Array): GltfContainer {
  const refuse = (why: string): never => { throw new MeshFormatError(name, why); };
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const glb = bytes.length >= 4 && view.getUint32(0, true) === GLB_MAGIC;
  if (!glb) {
    let i = 0;
    if (bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf) i = 3; // a UTF-8 byte order mark is harmless
    while (i < bytes.length && (bytes[i] === 0x20 || bytes[i] === 0x09 || bytes[i] === 0x0a || bytes[i] === 0x0d)) i++;
    if (bytes[i] !== 0x7b) {
      refuse(/\.glb$/i.test(name)
        ? `not a GLB file (it does not start with 'glTF'${bytes.length < 4 ? `; it has only ${bytes.length} bytes` : ''})`
        : 'not a glTF file (neither binary glTF nor JSON)');
    }
    return { json: parseJson(name, bytes.subarray(i)), bin: null, binary: false, bytes };
  }
  if (bytes.length < 12) refuse(`the GLB header is cut off (${bytes.length} of 12 bytes)`);
  const version = view.getUint32(4, true);
  if (version !== 2) refuse(`GLB version ${version} is not supported (glTF 2.0 files have version 2)`);
  const length = view.getUint32(8, true);
  if (length > bytes.length) refuse(`the file is truncated: its header says ${length} bytes, it has ${bytes.length}`);
  if (length < 20) refuse(`the GLB is too short to hold a JSON chunk (its header says ${length} bytes)`);
  let json: GltfJson | null = null;
  let bin: Uint8Array | null = null;
  for (let offset = 12, index = 0; offset < length; index++) {
    if (offset + 8 > length) refuse(`chunk ${index + 1}'s header is cut off at byte ${offset}`);
    const chunkLength = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const start = offset + 8;
    if (start + chunkLength > length) refuse(`chunk ${index + 1} (${chunkLength} bytes) runs past the end of the file: it is truncated`);
    const data = bytes.subarray(start, start + chunkLength);
    if (index === 0 && type !== CHUNK_JSON) refuse('the first chunk is not the JSON chunk');
    if (type === CHUNK_JSON) {
      if (json) refuse('the file has two JSON chunks');
      if (chunkLength === 0) refuse('the JSON chunk is empty');
      json = parseJson(name, data);
    } else if (type === CHUNK_BIN) {
      if (bin) refuse('the file has two BIN chunks');
      if (index !== 1) refuse('the BIN chunk is not the second chunk');
      bin = data;
    } // other chunk types are skipped, as the format asks
    offset = start + chunkLength + ((4 - (chunkLength % 4)) % 4);
  }
  return { json: json!, bin, binary: true, bytes: bytes.subarray(0, length) };
}

function parseJson(name: string, bytes: Uint8Array): GltfJson {
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new MeshFormatError(name, 'the glTF JSON is not UTF-8 text');
  }
  let json: unknown;
  try {
    json = JSON.parse(text.replace(/^\uFEFF/, '').replace(/[\0 ]+$/, ''));
  } catch (e) {
    throw new MeshFormatError(name, `the glTF JSON cannot be read (${e instanceof Error ? e.message.slice(0, 120) : 'syntax error'})`);
  }
  if (typeof json !== 'object' || json === null || Array.isArray(json)) throw new MeshFormatError(name, 'the glTF JSON is not an object');
  const asset = (json as { asset?: { version?: unknown } }).asset;
  if (typeof asset?.version !== 'string') throw new MeshFormatError(name, 'the glTF JSON has no asset.version (not a glTF 2.0 file)');
  if (!/^2\.\d+$/.test(asset.version)) throw new MeshFormatError(name, `glTF version ${asset.version.slice(0, 20)} is not supported (the app reads glTF 2.0)`);
  return json as GltfJson;
}

/** Bytes a base64 data: URI decodes to, or −1 when it is not one. */
function dataUriBytes(uri: string): number {
  const m = /^data:[^,]*;base64,([A-Za-z0-9+/]*={0,2})$/.exec(uri);
  if (!m) return -1;
  const s = m[1];
  return Math.floor((s.length * 3) / 4) - (s.endsWith('==') ? 2 : s.endsWith('=') ? 1 : 0);
}

/**
 * Checks every reference and byte range the reader and player use. Counts are bounded by
 * MAX_VERTICES and MAX_FACES before any array is allocated.
 * @throws MeshFormatError with the file name and the first problem found
 */
export function checkGltfStructure(name: string, { json, bin, binary }: GltfContainer): void {
  const refuse = (why: string): never => { throw new MeshFormatError(name, why); };
  const list = <T>(key: keyof GltfJson): T[] => {
    const v = json[key];
    if (v === undefined) return [];
    if (!Array.isArray(v)) refuse(`'${String(key)}' is not a list`);
    return v as T[];
  };
  const required = Array.isArray(json.extensionsRequired) ? (json.extensionsRequired as unknown[]).filter((e) => !READABLE_REQUIRED.has(e as string)) : [];
  if (required.length > 0) {
    refuse(`the file needs the extension${required.length > 1 ? 's' : ''} ${required.slice(0, 4).join(', ')}, which this app cannot read (export plain glTF, or one compressed with meshopt or Draco)`);
  }
  const quantized = Array.isArray(json.extensionsUsed) && json.extensionsUsed.includes('KHR_mesh_quantization');

  const buffers = list<{ byteLength?: unknown; uri?: unknown }>('buffers');
  const bufferBytes = checkBuffers(refuse, buffers, { bin, binary });
  const views = list<BufferView>('bufferViews');
  checkBufferViews(refuse, views, bufferBytes);
  const accessors = list<Record<string, unknown>>('accessors');
  const accessor = accessorCheck(refuse, accessors, views);
  const meshes = list<{ name?: unknown; primitives?: Array<Record<string, unknown>> }>('meshes');
  checkMeshes(refuse, meshes, accessors, accessor, quantized);
  const nodes = list<Record<string, unknown>>('nodes');
  const parent = checkNodes(refuse, nodes, meshes.length);

  const scenes = list<{ nodes?: unknown }>('scenes');
  scenes.forEach((s, i) => {
    const roots = s?.nodes ?? [];
    if (!Array.isArray(roots) || !roots.every((r) => isInt(r) && r < nodes.length)) refuse(`scene ${i} names a node that does not exist`);
    if ((roots as number[]).some((r) => parent[r] !== -1)) refuse(`scene ${i} lists a node that is another node's child`);
  });
  if (json.scene !== undefined && (!isInt(json.scene) || json.scene >= scenes.length)) refuse(`the default scene ${String(json.scene)} does not exist`);

  list<{ samplers?: Array<Record<string, unknown>>; channels?: Array<Record<string, unknown>> }>('animations').forEach((a, i) => {
    const samplers = Array.isArray(a?.samplers) ? a.samplers : refuse(`animation ${i} has no samplers`);
    samplers.forEach((s, j) => {
      const frames = accessor(s?.input, `animation ${i} sampler ${j} input`, ['SCALAR'], 1_000_000);
      accessor(s?.output, `animation ${i} sampler ${j} output`, ['SCALAR', 'VEC3', 'VEC4'], 1_000_000 * 64 * 3);
      if (frames < 1) refuse(`animation ${i} sampler ${j} has no keyframes`);
      if (s.interpolation !== undefined && !['LINEAR', 'STEP', 'CUBICSPLINE'].includes(s.interpolation as string)) {
        refuse(`animation ${i} sampler ${j} has an unknown interpolation '${String(s.interpolation).slice(0, 20)}'`);
      }
    });
    (Array.isArray(a.channels) ? a.channels : []).forEach((c, j) => {
      if (!isInt(c?.sampler) || c.sampler >= samplers.length) refuse(`animation ${i} channel ${j} names a sampler that does not exist`);
      const target = c.target as { node?: unknown } | undefined;
      if (target?.node !== undefined && (!isInt(target.node) || target.node >= nodes.length)) refuse(`animation ${i} channel ${j} targets a node that does not exist`);
    });
  });
}


type Refuse = (why: string) => never;
type BufferView = { buffer?: unknown; byteOffset?: unknown; byteLength?: unknown; byteStride?: unknown };

/** Each buffer's byte length, once its data is known to be there (the GLB's BIN chunk or a data URI). */
function checkBuffers(refuse: Refuse, buffers: Array<{ byteLength?: unknown; uri?: unknown }>, { bin, binary }: Pick<GltfContainer, 'bin' | 'binary'>): number[] {
  return buffers.map((b, i) => {
    if (!isInt(b?.byteLength) || b.byteLength < 1) refuse(`buffer ${i} has no valid byteLength`);
    const length = b.byteLength as number;
    if (b.uri === undefined) {
      if (!(binary && i === 0)) refuse(`buffer ${i} has no data (no uri, and it is not the GLB's BIN chunk)`);
      if (!bin) refuse('buffer 0 refers to the BIN chunk, but the file has none');
      if (bin!.length < length) refuse(`buffer 0 needs ${length} bytes, the BIN chunk holds ${bin!.length}`);
    } else {
      if (typeof b.uri !== 'string') refuse(`buffer ${i}'s uri is not text`);
      const decoded = dataUriBytes(b.uri as string);
      if (decoded < 0) {
        if (/^data:/.test(b.uri as string)) refuse(`buffer ${i}'s data URI is not base64 data`);
        refuse(`buffer ${i} is in another file ('${String(b.uri).slice(0, 60)}'): open a .glb, or a .gltf with embedded buffers`);
      }
      if (decoded < length) refuse(`buffer ${i} needs ${length} bytes, its data URI holds ${decoded}`);
    }
    return length;
  });

}

/** Every buffer view within its buffer, with a valid stride. */
function checkBufferViews(refuse: Refuse, views: BufferView[], bufferBytes: number[]): void {
  views.forEach((v, i) => {
    if (!isInt(v?.buffer) || v.buffer >= bufferBytes.length) refuse(`buffer view ${i} names buffer ${String(v?.buffer)}, which does not exist`);
    const offset = v.byteOffset ?? 0;
    if (!isInt(offset) || !isInt(v.byteLength) || v.byteLength < 1) refuse(`buffer view ${i} has an invalid byte range`);
    if ((offset as number) + (v.byteLength as number) > bufferBytes[v.buffer as number]) {
      refuse(`buffer view ${i} (bytes ${offset}..${(offset as number) + (v.byteLength as number)}) runs past the end of buffer ${v.buffer} (${bufferBytes[v.buffer as number]} bytes)`);
    }
    if (v.byteStride !== undefined && !(isInt(v.byteStride) && v.byteStride >= 4 && v.byteStride <= 252 && v.byteStride % 4 === 0)) {
      refuse(`buffer view ${i} has an invalid byteStride ${String(v.byteStride)}`);
    }
  });

}

/** The check of accessor `i` (once each) as `what` of one of `types`, at most `maxCount` elements; it returns the count. */
type AccessorCheck = (i: unknown, what: string, types: string[], maxCount: number) => number;

function accessorCheck(refuse: Refuse, accessors: Array<Record<string, unknown>>, views: BufferView[]): AccessorCheck {
  const checked = new Set<number>();
  return (i, what, types, maxCount) => {
    if (!isInt(i) || i >= accessors.length) return refuse(`${what} names accessor ${String(i)}, which does not exist`);
    const a = accessors[i];
    const count = a?.count;
    if (!isInt(count) || count < 1) refuse(`accessor ${i} (${what}) has no valid count`);
    if ((count as number) > maxCount) refuse(`accessor ${i} (${what}) has ${(count as number).toLocaleString('en-US')} elements, more than the ${maxCount.toLocaleString('en-US')} the app reads`);
    if (!types.includes(a.type as string)) refuse(`accessor ${i} (${what}) is ${String(a.type)}, expected ${types.join(' or ')}`);
    if (checked.has(i)) return count as number;
    checked.add(i);
    const componentBytes = COMPONENT_BYTES[a.componentType as number];
    if (!componentBytes) refuse(`accessor ${i} has an unknown componentType ${String(a.componentType)}`);
    if (a.sparse !== undefined) refuse(`accessor ${i} is sparse, which this app does not read`);
    const elementBytes = componentBytes * TYPE_SIZE[a.type as string];
    if (a.bufferView === undefined) refuse(`accessor ${i} (${what}) has no data (no buffer view)`);
    if (!isInt(a.bufferView) || a.bufferView >= views.length) refuse(`accessor ${i} names buffer view ${String(a.bufferView)}, which does not exist`);
    const view = views[a.bufferView as number];
    const offset = a.byteOffset ?? 0;
    if (!isInt(offset) || offset % componentBytes !== 0) refuse(`accessor ${i} has an invalid byteOffset ${String(a.byteOffset)}`);
    const stride = (view.byteStride as number | undefined) ?? elementBytes;
    const end = (offset as number) + stride * ((count as number) - 1) + elementBytes;
    if (end > (view.byteLength as number)) {
      refuse(`accessor ${i} (${what}, ${count} elements) reads past the end of buffer view ${a.bufferView} (needs ${end} bytes, it has ${view.byteLength})`);
    }
    return count as number;
  };

}

/** Every mesh's primitives: triangle lists whose attributes, indices and morph targets agree; the totals within the limits. */
function checkMeshes(refuse: Refuse, meshes: Array<{ name?: unknown; primitives?: Array<Record<string, unknown>> }>, accessors: Array<Record<string, unknown>>, accessor: AccessorCheck, quantized: boolean): void {
  let totalVertices = 0, totalTriangles = 0;
  meshes.forEach((mesh, m) => {
    const label = `mesh ${m}${typeof mesh?.name === 'string' ? ` ('${mesh.name.slice(0, 40)}')` : ''}`;
    if (!Array.isArray(mesh?.primitives) || mesh.primitives.length === 0) refuse(`${label} has no primitives`);
    mesh.primitives!.forEach((p, k) => {
      const where = `primitive ${k} of ${label}`;
      const mode = p.mode ?? 4;
      if (mode !== 4) refuse(`${where} holds ${MODE_NAMES[mode as number] ?? `mode ${String(mode)}`}; the app reads triangle lists only`);
      const attributes = p.attributes as Record<string, unknown> | undefined;
      if (!attributes || attributes.POSITION === undefined) refuse(`${where} has no POSITION attribute`);
      const vertices = accessor(attributes!.POSITION, `${where} POSITION`, ['VEC3'], MAX_VERTICES);
      const positionType = accessors[attributes!.POSITION as number].componentType as number;
      if (positionType !== 5126 && !(quantized && [5120, 5121, 5122, 5123].includes(positionType))) refuse(`${where} POSITION is not float (nor quantized with KHR_mesh_quantization)`);
      if (attributes!.TEXCOORD_0 !== undefined && accessor(attributes!.TEXCOORD_0, `${where} TEXCOORD_0`, ['VEC2'], MAX_VERTICES) !== vertices) {
        refuse(`${where} has ${vertices} positions but a different number of texture coordinates`);
      }
      let corners = vertices;
      if (p.indices !== undefined) {
        corners = accessor(p.indices, `${where} indices`, ['SCALAR'], 3 * MAX_FACES);
        if (![5121, 5123, 5125].includes(accessors[p.indices as number].componentType as number)) refuse(`${where} indices are not unsigned integers`);
      }
      if (corners % 3 !== 0) refuse(`${where} has ${corners} corners, not a whole number of triangles`);
      const targets = p.targets;
      if (targets !== undefined) {
        if (!Array.isArray(targets)) refuse(`${where} targets is not a list`);
        (targets as Array<Record<string, unknown>>).forEach((t, j) => {
          if (t?.POSITION !== undefined && accessor(t.POSITION, `${where} morph target ${j}`, ['VEC3'], MAX_VERTICES) !== vertices) {
            refuse(`${where} morph target ${j} does not have one position per vertex`);
          }
        });
      }
      totalVertices += vertices;
      totalTriangles += corners / 3;
    });
  });
  if (totalVertices > MAX_VERTICES) refuse(`the meshes have ${totalVertices.toLocaleString('en-US')} vertices in all, more than the ${MAX_VERTICES.toLocaleString('en-US')} limit`);
  if (totalTriangles > MAX_FACES) refuse(`the meshes have ${totalTriangles.toLocaleString('en-US')} triangles in all, more than the ${MAX_FACES.toLocaleString('en-US')} limit`);

}

/** The node tree (each node's mesh, children and transform); returns each node's parent (−1 for a root). */
function checkNodes(refuse: Refuse, nodes: Array<Record<string, unknown>>, meshCount: number): Int32Array {
  const parent = new Int32Array(nodes.length).fill(-1);
  nodes.forEach((node, i) => {
    if (node?.mesh !== undefined && (!isInt(node.mesh) || node.mesh >= meshCount)) refuse(`node ${i} names mesh ${String(node.mesh)}, which does not exist`);
    const children = node?.children ?? [];
    if (!Array.isArray(children)) refuse(`node ${i}'s children is not a list`);
    for (const c of children as unknown[]) {
      if (!isInt(c) || c >= nodes.length) refuse(`node ${i} has child ${String(c)}, which does not exist`);
      if (parent[c as number] !== -1 || c === i) refuse(`node ${String(c)} has more than one parent or is its own child (the node tree is not a tree)`);
      parent[c as number] = i;
    }
    for (const key of ['matrix', 'translation', 'rotation', 'scale'] as const) {
      const v = node?.[key];
      const size = { matrix: 16, translation: 3, rotation: 4, scale: 3 }[key];
      if (v !== undefined && !(Array.isArray(v) && v.length === size && v.every((x) => typeof x === 'number' && Number.isFinite(x)))) {
        refuse(`node ${i}'s ${key} is not ${size} finite numbers`);
      }
    }
  });
  // A cycle without a root would make every traversal loop forever.
  for (let i = 0; i < nodes.length; i++) {
    let steps = 0;
    for (let p = parent[i]; p !== -1; p = parent[p]) if (++steps > nodes.length) refuse(`node ${i} is its own ancestor (the node tree has a cycle)`);
  }
  return parent;
}

/** Largest decoded size of a compressed file's data the reader accepts (1 GiB). */
const MAX_DECODED_BYTES = 1024 * 1024 * 1024;

/**
 * Bounds a compressed file before its data is decoded (the full checks then run on the decoded
 * file, gltf_reader.ts): accessor counts within the app's limits, and meshopt views' decoded
 * sizes within MAX_DECODED_BYTES, so a small file cannot make the decoders allocate without end.
 */
export function checkCompressedBounds(name: string, { json }: GltfContainer): void {
  const refuse = (why: string): never => { throw new MeshFormatError(name, why); };
  const accessors = Array.isArray(json.accessors) ? json.accessors : [];
  accessors.forEach((a, i) => {
    if (!isInt(a?.count) || (a.count as number) > 3 * MAX_FACES) refuse(`accessor ${i} has no valid count (or more than ${(3 * MAX_FACES).toLocaleString('en-US')} elements)`);
  });
  let decoded = 0;
  for (const [i, v] of (Array.isArray(json.bufferViews) ? json.bufferViews : []).entries()) {
    const meshopt = (v as { extensions?: Record<string, { byteLength?: unknown; count?: unknown; byteStride?: unknown }> }).extensions?.EXT_meshopt_compression;
    if (!meshopt) continue;
    if (!isInt(meshopt.byteLength) || !isInt(meshopt.count) || !isInt(meshopt.byteStride)) refuse(`buffer view ${i}'s meshopt data has no valid size`);
    decoded += Math.max(meshopt.byteLength as number, (meshopt.count as number) * (meshopt.byteStride as number));
    if (decoded > MAX_DECODED_BYTES) refuse(`the compressed data decodes to more than ${MAX_DECODED_BYTES / 2 ** 20} MiB`);
  }
}
