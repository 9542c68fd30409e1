// The dense mesh as drawn: one BufferGeometry whose positions and normals are rewritten in
// place each frame the cage moves (no per-frame allocation), and optionally per-vertex
// colours for the influence view (influence.ts).
import * as THREE from 'three';
import { computeVertexNormals } from '../core/vertex_normals';
import { influenceColors, type InfluenceRange } from './influence';

const PLAIN_COLOR = 0xd9c9b0;

export class MeshView {
  readonly object: THREE.Mesh;
  readonly geometry = new THREE.BufferGeometry();
  private readonly positions: Float32Array;
  private readonly normals: Float32Array;
  /** Influence values and colours, allocated on first use and reused. */
  private influence: { values: Float32Array; colors: Float32Array } | null = null;

  constructor(
    positions: Float32Array,
    private readonly triangles: Uint32Array,
  ) {
    this.positions = positions.slice();
    this.normals = new Float32Array(positions.length);
    this.geometry.setAttribute('position', new THREE.BufferAttribute(this.positions, 3).setUsage(THREE.DynamicDrawUsage));
    this.geometry.setAttribute('normal', new THREE.BufferAttribute(this.normals, 3).setUsage(THREE.DynamicDrawUsage));
    this.geometry.setIndex(new THREE.BufferAttribute(triangles, 1));
    computeVertexNormals(this.positions, this.triangles, this.normals);
    this.geometry.computeBoundingSphere();
    const material = new THREE.MeshStandardMaterial({ color: PLAIN_COLOR, roughness: 0.65, metalness: 0.0, side: THREE.DoubleSide });
    this.object = new THREE.Mesh(this.geometry, material);
  }

  /** Current positions (#V×3, file order). Do not modify. */
  get current(): Float32Array {
    return this.positions;
  }

  update(positions: Float32Array): void {
    this.positions.set(positions);
    computeVertexNormals(this.positions, this.triangles, this.normals);
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.attributes.normal.needsUpdate = true;
    this.geometry.computeBoundingSphere();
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

  private setVertexColors(on: boolean): void {
    const material = this.object.material as THREE.MeshStandardMaterial;
    if (material.vertexColors === on) return;
    material.vertexColors = on;
    material.color.set(on ? 0xffffff : PLAIN_COLOR);
    material.needsUpdate = true;
  }

  dispose(): void {
    this.geometry.dispose();
    (this.object.material as THREE.Material).dispose();
  }
}
