// The mesh vertices outside the edited cage (the live check), drawn as red points over the mesh.
import * as THREE from 'three';

export class OutsidePoints {
  readonly object: THREE.Points;
  private readonly geometry = new THREE.BufferGeometry();

  constructor(private readonly meshRest: Float32Array) {
    this.object = new THREE.Points(this.geometry, new THREE.PointsMaterial({ color: 0xff3030, size: 4, sizeAttenuation: false, depthTest: false }));
    this.object.renderOrder = 6;
    this.object.visible = false;
  }

  /** Shows these mesh vertices (indices into the rest mesh). */
  show(vertices: Int32Array): void {
    const positions = new Float32Array(3 * vertices.length);
    for (let i = 0; i < vertices.length; i++) for (let k = 0; k < 3; k++) positions[3 * i + k] = this.meshRest[3 * vertices[i] + k];
    this.geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    this.geometry.computeBoundingSphere();
    this.object.visible = vertices.length > 0;
  }

  dispose(): void {
    this.geometry.dispose();
    (this.object.material as THREE.Material).dispose();
  }
}
