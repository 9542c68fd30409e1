// The dense mesh as drawn: one BufferGeometry whose positions and normals are rewritten in
// place each frame the cage moves (no per-frame allocation). Its look (mesh_look.ts): the
// asset's materials, one draw group per part, with its texture coordinates and vertex colours;
// or the UV checker; or the influence view's per-vertex colours (influence.ts). Materials come
// from materials.ts. When the look splits vertices for the view (UV seams), the view's extra
// vertices copy their source vertex's position and normal each update. With a HeapNormals (the
// scene's wasm core) a frame's normals come from one wasm pass over positions
// already in the heap (and the mesh is not culled, so no sphere is kept per frame); without one,
// from vertex_normals.ts and three.js's bounding sphere. When the GPU evaluated
// the frame (gpu_frames.ts), its positions and normals (seam copies included) are drawn from the
// GPU's buffers, and the first N read back only on demand.
import * as THREE from 'three';
import { computeVertexNormals } from '../core/vertex_normals';
import type { HeapNormals } from '../core/heap_normals';
import type { GpuFrames } from './gpu_frames';
import { influenceColors, type InfluenceRange } from './influence';
import type { MeshLook } from './mesh_look';
import { assetMaterial, checkerMaterial, disposeMaterial, influenceMaterial, plainMaterial, type MeshLookMode } from './materials';

/** What the GPU frames' geometry takes from the CPU's: all but the positions and normals. */
const SHARED_ATTRIBUTES = ['uv', 'color'] as const;

export class MeshView {
  readonly object: THREE.Mesh;
  readonly geometry = new THREE.BufferGeometry();
  /** The mesh's N vertices (the first N of the view's when it splits). */
  private readonly positions: Float32Array;
  private readonly normals: Float32Array;
  private readonly viewPositions: Float32Array;
  private readonly viewNormals: Float32Array;
  private readonly split: Int32Array | null;
  /** The GPU frames whose positions and normals are drawn, until the next CPU update. */
  private gpuShown: GpuFrames | null = null;
  /** Whether `positions` (and `normals`) lag what the GPU drew (read back on demand, each when asked for). */
  private stale = false;
  private staleNormals = false;
  /** The geometry drawn while GPU frames show: the GPU's positions, the CPU's index, groups and other attributes. */
  private gpuGeometry: { frames: GpuFrames; geometry: THREE.BufferGeometry } | null = null;
  private readonly cpuPositions: THREE.BufferAttribute;
  /** Influence values and colours, allocated on first use and reused. */
  private influence: { values: Float32Array; colors: Float32Array; meshColors: Float32Array; attribute: THREE.BufferAttribute } | null = null;
  private readonly assetMaterials: THREE.Material | THREE.Material[];
  private readonly assetColor: THREE.BufferAttribute | null;
  private checker: THREE.Material | null = null;
  private influenceLook: THREE.Material | null = null;
  private checkerOn = false;
  private influenceOn = false;

  constructor(
    positions: Float32Array,
    private readonly triangles: Uint32Array,
    private readonly look: MeshLook | null = null,
    private readonly heapNormals: HeapNormals | null = null,
  ) {
    const n = positions.length / 3;
    this.split = look?.split?.source ?? null;
    const viewCount = n + (this.split?.length ?? 0);
    this.viewPositions = new Float32Array(3 * viewCount);
    this.viewNormals = new Float32Array(3 * viewCount);
    this.positions = this.viewPositions.subarray(0, 3 * n);
    this.normals = this.viewNormals.subarray(0, 3 * n);
    this.positions.set(positions);
    this.cpuPositions = new THREE.BufferAttribute(this.viewPositions, 3).setUsage(THREE.DynamicDrawUsage);
    this.geometry.setAttribute('position', this.cpuPositions);
    this.geometry.setAttribute('normal', new THREE.BufferAttribute(this.viewNormals, 3).setUsage(THREE.DynamicDrawUsage));
    this.geometry.setIndex(new THREE.BufferAttribute(look?.split?.triangles ?? triangles, 1));
    if (look?.uv) this.geometry.setAttribute('uv', new THREE.BufferAttribute(look.uv, 2));
    this.assetColor = look?.color ? new THREE.BufferAttribute(look.color, 4) : null;
    if (this.assetColor) this.geometry.setAttribute('color', this.assetColor);
    this.assetMaterials = this.makeAssetMaterials();
    // As update() computes them: in wasm where the heap holds the normals' blocks, without a
    // culling sphere (1M vertices in Node: 81 ms against the script's 206 + 97 ms with its
    // sphere, docs/performance.md; the largest cost of showing a bound scene).
    if (heapNormals) this.normals.set(heapNormals.compute(this.positions).normals);
    else computeVertexNormals(this.positions, this.triangles, this.normals);
    this.copySplit();
    if (!heapNormals) this.geometry.computeBoundingSphere();
    this.object = new THREE.Mesh(this.geometry, this.assetMaterials);
    // One mesh, framed in the view: culling it saves nothing, and its sphere would be one more
    // thing to keep per frame (picking has its own tree, interaction/lazy_bvh.ts).
    this.object.frustumCulled = heapNormals === null;
  }

