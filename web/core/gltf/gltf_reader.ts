// Reads a glTF 2.0 file (.glb, or .gltf with embedded buffers) as one triangle mesh: every mesh
// primitive of the default scene (the first scene when none is marked), with its node's world
// transform applied, merged in traversal order; `mesh.gltf.parts` says where each primitive's
// vertices and triangles are in the merged mesh (the view's draw groups and the export use it). Triangle lists only; UVs (TEXCOORD_0) are kept
// for export. A file exported by this app carries its project (project_data.ts): the cage, keys
// and settings come back, and UV seam copies are merged back into the source vertices, so the
// mesh is the one that was exported (positions as stored, float32).
//
// The file is checked first (gltf_checks.ts); only then does @gltf-transform/core read it.
import type { Document, Node } from '@gltf-transform/core';
import { MeshFormatError, type GltfPart, type MeshReadLimits, type ObjRecords, type ParsedMesh } from '../mesh_types';
import { checkCompressedBounds, checkGltfStructure, openGltfContainer } from './gltf_checks';
import { disposeCompression, gltfIO, needsOf } from './gltf_io';
import { PROJECT_EXTRAS_KEY, ProjectFormatError, projectFromJson, type ProjectData } from './project_data';

export interface GltfReadOptions extends MeshReadLimits {
  /**
   * Morph weights to apply to a node's mesh (e.g. an animation sampled at some time); by default
   * the node's or mesh's own `weights` (usually none: the rest mesh).
   */
  weights?: (node: Node) => ArrayLike<number> | undefined;
}

export interface GltfRead {
  mesh: ParsedMesh;
  /** The project stored by this app, when the file has one. */
  project?: ProjectData;
  /** The document as read, for callers that look further (the animation player). */
  document: Document;
}

/**
 * Parses, checks and loads the document (shared by the mesh reader, the page's export and the
 * CLI's player). A compressed file (meshopt, Draco) is bounded, decoded, and checked as the
 * plain file it decodes to; the document returned holds plain data (compression disposed).
 */
export async function readGltfDocument(name: string, bytes: Uint8Array): Promise<Document> {
  const container = openGltfContainer(name, bytes);
  const needs = needsOf(container.json.extensionsUsed);
  const compressed = needs.meshoptDecoder || needs.dracoDecoder;
  if (compressed) checkCompressedBounds(name, container);
  else checkGltfStructure(name, container);
  // Loaded on first use (its module takes ~50–90 ms to load): reading OBJ, PLY or OFF never needs it.
  const io = await gltfIO(needs);
  let document: Document;
  try {
    document = container.binary ? await io.readBinary(container.bytes) : await io.readJSON({ json: container.json as never, resources: {} });
  } catch (e) {
    throw new MeshFormatError(name, `the glTF data cannot be read (${e instanceof Error ? e.message.slice(0, 160) : String(e)})`);
  }
  if (compressed) {
    disposeCompression(document);
    checkGltfStructure(name, openGltfContainer(name, await io.writeBinary(document)));
  }
  return document;
}

/**
 * The file as plain glTF (a GLB): itself when it is not meshopt- or Draco-compressed, else the
 * file its data decodes to (for a viewer without those decoders).
 */
export async function plainGltf(name: string, bytes: Uint8Array): Promise<Uint8Array> {
  const needs = needsOf(openGltfContainer(name, bytes).json.extensionsUsed);
  if (!needs.meshoptDecoder && !needs.dracoDecoder) return bytes;
  return (await gltfIO()).writeBinary(await readGltfDocument(name, bytes));
}

/**
 * @param name   file name, used in messages
 * @param bytes  the whole file
 * @throws MeshFormatError naming the file and the reason
 */
export async function readGltf(name: string, bytes: Uint8Array, options: GltfReadOptions = {}): Promise<GltfRead> {
  return meshFromDocument(name, await readGltfDocument(name, bytes), options);
}

