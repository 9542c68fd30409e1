// The dense mesh as drawn: one BufferGeometry whose positions and normals are rewritten in
// place each frame the cage moves (no per-frame allocation).
import * as THREE from 'three';
import { computeVertexNormals } from '../core/vertex_normals';

export class MeshView {
  readonly object: THREE.Mesh;
  readonly geometry = new THREE.BufferGeometry();
  private readonly positions: Float32Array;
  private readonly normals: Float32Array;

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
    const material = new THREE.MeshStandardMaterial({ color: 0xd9c9b0, roughness: 0.65, metalness: 0.0, side: THREE.DoubleSide });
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

  dispose(): void {
    this.geometry.dispose();
    (this.object.material as THREE.Material).dispose();
  }
}
