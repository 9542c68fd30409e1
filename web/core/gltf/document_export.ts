// Export into the user's own glTF: the document that was opened (read again from the file's
// bytes by readGltfDocument, so materials, textures and images byte for byte, samplers,
// extensions, node names and hierarchy, cameras, lights, skins, extras, other meshes and scenes
// are all as gltf-transform read them) gets only what the app made:
// - animation: every primitive of each deformed mesh gets the same morph targets in the same
//   order (one per key, or per baked sample), the node a 'weights' channel of one new animation
//   (weights_animation.ts), the mesh `weights` (zeros) and `extras.targetNames`, the root
//   `extras.cagedeform` (project_data.ts);
// - pose: each deformed primitive's POSITION (and NORMAL) replaced by the deformed ones.
// Targets live in the primitive's own space and vertex order: with M the node's world matrix
// (L its linear part) and p / p' the merged rest / deformed positions (world space, from the
// app), the target of file vertex j is L⁻¹ (p'_v − p_v) where v = mergedVertex(j), so a player
// computing M (x_j + Σ w_k d_kj) shows p' exactly (up to float32). Normals (only where the file
// has NORMAL): the change of the app's smooth normals, mapped by the normal rule n_local ∝ Lᵀ n.
// Earlier morph targets of a deformed primitive, and 'weights' channels on its node, are removed
// (they would not match the new targets' count); all other animations stay (morph targets apply
// before skinning, so skins keep working).
import type { Accessor, Document, Mesh, Node, Primitive } from '@gltf-transform/core';
import { mergedVertex, type GltfLayout, type GltfPart, type ParsedMesh } from '../mesh_types';
import { computeVertexNormals } from '../vertex_normals';
import type { AnimationSettings } from '../animation/key_track';
import type { BakedSamples } from './bake';
import { PROJECT_EXTRAS_KEY, projectToJson, type ProjectData } from './project_data';
import { addWeightsAnimation } from './weights_animation';

/** A deformed primitive with its node's matrices. */
interface Target {
  part: GltfPart;
  node: Node;
  mesh: Mesh;
  primitive: Primitive;
  /** L⁻¹ and Lᵀ (row-major 3×3). */
  inverse: number[];
  transpose: number[];
}

/** Row-major 3×3 inverse of the linear part of a column-major 4×4 matrix. */
function inverse3(m: ArrayLike<number>): number[] {
  // L's rows: [a b c; d e f; g h i]
  const a = m[0], b = m[4], c = m[8], d = m[1], e = m[5], f = m[9], g = m[2], h = m[6], i = m[10];
  const A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const det = a * A + b * B + c * C;
  if (!Number.isFinite(det) || det === 0) throw new RangeError('a deformed mesh node has a singular transform');
  return [A / det, -(b * i - c * h) / det, (b * f - c * e) / det, B / det, (a * i - c * g) / det, -(a * f - c * d) / det, C / det, -(a * h - b * g) / det, (a * e - b * d) / det];
}

/** The deformed primitives: every part, once per (mesh, primitive) (an instanced mesh gets its first node's targets). */
function deformedTargets(document: Document, layout: GltfLayout): Target[] {
  const root = document.getRoot();
  const nodes = root.listNodes(), meshes = root.listMeshes();
  const seen = new Set<string>();
  const out: Target[] = [];
  for (const part of layout.parts) {
    const key = `${part.mesh}/${part.primitive}`;
    if (seen.has(key)) continue;
    seen.add(key);
    const node = nodes[part.node], mesh = meshes[part.mesh];
    const primitive = mesh?.listPrimitives()[part.primitive];
    if (!node || !primitive || node.getMesh() !== mesh || primitive.getAttribute('POSITION')?.getCount() !== part.vertexCount) {
      throw new RangeError(`the file no longer matches the mesh shown (primitive ${part.primitive} of mesh ${part.mesh})`);
    }
    const m = node.getWorldMatrix();
    out.push({ part, node, mesh, primitive, inverse: inverse3(m), transpose: [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]] });
  }
  return out;
}

/** Disposes an accessor nothing else uses. */
function disposeUnused(accessor: Accessor | null): void {
  if (accessor && accessor.listParents().every((p) => p.propertyType === 'Root')) accessor.dispose();
}

