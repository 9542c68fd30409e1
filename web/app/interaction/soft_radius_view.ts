// The soft-selection radius drawn while an edit uses it: a circle of that radius about the
// pivot, facing the camera (so it reads as the sphere's outline from any view).
import * as THREE from 'three';

const SEGMENTS = 64;

export class SoftRadiusView {
  readonly object: THREE.LineLoop;

  constructor(private readonly camera: THREE.Camera) {
    const points = new Float32Array(3 * SEGMENTS);
    for (let i = 0; i < SEGMENTS; i++) {
      const a = (2 * Math.PI * i) / SEGMENTS;
      points[3 * i] = Math.cos(a);
      points[3 * i + 1] = Math.sin(a);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
    this.object = new THREE.LineLoop(geometry, new THREE.LineBasicMaterial({ color: 0xffe066, transparent: true, opacity: 0.9, depthTest: false }));
    this.object.renderOrder = 10;
    this.object.visible = false;
    this.object.name = 'soft-radius';
  }

  /** Shows the circle of `radius` about `centre`, or hides it (centre null or radius 0). */
  show(centre: ArrayLike<number> | null, radius: number): void {
    const o = this.object;
    o.visible = centre !== null && radius > 0;
    if (!o.visible || !centre) return;
    o.position.set(centre[0], centre[1], centre[2]);
    o.scale.setScalar(radius);
    o.quaternion.copy(this.camera.quaternion);
  }

  dispose(): void {
    this.object.removeFromParent();
    this.object.geometry.dispose();
    (this.object.material as THREE.Material).dispose();
  }
}
