// Reads a mesh file of any supported format (OBJ, PLY, OFF, glTF). The content decides when it
// is recognisable (a PLY magic line, an OFF header, the GLB magic), else the extension; formats
// the app does not read (STL, FBX, compressed archives) get a message saying so.
import { MAX_MESH_FILE_BYTES, MeshFormatError, type MeshReadLimits, type ParsedMesh } from './mesh_types';
import { parseObj } from './obj_parser';
import { parseOff } from './off_parser';
import { parsePly } from './ply_parser';
import { readGltf } from './gltf/gltf_reader';

/** Extensions the file picker should offer. */
export const MESH_FILE_EXTENSIONS = ['.obj', '.ply', '.off', '.glb', '.gltf'] as const;

export type MeshFormat = 'obj' | 'ply' | 'off' | 'gltf';

function startsWith(bytes: Uint8Array, text: string): boolean {
  if (bytes.length < text.length) return false;
  for (let i = 0; i < text.length; i++) if (bytes[i] !== text.charCodeAt(i)) return false;
  return true;
}

/** First statement of a text file, skipping blank lines and `#` comments (from the first 4 KiB). */
function firstWord(bytes: Uint8Array): string {
  let head = '';
  const n = Math.min(bytes.length, 4096);
  for (let i = 0; i < n; i++) head += String.fromCharCode(bytes[i]);
  for (const line of head.replace(/^\uFEFF|^\u00EF\u00BB\u00BF/, '').split(/\r\n|\r|\n/)) {
    const word = line.replace(/#.*/, '').trim().split(/\s+/)[0];
    if (word) return word;
  }
  return '';
}

/**
 * Recognises a file's format, or explains why it cannot be read.
 * @param[in] name   file name (its extension is a hint)
 * @param[in] bytes  the whole file
 */
export function detectMeshFormat(name: string, bytes: Uint8Array): MeshFormat {
  const ext = /\.([^./\\]+)$/.exec(name.toLowerCase())?.[1] ?? '';
  const refuse = (why: string): never => { throw new MeshFormatError(name, why); };
  if (bytes.length === 0) refuse('the file is empty (0 bytes)');
  if (bytes[0] === 0x1f && bytes[1] === 0x8b) refuse('the file is gzip-compressed; decompress it first');
  if (startsWith(bytes, 'PK\x03\x04')) refuse('the file is a zip archive; extract the mesh from it first');
  if (/^ply\r?\n|^ply\r/.test(String.fromCharCode(...bytes.subarray(0, 5)))) return 'ply';
  if (startsWith(bytes, 'glTF') || ext === 'gltf' || ext === 'glb') return 'gltf';
  if (startsWith(bytes, 'Kaydara FBX') || ext === 'fbx') refuse('FBX files are not supported; export the mesh as OBJ, PLY or OFF');
  if (ext === 'stl' || (startsWith(bytes, 'solid') && ext !== 'obj' && ext !== 'off')) {
    refuse('STL files are not supported; export the mesh as OBJ, PLY or OFF');
  }
  const word = firstWord(bytes);
  if (/^(ST)?C?N?4?n?OFF$/.test(word)) return 'off';
  if (ext === 'obj' || ext === 'ply' || ext === 'off') return ext;
  if (/^(v|vt|vn|f|g|o|s|mtllib|usemtl)$/.test(word)) return 'obj';
  return refuse(`unknown mesh format${ext ? ` '.${ext}'` : ''} (the app reads .obj, .ply, .off, .glb and .gltf files)`);
}

function checkSize(name: string, bytes: Uint8Array): void {
  if (bytes.length > MAX_MESH_FILE_BYTES) {
    throw new MeshFormatError(name, `the file is ${(bytes.length / 1048576).toFixed(1)} MiB, more than the ${MAX_MESH_FILE_BYTES / 1048576} MiB limit`);
  }
}

/**
 * Reads a mesh file of any supported format, glTF included (whose reader is asynchronous). A
 * glTF file exported by this app also yields its project (`mesh.project`).
 * @throws MeshFormatError naming the file and the reason
 */
export async function readMeshFile(name: string, bytes: Uint8Array, limits: MeshReadLimits = {}): Promise<ParsedMesh> {
  checkSize(name, bytes);
  if (detectMeshFormat(name, bytes) !== 'gltf') return parseMeshFile(name, bytes, limits);
  const { mesh, project } = await readGltf(name, bytes, limits);
  return project ? { ...mesh, project } : mesh;
}

/**
 * Reads a mesh file synchronously: OBJ, PLY (ASCII or binary) or OFF (glTF: readMeshFile).
 * @param[in] name   file name, used for the format hint and in error messages
 * @param[in] bytes   the whole file
 * @param[in] limits  optional lower vertex / face limits (defaults MAX_VERTICES, MAX_FACES)
 * @throws MeshFormatError naming the file and the reason
 */
export function parseMeshFile(name: string, bytes: Uint8Array, limits: MeshReadLimits = {}): ParsedMesh {
  checkSize(name, bytes);
  switch (detectMeshFormat(name, bytes)) {
    case 'gltf': throw new MeshFormatError(name, 'glTF files are read with readMeshFile (asynchronous)');
    case 'ply': return parsePly(name, bytes, limits);
    case 'off': return parseOff(name, bytes, limits);
    case 'obj': return parseObj(name, bytes, limits);
  }
}
