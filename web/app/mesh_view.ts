// The dense mesh as drawn: one BufferGeometry whose positions and normals are rewritten in
// place each frame the cage moves (no per-frame allocation), and optionally per-vertex
// colours for the influence view (influence.ts). With a HeapNormals (the scene's wasm core) a
// frame's normals and culling sphere come from one wasm pass over positions already in the heap;
// without one, from vertex_normals.ts and three.js.
import * as THREE from 'three';
import { computeVertexNormals } from '../core/vertex_normals';
import type { HeapNormals } from '../core/heap_normals';
import type { GpuFrames } from './gpu_frames';
import { influenceColors, type InfluenceRange } from './influence';

const PLAIN_COLOR = 0xd9c9b0;

export class MeshView {
  readonly object: THREE.Mesh;
  readonly geometry = new THREE.BufferGeometry();
  private readonly positions: Float32Array;
  private readonly normals: Float32Array;
  /** The GPU frames whose positions are drawn (flat-shaded), until the next CPU update. */
  private gpuShown: GpuFrames | null = null;
  /** Whether `positions` lags what the GPU drew (read back on demand). */
  private stale = false;
  private readonly cpuPositions: THREE.BufferAttribute;
  /** Influence values and colours, allocated on first use and reused. */
  private influence: { values: Float32Array; colors: Float32Array } | null = null;

  constructor(
    positions: Float32Array,
    private readonly triangles: Uint32Array,
    private readonly heapNormals: HeapNormals | null = null,
  ) {
    this.positions = positions.slice();
    this.normals = new Float32Array(positions.length);
    this.cpuPositions = new THREE.BufferAttribute(this.positions, 3).setUsage(THREE.DynamicDrawUsage);
    this.geometry.setAttribute('position', this.cpuPositions);
    this.geometry.setAttribute('normal', new THREE.BufferAttribute(this.normals, 3).setUsage(THREE.DynamicDrawUsage));
    this.geometry.setIndex(new THREE.BufferAttribute(triangles, 1));
    computeVertexNormals(this.positions, this.triangles, this.normals);
    this.geometry.computeBoundingSphere();
    const material = new THREE.MeshStandardMaterial({ color: PLAIN_COLOR, roughness: 0.65, metalness: 0.0, side: THREE.DoubleSide });
    this.object = new THREE.Mesh(this.geometry, material);
  }

  /** Current positions (#V×3, file order; read back from the GPU when it drew them). Do not modify. */
  get current(): Float32Array {
    if (this.stale) {
      this.gpuShown!.readBack(this.positions);
      this.stale = false;
    }
    return this.positions;
  }

  /** Draws the positions the GPU frames just wrote (no copy here; `current` reads them back when asked). */
  showGpuFrame(frames: GpuFrames): void {
    this.stale = true;
    if (this.gpuShown === frames) return;
    this.gpuShown = frames;
    // three.js draws a GLBufferAttribute like any attribute; its types only list the CPU kinds.
    this.geometry.setAttribute('position', frames.attribute as unknown as THREE.BufferAttribute);
    this.object.frustumCulled = false; // no bounds known on this side
    this.setFlatShading(true);
  }

  update(positions: Float32Array): void {
    if (this.gpuShown) {
      this.gpuShown = null;
      this.stale = false;
      this.geometry.setAttribute('position', this.cpuPositions);
      this.object.frustumCulled = true;
      this.setFlatShading(false);
    }
    this.positions.set(positions);
    if (this.heapNormals) {
      const { normals, bounds } = this.heapNormals.compute(positions);
      this.normals.set(normals);
      // The box's circumscribed sphere: looser than three.js's, but it only culls.
      const sphere = this.geometry.boundingSphere!;
      sphere.center.set((bounds[0] + bounds[3]) / 2, (bounds[1] + bounds[4]) / 2, (bounds[2] + bounds[5]) / 2);
      sphere.radius = Math.sqrt((bounds[3] - bounds[0]) ** 2 + (bounds[4] - bounds[1]) ** 2 + (bounds[5] - bounds[2]) ** 2) / 2;
    } else {
      computeVertexNormals(this.positions, this.triangles, this.normals);
      this.geometry.computeBoundingSphere();
    }
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.attributes.normal.needsUpdate = true;
  }

  /** The per-vertex values the influence view shows (N), to be filled and then shown. */
  influenceValues(): Float32Array {
    if (!this.influence) {
      const n = this.positions.length / 3;
      this.influence = { values: new Float32Array(n), colors: new Float32Array(3 * n) };
      this.geometry.setAttribute('color', new THREE.BufferAttribute(this.influence.colors, 3).setUsage(THREE.DynamicDrawUsage));
    }
    return this.influence.values;
  }

  /** Colours the mesh by influenceValues(); returns their range. */
  showInfluence(): InfluenceRange {
    const values = this.influenceValues();
    const range = influenceColors(values, this.influence!.colors);
    this.geometry.attributes.color.needsUpdate = true;
    this.setVertexColors(true);
    return range;
  }

  hideInfluence(): void {
    this.setVertexColors(false);
  }

  /** The colours shown (N×3 linear RGB), or null when the influence view is off. */
  get colors(): Float32Array | null {
    return (this.object.material as THREE.MeshStandardMaterial).vertexColors && this.influence ? this.influence.colors : null;
  }

  private setFlatShading(on: boolean): void {
    const material = this.object.material as THREE.MeshStandardMaterial;
    material.flatShading = on;
    material.needsUpdate = true;
  }

  private setVertexColors(on: boolean): void {
    const material = this.object.material as THREE.MeshStandardMaterial;
    if (material.vertexColors === on) return;
    material.vertexColors = on;
    material.color.set(on ? 0xffffff : PLAIN_COLOR);
    material.needsUpdate = true;
  }

  dispose(): void {
    this.heapNormals?.dispose();
    this.geometry.dispose();
    (this.object.material as THREE.Material).dispose();
  }
}
