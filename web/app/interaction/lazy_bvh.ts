// A three-mesh-bvh tree over a geometry whose positions are rewritten in place (the deformed
// mesh, the posed cage). It is built once, then refitted only when a pick needs it and the
// positions changed since (BufferAttribute.version counts the rewrites), so dragging costs nothing
// here and a click costs at most one refit. After a refit the tree is still exact, only its
// boxes may be looser than a fresh build's.
import * as THREE from 'three';
import { MeshBVH } from 'three-mesh-bvh';

export class LazyBvh {
  private readonly geometry = new THREE.BufferGeometry();
  private readonly position: THREE.BufferAttribute;
  private bvh: MeshBVH | null = null;
  private version = -1;
  /** Milliseconds of the last build or refit (for the status line and benchmarks). */
  lastUpdateMs = 0;

  /** @param source  geometry with an index; its position attribute is shared, its index copied
   *  (the BVH build reorders triangles in place, which must not disturb what is drawn) */
  constructor(source: THREE.BufferGeometry) {
    this.position = source.getAttribute('position') as THREE.BufferAttribute;
    this.geometry.setAttribute('position', this.position);
    const index = source.getIndex();
    if (!index) throw new Error('LazyBvh needs an indexed geometry');
    this.geometry.setIndex(new THREE.BufferAttribute(Uint32Array.from(index.array as ArrayLike<number>), 1));
  }

  /** True when a pick would first have to build or refit. */
  get stale(): boolean {
    return this.bvh === null || this.version !== this.position.version;
  }

  /** Builds or refits now if the positions changed (call when idle to keep clicks fast). */
  update(): void {
    if (!this.stale) return;
    const start = performance.now();
    if (!this.bvh) {
      this.bvh = new MeshBVH(this.geometry, { indirect: false });
    } else {
      this.bvh.refit();
    }
    this.version = this.position.version;
    this.lastUpdateMs = performance.now() - start;
  }

  /** First hit along the ray within [near, far] (both sides of every triangle), or null. */
  raycastFirst(ray: THREE.Ray, near = 0, far = Infinity): THREE.Intersection | null {
    this.update();
    return this.bvh!.raycastFirst(ray, THREE.DoubleSide, near, far);
  }

  /** Drops the tree (the geometry here is never drawn, so there is nothing on the GPU). */
  dispose(): void {
    this.bvh = null;
  }
}