/** The merged mesh (and project) of a document read by readGltfDocument. */
export function meshFromDocument(name: string, document: Document, options: GltfReadOptions = {}): GltfRead {
  const refuse = (why: string): never => { throw new MeshFormatError(name, why); };
  const root = document.getRoot();
  const scene = root.getDefaultScene() ?? root.listScenes()[0];
  if (!scene) refuse('the file has no scene, so nothing to show');

  const positions: number[] = [];
  const uvs: number[] = [];
  const indices: number[] = [];
  let withUv = true;
  let primitives = 0;
  const parts: GltfPart[] = [];
  const nodeList = root.listNodes(), meshList = root.listMeshes();
  const p = [0, 0, 0], uv = [0, 0], d = [0, 0, 0];
  scene!.traverse((node) => {
    const mesh = node.getMesh();
    if (!mesh) return;
    const m = node.getWorldMatrix();
    // A mirroring transform flips the winding; swap two corners to keep the faces' orientation.
    const det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
    const weights = options.weights?.(node) ?? (node.getWeights().length ? node.getWeights() : mesh.getWeights());
    for (const [k, primitive] of mesh.listPrimitives().entries()) {
      primitives++;
      parts.push({
        node: nodeList.indexOf(node), mesh: meshList.indexOf(mesh), primitive: k, name: node.getName() || mesh.getName(),
        firstVertex: positions.length / 3, vertexCount: primitive.getAttribute('POSITION')!.getCount(), firstTriangle: indices.length / 3, triangleCount: 0,
      });
      const position = primitive.getAttribute('POSITION')!;
      const count = position.getCount();
      const first = positions.length / 3;
      const targets = primitive.listTargets().map((t) => t.getAttribute('POSITION'));
      for (let i = 0; i < count; i++) {
        position.getElement(i, p);
        for (let j = 0; j < targets.length; j++) {
          const w = weights[j] ?? 0;
          if (w === 0 || !targets[j]) continue;
          targets[j]!.getElement(i, d);
          p[0] += w * d[0]; p[1] += w * d[1]; p[2] += w * d[2];
        }
        positions.push(
          m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
          m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
          m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14],
        );
      }
      const texcoord = primitive.getAttribute('TEXCOORD_0');
      if (!texcoord) withUv = false;
      else for (let i = 0; i < count; i++) { texcoord.getElement(i, uv); uvs.push(uv[0], uv[1]); }
      const index = primitive.getIndices();
      const corners = index ? index.getCount() : count;
      for (let c = 0; c < corners; c += 3) {
        const a = index ? index.getScalar(c) : c, b = index ? index.getScalar(c + 1) : c + 1, e = index ? index.getScalar(c + 2) : c + 2;
        if (!(a < count && b < count && e < count)) {
          refuse(`triangle ${c / 3} of primitive ${primitives - 1} names vertex ${Math.max(a, b, e)}, but the primitive has ${count} vertices`);
        }
        if (det < 0) indices.push(first + a, first + e, first + b);
        else indices.push(first + a, first + b, first + e);
      }
      parts[parts.length - 1].triangleCount = indices.length / 3 - parts[parts.length - 1].firstTriangle;
    }
  });
  if (primitives === 0) refuse('the default scene has no mesh');
  if (indices.length === 0) refuse('the meshes have no triangles');
  const vertexLimit = options.maxVertices, faceLimit = options.maxFaces;
  if (vertexLimit !== undefined && positions.length / 3 > vertexLimit) refuse(`the mesh has more than ${vertexLimit} vertices (the limit)`);
  if (faceLimit !== undefined && indices.length / 3 > faceLimit) refuse(`the mesh has more than ${faceLimit} faces (the limit)`);
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) refuse(`vertex ${Math.floor(i / 3)} has a coordinate that is not a finite number`);
  }

  let project: ProjectData | undefined;
  let vertexCount = positions.length / 3;
  let seamSource: Int32Array = new Int32Array(0);
  const stored = (root.getExtras() as Record<string, unknown>)[PROJECT_EXTRAS_KEY];
  if (stored !== undefined) {
    try {
      const read = projectFromJson(stored, positions.length / 3);
      project = read.project;
      vertexCount = read.vertices.vertexCount;
      seamSource = read.vertices.seamSource;
    } catch (e) {
      if (e instanceof ProjectFormatError) refuse(`its cagedeform project cannot be read: ${e.reason}`);
      throw e;
    }
  }

  // Seam copies (file vertex vertexCount + i) become their source vertex again.
  const source = (i: number): number => (i < vertexCount ? i : seamSource[i - vertexCount]);
  const triangles = Int32Array.from(indices, source);
  const mesh: ParsedMesh = {
    name,
    positions: Float64Array.from(positions.slice(0, 3 * vertexCount)),
    triangles,
    polygonCount: triangles.length / 3,
    gltf: { parts, fileVertexCount: positions.length / 3, seam: seamSource.length ? { vertexCount, seamSource } : undefined },
  };
  if (withUv && uvs.length > 0) mesh.obj = uvRecords(uvs, indices, triangles);
  return { mesh, project, document };
}

/** OBJ-style records that keep one UV per triangle corner (the glTF vertex's), v flipped back up. */
function uvRecords(uvs: number[], fileCorners: number[], triangles: Int32Array): ObjRecords {
  const count = uvs.length / 2;
  const texcoords = new Float64Array(uvs.length);
  for (let i = 0; i < count; i++) { texcoords[2 * i] = uvs[2 * i]; texcoords[2 * i + 1] = 1 - uvs[2 * i + 1]; }
  return {
    texcoords,
    texcoordOffsets: Int32Array.from({ length: count + 1 }, (_, i) => 2 * i),
    normalCount: 0,
    faceOffsets: Int32Array.from({ length: triangles.length / 3 + 1 }, (_, f) => 3 * f),
    cornerVertex: triangles,
    cornerTexcoord: Int32Array.from(fileCorners),
    cornerNormal: new Int32Array(triangles.length).fill(-1),
    statements: [],
  };
}
