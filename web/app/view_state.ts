// The view as links and sessions record it (CameraState), framing the mesh, and keeping the
// view clear of the panel and the timeline strip.
import * as THREE from 'three';
import type { Viewer } from './viewer';
import type { CameraState } from './documents';

/** The camera of `viewer` as a CameraState. */
export function cameraOf(viewer: Viewer): CameraState {
  const camera = viewer.camera;
  return {
    position: camera.position.toArray() as [number, number, number],
    target: viewer.controls.target.toArray() as [number, number, number],
    up: camera.up.toArray() as [number, number, number],
    fov: camera.fov,
  };
}

/** Puts `viewer`'s camera where `camera` says (up and fov only when recorded). */
export function applyCamera(viewer: Viewer, camera: CameraState): void {
  const view = viewer.camera;
  view.position.fromArray(camera.position);
  if (camera.up) viewer.setUp(camera.up);
  if (camera.fov) {
    view.fov = camera.fov;
    view.updateProjectionMatrix();
  }
  viewer.controls.target.fromArray(camera.target);
  viewer.controls.update();
  viewer.requestFrame();
}

/** Frames the whole of `geometry` (its bounding sphere). */
export function frameGeometry(viewer: Viewer, geometry: THREE.BufferGeometry): void {
  const box = new THREE.Box3().setFromBufferAttribute(geometry.getAttribute('position') as THREE.BufferAttribute);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  viewer.frame(sphere.center, sphere.radius);
}

/** Height kept free above the status line's bottom edge for two lines of its text. */
const STATUS_ALLOWANCE_PX = 44;

/**
 * Keeps the view centred on the part the panel (on the right) and the timeline with the status
 * line above it (at the bottom) leave visible, now and on every resize. The status line's own
 * height changes with its text, so a two-line allowance is kept.
 */
export function keepViewClear(viewer: Viewer, panel: HTMLElement, timeline: HTMLElement, status: HTMLElement): void {
  const measure = () => {
    const panelLeft = panel.getBoundingClientRect().left;
    const stripTop = Math.min(timeline.getBoundingClientRect().top, status.getBoundingClientRect().bottom - STATUS_ALLOWANCE_PX);
    viewer.setInsets(window.innerWidth - panelLeft, window.innerHeight - stripTop);
  };
  measure();
  window.addEventListener('resize', measure);
}
