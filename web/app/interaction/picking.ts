// What is under the pointer: the displayed (deformed) mesh, the posed cage, and the cage vertex
// markers. Rays are cast through BVHs that follow the deformation lazily (see lazy_bvh.ts), so a
// click on a 200k-triangle mesh costs a few microseconds once the tree is up to date.
//
// A press picks, in this order: a visible cage vertex marker within `radius` pixels of the
// pointer (the one nearest on screen), else the nearest mesh hit, else the nearest cage-face
// hit. The pick's cage vertex is the marker, or the cage vertex nearest to the hit point.
//
// Hover and drag moves call ray(), projectCage() and nearestMarker() per pointer event: those
// reuse the picker's own ray, projection buffers and canvas rectangle (refreshed when the canvas
// is resized or the page scrolls), so they allocate nothing.
import * as THREE from 'three';
import { LazyBvh } from './lazy_bvh';
import { verticesNear, type ScreenPoints } from './box_selection';
import { nearestVertex, type Vec3 } from './joint_group_selection';

export interface Pick {
  /** The 3D point: the marker's vertex position, or the ray hit. */
  point: Vec3;
  /** Cage vertex: the marker, or the one nearest to `point`. */
  vertex: number;
  on: 'marker' | 'mesh' | 'cage';
}

export interface PickSources {
  camera: THREE.Camera;
  canvas: HTMLElement;
  meshGeometry: THREE.BufferGeometry;
  cageGeometry: THREE.BufferGeometry;
  /** Displayed cage positions, #C×3. */
  cagePositions: () => Float64Array;
  /** Whether the cage (faces and markers) is shown; a hidden cage is not pickable. */
  cageVisible: () => boolean;
}

/** Default pick radius around a vertex marker, in CSS pixels. */
export const MARKER_RADIUS_PX = 10;

export class Picker {
  readonly mesh: LazyBvh;
  readonly cage: LazyBvh;
  private readonly raycaster = new THREE.Raycaster();
  private readonly ndc = new THREE.Vector2();
  private readonly scratch = new THREE.Vector3();
  private projected: ScreenPoints = { xy: new Float64Array(0), visible: new Uint8Array(0) };
  private rect: DOMRect | null = null;
  private readonly forgetRect = () => (this.rect = null);
  /** Absent outside a page (Node tests pass a canvas stand-in with a fixed rectangle). */
  private readonly resizes = typeof ResizeObserver === 'function' ? new ResizeObserver(this.forgetRect) : null;

  constructor(private readonly sources: PickSources) {
    this.mesh = new LazyBvh(sources.meshGeometry);
    this.cage = new LazyBvh(sources.cageGeometry);
    this.resizes?.observe(sources.canvas);
    globalThis.addEventListener?.('scroll', this.forgetRect, { capture: true, passive: true });
    globalThis.addEventListener?.('resize', this.forgetRect);
  }

  /** The canvas's client rectangle, measured again only after a resize or a scroll. */
  private canvasRect(): DOMRect {
    return (this.rect ??= this.sources.canvas.getBoundingClientRect());
  }

  /** Brings both trees up to date (for idle time). */
  update(): void {
    this.mesh.update();
    this.cage.update();
  }