/** Removes the deformed primitives' targets, their meshes' weights and 'weights' channels on their nodes. */
function stripMorphs(document: Document, targets: readonly Target[]): void {
  for (const { primitive, mesh, node } of targets) {
    for (const target of primitive.listTargets()) {
      primitive.removeTarget(target);
      const attributes = target.listAttributes();
      target.dispose();
      attributes.forEach(disposeUnused);
    }
    mesh.setWeights([]);
    node.setWeights([]);
  }
  const nodes = new Set(targets.map((t) => t.node));
  for (const animation of document.getRoot().listAnimations()) {
    for (const channel of animation.listChannels()) {
      const node = channel.getTargetNode();
      if (channel.getTargetPath() !== 'weights' || !node || !nodes.has(node)) continue;
      const sampler = channel.getSampler();
      channel.dispose();
      if (sampler && sampler.listParents().every((p) => p.propertyType !== 'AnimationChannel')) {
        const input = sampler.getInput(), output = sampler.getOutput();
        sampler.dispose();
        disposeUnused(input);
        disposeUnused(output);
      }
    }
    if (animation.listChannels().length === 0) animation.dispose();
  }
}

/** Local-space differences (world − rest of the merged vertices, mapped by `matrix`) for one part. */
function localDelta(t: Target, layout: GltfLayout, world: ArrayLike<number>, rest: ArrayLike<number>, matrix: number[], unit: boolean): Float32Array {
  const n = t.part.vertexCount;
  const out = new Float32Array(3 * n);
  const M = matrix;
  const a = [0, 0, 0], b = [0, 0, 0];
  const map = (src: ArrayLike<number>, v: number, o: number[]) => {
    const x = src[3 * v], y = src[3 * v + 1], z = src[3 * v + 2];
    o[0] = M[0] * x + M[1] * y + M[2] * z; o[1] = M[3] * x + M[4] * y + M[5] * z; o[2] = M[6] * x + M[7] * y + M[8] * z;
    if (unit) { const l = Math.hypot(o[0], o[1], o[2]) || 1; o[0] /= l; o[1] /= l; o[2] /= l; }
  };
  for (let j = 0; j < n; j++) {
    const v = mergedVertex(layout, t.part.firstVertex + j);
    if (unit) {
      map(world, v, a); map(rest, v, b);
      for (let c = 0; c < 3; c++) out[3 * j + c] = a[c] - b[c];
    } else {
      for (let c = 0; c < 3; c++) a[c] = world[3 * v + c] - rest[3 * v + c];
      map(a, 0, b);
      out.set(b, 3 * j);
    }
  }
  return out;
}

function smoothNormals(mesh: ParsedMesh, positions: ArrayLike<number>): Float32Array {
  const normals = new Float32Array(mesh.positions.length);
  computeVertexNormals(positions, mesh.triangles, normals);
  return normals;
}

function checkPositions(what: string, p: ArrayLike<number>, n: number): void {
  if (p.length !== 3 * n) throw new RangeError(`${what} has ${p.length / 3} vertices, the mesh ${n}`);
  for (let i = 0; i < p.length; i++) if (!Number.isFinite(p[i])) throw new RangeError(`${what}: vertex ${Math.floor(i / 3) + 1} is not finite`);
}

export interface DocumentAnimationInput {
  /** The opened file's document (modified in place). */
  document: Document;
  /** The mesh as read from that file (its `gltf` layout, rest positions and triangles). */
  mesh: ParsedMesh;
  /** The morph targets' meshes (3N numbers, merged order) and their times. */
  targetMeshes: readonly ArrayLike<number>[];
  targetTimes: readonly number[];
  /** Target names' stem: 'key' or 'sample'. */
  targetKind: string;
  settings: AnimationSettings;
  project: ProjectData;
  baked?: BakedSamples;
}