  /** One material per part (draw groups), or the plain material. */
  private makeAssetMaterials(): THREE.Material | THREE.Material[] {
    const parts = this.look?.parts ?? [];
    if (parts.length === 0 || parts.every((p) => !p.material)) return plainMaterial();
    return parts.map((part, i) => {
      this.geometry.addGroup(3 * part.firstTriangle, 3 * part.triangleCount, i);
      return part.material ? assetMaterial(part.material, part.vertexColors) : plainMaterial();
    });
  }

  /** Current positions (#V×3, file order; read back from the GPU when it drew them). Do not modify. */
  get current(): Float32Array {
    this.readBack();
    return this.positions;
  }

  /**
   * After GPU frames: copies what the GPU drew into `geometry`'s positions (which picking's tree
   * reads; their version moves so it refits). Nothing to do otherwise.
   */
  readBack(): void {
    if (!this.stale) return;
    this.gpuShown!.readBack(this.positions);
    this.copySplit(); // the seam copies, for picking's tree over the view
    this.stale = false;
    this.cpuPositions.needsUpdate = true;
  }

  /** Current unit normals (#V×3, file order; read back from the GPU when it drew them). Do not modify. */
  get currentNormals(): Float32Array {
    if (this.staleNormals) this.gpuShown!.readBackNormals(this.normals);
    this.staleNormals = false;
    return this.normals;
  }

  /** The mesh's own triangles (N vertices, before any seam split): GPU frames compute normals over them. */
  get meshTriangles(): Uint32Array {
    return this.triangles;
  }

  /** The view's seam copies' source vertices (copy i is view vertex N + i), null without: GPU frames evaluate them too. */
  get seamSources(): Int32Array | null {
    return this.split;
  }

  /** Draws the positions the GPU frames just wrote (no copy here; `current` reads them back when asked). */
  showGpuFrame(frames: GpuFrames): void {
    this.stale = this.staleNormals = true;
    // A geometry of its own, made once per GPU frames and kept (disposing it would delete the
    // buffers it shares): `geometry` keeps the CPU's positions, which picking builds on.
    if (this.gpuGeometry?.frames !== frames) {
      const made = new THREE.BufferGeometry();
      made.setIndex(this.geometry.index);
      // three.js draws a GLBufferAttribute like any attribute; its types only list the CPU kinds.
      made.setAttribute('position', frames.attribute as unknown as THREE.BufferAttribute);
      made.setAttribute('normal', frames.normalAttribute as unknown as THREE.BufferAttribute);
      for (const group of this.geometry.groups) made.addGroup(group.start, group.count, group.materialIndex);
      this.gpuGeometry = { frames, geometry: made };
    }
    // The look's attributes as they are now (the influence view may have changed the colours).
    const drawn = this.gpuGeometry.geometry;
    // An index loop: for…of makes an iterator per frame while V8 runs this code unoptimized.
    for (let a = 0; a < SHARED_ATTRIBUTES.length; a++) {
      const name = SHARED_ATTRIBUTES[a];
      const attribute = this.geometry.getAttribute(name);
      if (attribute) drawn.setAttribute(name, attribute);
      else if (drawn.getAttribute(name)) drawn.deleteAttribute(name);
    }
    if (this.gpuShown === frames) return;
    this.gpuShown = frames;
    this.object.geometry = drawn;
    this.object.frustumCulled = false; // no bounds known on this side
  }

