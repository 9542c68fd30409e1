// Binary glTF 2.0 (GLB) export through @gltf-transform/core (no three.js, no DOM: the page, its
// workers and the CLI share it).
//
// Animation file: one mesh, one primitive — the rest mesh (source vertex order, UV seams split
// after it, see vertex_layout.ts), smooth normals, UVs — with one morph target per key holding
// the key's deformed mesh minus the rest mesh (POSITION and NORMAL displacements), and one
// animation driving the node's morph weights. The sampler is the app's curve itself
// (cage_curve.ts explains why this is exact): at key k the weights are e_k, and for the spline
// (CUBICSPLINE) the in- and out-tangents are the basis slopes b_j'(t_k); for linear, LINEAR.
// When the clip is longer than the keys, a frame at 0 and one at the duration hold the first
// and last key, so a looping player loops over the same span as the app.
// The project (cage, keys, settings) is stored in the root's extras (project_data.ts).
// For deformations that are not linear in the cage (Green coordinates) the caller passes baked
// samples instead (bake.ts): one morph target per sample, CUBICSPLINE weights with the
// samples' own tangents (bake.ts states them).
//
// Pose file: the deformed mesh alone (no targets, no animation, no project).
import type { Accessor, Document, Node } from '@gltf-transform/core';

// The library is loaded on first use (its module takes ~50–90 ms to load): commands and pages
// that never write a GLB do not pay for it (the CLI's bind among them).
type Library = typeof import('@gltf-transform/core');
const library = (): Promise<Library> => import('@gltf-transform/core');
import type { ParsedMesh } from '../mesh_types';
import { computeVertexNormals } from '../vertex_normals';
import { addWeightsAnimation } from './weights_animation';
import { addAnimationToDocument, setPoseInDocument } from './document_export';
import { compressDocument } from './gltf_compress';
import { gltfIO } from './gltf_io';
import { PROJECT_EXTRAS_KEY, projectToJson, type ProjectData } from './project_data';
import { layoutForGltf, sourceOf, type GltfVertexLayout } from './vertex_layout';
import type { BakedSamples } from './bake';

export interface AnimationGlbInput {
  /** The rest mesh as read. */
  mesh: ParsedMesh;
  /** The deformed mesh at each key (3N numbers, source vertex order), in key order. */
  keyMeshes: readonly ArrayLike<number>[];
  /** Cage, keys (their times) and settings; stored in the file. */
  project: ProjectData;
  /** When given, these samples are the morph targets (always spline), not the keys (bake.ts). */
  baked?: BakedSamples;
  /**
   * The document of the glTF file the mesh was read from (readGltfDocument): the export is
   * that file plus the animation (document_export.ts). Without it, a new document.
   */
  source?: Document;
  /** Quantized and meshopt-compressed (gltf_compress.ts). */
  compressed?: boolean;
  /** For a mesh written anew: its material (else a plain grey one). */
  material?: ExportMaterial;
}

/** A material for a mesh written anew (an OBJ's MTL material, mtl.ts). */
export interface ExportMaterial {
  name: string;
  /** Linear RGBA. */
  baseColor: [number, number, number, number];
  /** The base colour texture's file, embedded as it is. */
  image?: { bytes: Uint8Array; mimeType: string };
}

/** Options of writePoseGlb, as AnimationGlbInput's. */
export type PoseGlbOptions = Pick<AnimationGlbInput, 'source' | 'compressed' | 'material'>;

/** What an export produced. */
export interface GlbResult {
  bytes: Uint8Array;
  morphTargets: number;
  /** glTF vertices (source vertices plus UV seam copies). */
  vertices: number;
}

const GENERATOR = 'cagedeform';

/** Per-vertex positions of the layout from source positions. */
function layoutPositions(layout: GltfVertexLayout, n: number, source: ArrayLike<number>): Float32Array {
  const m = n + layout.seamSource.length;
  const out = new Float32Array(3 * m);
  for (let i = 0; i < m; i++) {
    const s = sourceOf(layout, n, i);
    out[3 * i] = source[3 * s]; out[3 * i + 1] = source[3 * s + 1]; out[3 * i + 2] = source[3 * s + 2];
  }
  return out;
}

/** Smooth normals of the source mesh (seam copies share them, so seams do not show). */
function layoutNormals(mesh: ParsedMesh, layout: GltfVertexLayout, positions: ArrayLike<number>): Float32Array {
  const n = mesh.positions.length / 3;
  const normals = new Float32Array(3 * n);
  computeVertexNormals(positions, mesh.triangles, normals);
  return layoutPositions(layout, n, normals);
}

function checkPositions(what: string, p: ArrayLike<number>, n: number): void {
  if (p.length !== 3 * n) throw new RangeError(`${what} has ${p.length / 3} vertices, the mesh ${n}`);
  for (let i = 0; i < p.length; i++) if (!Number.isFinite(p[i])) throw new RangeError(`${what}: vertex ${Math.floor(i / 3) + 1} is not finite`);
}

interface Built {
  document: Document;
  node: Node;
  buffer: ReturnType<Document['createBuffer']>;
  layout: GltfVertexLayout;
  vertices: number;
}