  /** The world-space ray through a client-pixel position: the picker's own, valid until the next call. */
  ray(clientX: number, clientY: number): THREE.Ray {
    const rect = this.canvasRect();
    this.ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, 1 - ((clientY - rect.top) / rect.height) * 2);
    this.raycaster.setFromCamera(this.ndc, this.sources.camera);
    return this.raycaster.ray;
  }

  /** Client-pixel projections of the displayed cage vertices (the picker's buffers, valid until the next call). */
  projectCage(): ScreenPoints {
    const positions = this.sources.cagePositions();
    const camera = this.sources.camera;
    const rect = this.canvasRect();
    const n = positions.length / 3;
    if (this.projected.visible.length !== n) this.projected = { xy: new Float64Array(2 * n), visible: new Uint8Array(n) };
    const { xy, visible } = this.projected;
    camera.updateMatrixWorld();
    const p = this.scratch;
    for (let v = 0; v < n; v++) {
      p.set(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]).project(camera);
      xy[2 * v] = rect.left + ((p.x + 1) / 2) * rect.width;
      xy[2 * v + 1] = rect.top + ((1 - p.y) / 2) * rect.height;
      visible[v] = p.z >= -1 && p.z <= 1 ? 1 : 0;
    }
    return this.projected;
  }

  /**
   * The cage vertex whose marker is nearest on screen within `radius` pixels (no occlusion test),
   * or -1; for hovering, so it allocates nothing.
   */
  nearestMarker(clientX: number, clientY: number, radius = MARKER_RADIUS_PX): number {
    if (!this.sources.cageVisible()) return -1;
    const { xy, visible } = this.projectCage();
    let best = -1, bestD2 = radius * radius;
    for (let v = 0; v < visible.length; v++) {
      if (!visible[v]) continue;
      const dx = xy[2 * v] - clientX, dy = xy[2 * v + 1] - clientY;
      const d2 = dx * dx + dy * dy;
      if (d2 < bestD2 || (d2 === bestD2 && best < 0)) (best = v), (bestD2 = d2);
    }
    return best;
  }

  /**
   * The cage vertex whose marker is drawn within `radius` pixels of the pointer and not hidden
   * behind the mesh, nearest on screen first; -1 when there is none or the cage is hidden.
   */
  markerAt(clientX: number, clientY: number, radius = MARKER_RADIUS_PX, occlusion = true): number {
    if (!this.sources.cageVisible()) return -1;
    const candidates = verticesNear(this.projectCage(), clientX, clientY, radius);
    if (!occlusion) return candidates.length > 0 ? candidates[0] : -1;
    const positions = this.sources.cagePositions();
    const eye = new THREE.Vector3().setFromMatrixPosition(this.sources.camera.matrixWorld);
    for (const v of candidates) {
      const target = new THREE.Vector3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
      const toVertex = target.sub(eye);
      const length = toVertex.length();
      if (!(length > 0)) continue;
      // Hidden if the mesh is hit strictly before the marker (markers are depth-tested).
      const hit = this.mesh.raycastFirst(new THREE.Ray(eye, toVertex.divideScalar(length)), 0, length * (1 - 1e-4));
      if (!hit) return v;
    }
    return -1;
  }

  /** The nearest hit on the mesh, else on the (visible) cage faces, along the pointer ray. */
  hit(clientX: number, clientY: number): { point: Vec3; on: 'mesh' | 'cage' } | null {
    const ray = this.ray(clientX, clientY);
    const meshHit = this.mesh.raycastFirst(ray);
    if (meshHit) return { point: meshHit.point.toArray() as unknown as Vec3, on: 'mesh' };
    if (!this.sources.cageVisible()) return null;
    const cageHit = this.cage.raycastFirst(ray);
    return cageHit ? { point: cageHit.point.toArray() as unknown as Vec3, on: 'cage' } : null;
  }

  /** Marker, else mesh, else cage (see the file comment); null when nothing is under the pointer. */
  pick(clientX: number, clientY: number, radius = MARKER_RADIUS_PX): Pick | null {
    const positions = this.sources.cagePositions();
    const marker = this.markerAt(clientX, clientY, radius);
    if (marker >= 0) {
      return { point: [positions[3 * marker], positions[3 * marker + 1], positions[3 * marker + 2]], vertex: marker, on: 'marker' };
    }
    const hit = this.hit(clientX, clientY);
    if (!hit) return null;
    return { point: hit.point, vertex: nearestVertex(positions, hit.point), on: hit.on };
  }

  dispose(): void {
    this.resizes?.disconnect();
    globalThis.removeEventListener?.('scroll', this.forgetRect, { capture: true });
    globalThis.removeEventListener?.('resize', this.forgetRect);
    this.mesh.dispose();
    this.cage.dispose();
  }
}
