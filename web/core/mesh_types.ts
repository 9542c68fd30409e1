// Shared types of the mesh readers (OBJ, PLY, OFF) and writers. Pure TypeScript: no DOM, no
// three.js, so the same code runs in the page, in Web Workers and in the Node CLI.
import type { ProjectData } from './gltf/project_data';

/** Largest mesh file the readers accept (256 MiB). Bigger files are refused before parsing. */
export const MAX_MESH_FILE_BYTES = 256 * 1024 * 1024;
/** Largest vertex count the readers accept (5,000,000), well above any mesh the app can deform. */
export const MAX_VERTICES = 5_000_000;
/** Largest face count the readers accept (10,000,000, twice MAX_VERTICES as in a closed mesh). */
export const MAX_FACES = 10_000_000;

/** Limits a reader enforces; the defaults are MAX_VERTICES and MAX_FACES. */
export interface MeshReadLimits {
  maxVertices?: number;
  maxFaces?: number;
}

/**
 * A non-OBJ statement kept for export (`g`, `o`, `s`, `usemtl`, `mtllib`), with its place in the
 * face sequence: it stood after `beforeFace` faces of the file.
 */
export interface ObjStatement {
  /** Number of faces read before this statement. */
  beforeFace: number;
  /** The statement as written, keyword included, trailing blanks and line continuations removed. */
  text: string;
}

/**
 * What an OBJ file holds besides positions and triangles, so that the rest pose can be written
 * back with the same `v`, `vt` and `f` records (see obj_writer.ts).
 * Indices are 0-based and absolute (relative/negative indices of the file already resolved).
 */
export interface ObjRecords {
  /** All `vt` numbers in file order; `vt` line i holds texcoords[texcoordOffsets[i] .. texcoordOffsets[i+1]). */
  texcoords: Float64Array;
  /** #vt+1 offsets into texcoords (a `vt` line has 1 to 3 numbers). */
  texcoordOffsets: Int32Array;
  /** Number of `vn` lines (their values are not kept: normals are recomputed on export). */
  normalCount: number;
  /** #faces+1 offsets into the corner arrays: face f has corners faceOffsets[f] .. faceOffsets[f+1]. */
  faceOffsets: Int32Array;
  /** Vertex index of each face corner. */
  cornerVertex: Int32Array;
  /** Texture coordinate index of each face corner, -1 when absent. */
  cornerTexcoord: Int32Array;
  /** Normal index of each face corner, -1 when absent. */
  cornerNormal: Int32Array;
  /** Group, object, smoothing and material statements, in file order. */
  statements: ObjStatement[];
}

/** Where one glTF primitive (of one node) lies in the merged mesh the glTF reader makes. */
export interface GltfPart {
  /** Indices in the file's nodes, meshes and the mesh's primitives. */
  node: number;
  mesh: number;
  primitive: number;
  /** The node's name, else the mesh's ('' when neither has one). */
  name: string;
  /** The primitive's vertex j is file vertex firstVertex + j (see GltfLayout.seam). */
  firstVertex: number;
  vertexCount: number;
  /** Its triangles, in its own order, are merged triangles firstTriangle … + triangleCount. */
  firstTriangle: number;
  triangleCount: number;
}

/** How a glTF file's primitives map to the merged mesh. */
export interface GltfLayout {
  parts: GltfPart[];
  /** Vertices of all parts together. */
  fileVertexCount: number;
  /**
   * Only for files exported by an earlier version with UV seam copies: file vertex g is merged
   * vertex g below vertexCount, else seamSource[g − vertexCount]. Otherwise file = merged.
   */
  seam?: { vertexCount: number; seamSource: Int32Array };
}

/** Merged vertex of file vertex g. */
export function mergedVertex(layout: GltfLayout, g: number): number {
  const seam = layout.seam;
  return seam && g >= seam.vertexCount ? seam.seamSource[g - seam.vertexCount] : g;
}

/** A mesh as read from a file. */
export interface ParsedMesh {
  /** File name (as given to the reader; used in messages). */
  name: string;
  /** #V by 3 vertex positions, in file order. */
  positions: Float64Array;
  /** #T by 3 vertex indices, 0-based; polygons are triangulated (see polygon_triangulation.ts). */
  triangles: Int32Array;
  /** Number of faces in the file, before triangulation. */
  polygonCount: number;
  /** For OBJ files: what is needed to write the rest pose back faithfully (glTF: its UVs). */
  obj?: ObjRecords;
  /** For glTF files: where each primitive is in the merged mesh. */
  gltf?: GltfLayout;
  /** For a glTF file exported by this app: the cage, keys and settings stored in it. */
  project?: ProjectData;
}

/**
 * A file the readers refuse, with the file name, the reason and, where it applies, the 1-based line.
 * message: `spot.obj, line 12: face index 9001 out of range (the file has 2930 vertices)`.
 */
export class MeshFormatError extends Error {
  readonly file: string;
  readonly reason: string;
  readonly line?: number;

  constructor(file: string, message: string, line?: number) {
    super(line === undefined ? `${file}: ${message}` : `${file}, line ${line}: ${message}`);
    this.name = 'MeshFormatError';
    this.file = file;
    this.reason = message;
    this.line = line;
  }
}