  /** Whether the mesh has texture coordinates (the UV checker shows them). */
  get hasUv(): boolean {
    return this.geometry.getAttribute('uv') !== undefined;
  }

  update(positions: Float32Array): void {
    if (this.gpuShown) {
      this.gpuShown = null;
      this.stale = this.staleNormals = false;
      this.object.geometry = this.geometry;
      this.object.frustumCulled = this.heapNormals === null;
    }
    this.positions.set(positions);
    if (this.heapNormals) {
      // No culling sphere is kept then (the object is never culled, see the constructor): the
      // few float operations it takes box doubles each frame while V8 runs this code unoptimized.
      this.normals.set(this.heapNormals.compute(positions).normals);
    } else {
      computeVertexNormals(this.positions, this.triangles, this.normals);
    }
    this.copySplit();
    if (!this.heapNormals) this.geometry.computeBoundingSphere();
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.attributes.normal.needsUpdate = true;
  }

  /** The view's seam copies take their source vertex's position and normal. */
  private copySplit(): void {
    const split = this.split;
    if (!split) return;
    const n = this.positions.length / 3, p = this.viewPositions, q = this.viewNormals;
    // copyWithin copies inside the engine: element loops box doubles while V8 has not yet
    // optimized this code (it runs once per frame), which the playback allocation test sees.
    for (let i = 0; i < split.length; i++) {
      const s = 3 * split[i], d = 3 * (n + i);
      p.copyWithin(d, s, s + 3);
      q.copyWithin(d, s, s + 3);
    }
  }

  /** The per-vertex values the influence view shows (N), to be filled and then shown. */
  influenceValues(): Float32Array {
    if (!this.influence) {
      const n = this.positions.length / 3;
      const colors = new Float32Array(this.viewPositions.length);
      this.influence = { values: new Float32Array(n), colors, meshColors: colors.subarray(0, 3 * n), attribute: new THREE.BufferAttribute(colors, 3).setUsage(THREE.DynamicDrawUsage) };
    }
    return this.influence.values;
  }

  /** Colours the mesh by influenceValues(); returns their range. */
  showInfluence(): InfluenceRange {
    const values = this.influenceValues();
    const { colors, meshColors, attribute } = this.influence!;
    const n = values.length;
    const range = influenceColors(values, meshColors);
    const split = this.split;
    if (split) for (let i = 0; i < split.length; i++) colors.copyWithin(3 * (n + i), 3 * split[i], 3 * split[i] + 3);
    attribute.needsUpdate = true;
    this.influenceOn = true;
    this.applyLook();
    return range;
  }

  hideInfluence(): void {
    this.influenceOn = false;
    this.applyLook();
  }

  /** The UV checker instead of the asset's materials (the influence view stays on top). */
  showChecker(on: boolean): void {
    this.checkerOn = on;
    this.applyLook();
  }

  /** What is shown now. */
  get mode(): MeshLookMode {
    return this.influenceOn ? 'influence' : this.checkerOn ? 'checker' : 'asset';
  }

  private applyLook(): void {
    const mode = this.mode;
    const color = mode === 'influence' ? this.influence!.attribute : this.assetColor;
    if (color) this.geometry.setAttribute('color', color);
    else this.geometry.deleteAttribute('color');
    if (mode === 'influence') this.object.material = this.influenceLook ??= influenceMaterial();
    else if (mode === 'checker') this.object.material = this.checker ??= checkerMaterial();
    else this.object.material = this.assetMaterials;
  }

  /** The colours shown (N×3 linear RGB), or null when the influence view is off. */
  get colors(): Float32Array | null {
    return this.influenceOn && this.influence ? this.influence.meshColors : null;
  }

  dispose(): void {
    this.heapNormals?.dispose();
    this.geometry.dispose();
    for (const m of Array.isArray(this.assetMaterials) ? this.assetMaterials : [this.assetMaterials]) m.dispose();
    if (this.checker) disposeMaterial(this.checker);
    this.influenceLook?.dispose();
  }
}