/** Document with one node holding the mesh at `positions`. */
function buildMesh(gltf: Library, mesh: ParsedMesh, positions: ArrayLike<number>, look?: ExportMaterial): Built {
  const n = mesh.positions.length / 3;
  checkPositions('the mesh', positions, n);
  const layout = layoutForGltf(mesh);
  const document = new gltf.Document();
  document.getRoot().getAsset().generator = GENERATOR;
  const buffer = document.createBuffer();
  const vec3 = (array: Float32Array): Accessor => document.createAccessor().setType('VEC3').setArray(array).setBuffer(buffer);
  const primitive = document.createPrimitive()
    .setAttribute('POSITION', vec3(layoutPositions(layout, n, positions)))
    .setAttribute('NORMAL', vec3(layoutNormals(mesh, layout, positions)))
    .setIndices(document.createAccessor().setType('SCALAR').setArray(layout.indices).setBuffer(buffer))
    .setMaterial(buildMaterial(document, look));
  if (layout.uv) primitive.setAttribute('TEXCOORD_0', document.createAccessor().setType('VEC2').setArray(layout.uv).setBuffer(buffer));
  const name = mesh.name.replace(/\.[^.]*$/, '') || 'mesh';
  const node = document.createNode(name).setMesh(document.createMesh(name).addPrimitive(primitive));
  document.getRoot().setDefaultScene(document.createScene(name).addChild(node));
  return { document, node, buffer, layout, vertices: n + layout.seamSource.length };
}

function buildMaterial(document: Document, look: ExportMaterial | undefined) {
  if (!look) return document.createMaterial('surface').setBaseColorFactor([0.8, 0.8, 0.8, 1]).setMetallicFactor(0).setRoughnessFactor(0.7);
  const material = document.createMaterial(look.name).setBaseColorFactor(look.baseColor).setMetallicFactor(0).setRoughnessFactor(0.8).setDoubleSided(true);
  if (look.baseColor[3] < 1) material.setAlphaMode('BLEND');
  if (look.image) material.setBaseColorTexture(document.createTexture(look.name).setImage(look.image.bytes).setMimeType(look.image.mimeType));
  return material;
}

async function write(_gltf: Library, document: Document, compressed = false): Promise<Uint8Array> {
  if (compressed) await compressDocument(document);
  return (await gltfIO({ meshoptEncoder: compressed })).writeBinary(document);
}

/**
 * The current deformed mesh alone, as GLB.
 * @param mesh       the mesh as read (faces, UVs)
 * @param positions  3N deformed positions, source vertex order
 */
export async function writePoseGlb(mesh: ParsedMesh, positions: ArrayLike<number>, options: PoseGlbOptions = {}): Promise<GlbResult> {
  const { source, compressed, material } = options;
  const gltf = await library();
  if (source && mesh.gltf) {
    setPoseInDocument(source, mesh, positions);
    return { bytes: await write(gltf, source, compressed), morphTargets: 0, vertices: mesh.gltf.fileVertexCount };
  }
  const built = buildMesh(gltf, mesh, positions, material);
  return { bytes: await write(gltf, built.document, compressed), morphTargets: 0, vertices: built.vertices };
}

/**
 * The animation as GLB (see the top of this file).
 * @throws RangeError when the keys and meshes do not match or there is no key
 */
export async function writeAnimationGlb(input: AnimationGlbInput): Promise<GlbResult> {
  const { mesh, keyMeshes, project, baked } = input;
  const { keys, settings } = project;
  if (keys.length === 0) throw new RangeError('the animation has no keys: add a key first (or export the pose)');
  if (keyMeshes.length !== keys.length) throw new RangeError(`${keyMeshes.length} key meshes for ${keys.length} keys`);
  // The morph targets: the keys (exact for coordinates linear in the cage) or baked samples.
  const targetMeshes = baked ? baked.meshes : keyMeshes;
  const targetTimes = baked ? baked.times : keys.map((k) => k.time);
  const K = targetMeshes.length;
  const n = mesh.positions.length / 3;
  const gltf = await library();
  if (input.source && mesh.gltf) {
    const targetKind = baked ? 'sample' : 'key';
    addAnimationToDocument({ document: input.source, mesh, targetMeshes, targetTimes, targetKind, settings, project, baked });
    return { bytes: await write(gltf, input.source, input.compressed), morphTargets: K, vertices: mesh.gltf.fileVertexCount };
  }
  const built = buildMesh(gltf, mesh, mesh.positions, input.material);
  const { document, node, buffer, layout } = built;
  const gltfMesh = node.getMesh()!;
  const primitive = gltfMesh.listPrimitives()[0];
  const base = layoutPositions(layout, n, mesh.positions); // float32, as stored
  const baseNormals = layoutNormals(mesh, layout, mesh.positions);

  targetMeshes.forEach((keyMesh, k) => {
    checkPositions(`${baked ? 'sample' : 'key'} ${k + 1}'s mesh`, keyMesh, n);
    const p = layoutPositions(layout, n, keyMesh);
    const normals = layoutNormals(mesh, layout, keyMesh);
    for (let i = 0; i < p.length; i++) { p[i] -= base[i]; normals[i] -= baseNormals[i]; }
    const target = document.createPrimitiveTarget(`${baked ? 'sample' : 'key'} ${k + 1}`)
      .setAttribute('POSITION', document.createAccessor().setType('VEC3').setArray(p).setBuffer(buffer))
      .setAttribute('NORMAL', document.createAccessor().setType('VEC3').setArray(normals).setBuffer(buffer));
    primitive.addTarget(target);
  });
  gltfMesh.setWeights(new Array<number>(K).fill(0));
  gltfMesh.setExtras({ targetNames: targetTimes.map((t, k) => `${baked ? 'sample' : 'key'} ${k + 1} (${t.toFixed(3)} s)`) });

  addWeightsAnimation(document, buffer, [node], targetTimes, settings, baked);

  document.getRoot().setExtras({ [PROJECT_EXTRAS_KEY]: projectToJson(project, { vertexCount: n, seamSource: layout.seamSource }) });
  return { bytes: await write(gltf, document, input.compressed), morphTargets: K, vertices: built.vertices };
}