/** Adds the animation to the document (see the top of this file); returns the number of morph targets. */
export function addAnimationToDocument(input: DocumentAnimationInput): number {
  const { document, mesh, targetMeshes, targetTimes, targetKind, settings, project, baked } = input;
  const layout = mesh.gltf;
  if (!layout) throw new RangeError(`${mesh.name} was not read from a glTF file`);
  const n = mesh.positions.length / 3;
  const targets = deformedTargets(document, layout);
  stripMorphs(document, targets);
  const root = document.getRoot();
  const buffer = root.listBuffers()[0] ?? document.createBuffer();
  const restNormals = smoothNormals(mesh, mesh.positions);
  const names = targetTimes.map((t, k) => `${targetKind} ${k + 1} (${t.toFixed(3)} s)`);
  targetMeshes.forEach((keyMesh, k) => {
    checkPositions(`${targetKind} ${k + 1}'s mesh`, keyMesh, n);
    const normals = smoothNormals(mesh, keyMesh);
    for (const t of targets) {
      const target = document.createPrimitiveTarget(names[k])
        .setAttribute('POSITION', document.createAccessor().setType('VEC3').setArray(localDelta(t, layout, keyMesh, mesh.positions, t.inverse, false)).setBuffer(buffer));
      if (t.primitive.getAttribute('NORMAL')) {
        target.setAttribute('NORMAL', document.createAccessor().setType('VEC3').setArray(localDelta(t, layout, normals, restNormals, t.transpose, true)).setBuffer(buffer));
      }
      t.primitive.addTarget(target);
    }
  });
  const animatedNodes = [...new Set(targets.map((t) => t.node))];
  for (const gltfMesh of new Set(targets.map((t) => t.mesh))) {
    gltfMesh.setWeights(new Array<number>(targetMeshes.length).fill(0));
    gltfMesh.setExtras({ ...(gltfMesh.getExtras() as object), targetNames: names });
  }
  addWeightsAnimation(document, buffer, animatedNodes, targetTimes, settings, baked);
  const vertices = layout.seam ?? { vertexCount: layout.fileVertexCount, seamSource: new Int32Array(0) };
  root.setExtras({ ...(root.getExtras() as object), [PROJECT_EXTRAS_KEY]: projectToJson(project, vertices) });
  return targetMeshes.length;
}

/** Replaces the deformed primitives' positions (and normals) by the pose `positions` (3N, merged order). */
export function setPoseInDocument(document: Document, mesh: ParsedMesh, positions: ArrayLike<number>): void {
  const layout = mesh.gltf;
  if (!layout) throw new RangeError(`${mesh.name} was not read from a glTF file`);
  checkPositions('the pose', positions, mesh.positions.length / 3);
  const targets = deformedTargets(document, layout);
  stripMorphs(document, targets);
  const buffer = document.getRoot().listBuffers()[0] ?? document.createBuffer();
  const restNormals = smoothNormals(mesh, mesh.positions), normals = smoothNormals(mesh, positions);
  const p = [0, 0, 0];
  for (const t of targets) {
    const old = t.primitive.getAttribute('POSITION')!;
    const delta = localDelta(t, layout, positions, mesh.positions, t.inverse, false);
    const local = new Float32Array(delta.length);
    for (let j = 0; j < t.part.vertexCount; j++) {
      old.getElement(j, p);
      for (let c = 0; c < 3; c++) local[3 * j + c] = p[c] + delta[3 * j + c];
    }
    t.primitive.setAttribute('POSITION', document.createAccessor().setType('VEC3').setArray(local).setBuffer(buffer));
    disposeUnused(old);
    const oldNormal = t.primitive.getAttribute('NORMAL');
    if (!oldNormal) continue;
    const dn = localDelta(t, layout, normals, restNormals, t.transpose, true);
    const out = new Float32Array(dn.length);
    for (let j = 0; j < t.part.vertexCount; j++) {
      oldNormal.getElement(j, p);
      const x = p[0] + dn[3 * j], y = p[1] + dn[3 * j + 1], z = p[2] + dn[3 * j + 2];
      const l = Math.hypot(x, y, z) || 1;
      out[3 * j] = x / l; out[3 * j + 1] = y / l; out[3 * j + 2] = z / l;
    }
    t.primitive.setAttribute('NORMAL', document.createAccessor().setType('VEC3').setArray(out).setBuffer(buffer));
    disposeUnused(oldNormal);
  }
}
