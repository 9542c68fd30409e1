import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { Picker } from '../../web/app/interaction/picking';
import { LazyBvh } from '../../web/app/interaction/lazy_bvh';

const W = 800, H = 600;
const canvas = { getBoundingClientRect: () => ({ left: 0, top: 0, width: W, height: H }) } as unknown as HTMLElement;

function camera(): THREE.PerspectiveCamera {
  const c = new THREE.PerspectiveCamera(40, W / H, 0.1, 100);
  c.position.set(0, 0, 10);
  c.lookAt(0, 0, 0);
  c.updateMatrixWorld();
  return c;
}

function indexed(geometry: THREE.BufferGeometry): THREE.BufferGeometry {
  return geometry.index ? geometry : geometry.setIndex([...Array(geometry.getAttribute('position').count).keys()]);
}

/** Client pixel of a world point. */
function screen(c: THREE.Camera, p: THREE.Vector3): { x: number; y: number } {
  const q = p.clone().project(c);
  return { x: ((q.x + 1) / 2) * W, y: ((1 - q.y) / 2) * H };
}

function setup(cageVisible = true) {
  const cam = camera();
  const mesh = indexed(new THREE.SphereGeometry(1, 48, 32));
  const cageGeometry = indexed(new THREE.BoxGeometry(3, 3, 3));
  // BoxGeometry has 24 vertices (4 per side, duplicated at corners): fine for picking.
  const cagePositions = Float64Array.from(cageGeometry.getAttribute('position').array as Float32Array);
  const picker = new Picker({
    camera: cam,
    canvas,
    meshGeometry: mesh,
    cageGeometry,
    cagePositions: () => cagePositions,
    cageVisible: () => cageVisible,
  });
  return { cam, mesh, cageGeometry, cagePositions, picker };
}

describe('Picker', () => {
  it('picks the marker under the pointer, and only within the pick radius', () => {
    const { cam, cagePositions, picker } = setup();
    // Vertex 0 of the box is a front corner (+x, +y, +z).
    const v = 0;
    const corner = new THREE.Vector3(cagePositions[0], cagePositions[1], cagePositions[2]);
    expect(corner.z).toBeGreaterThan(0);
    const s = screen(cam, corner);
    const pick = picker.pick(s.x + 3, s.y - 4)!;
    expect(pick.on).toBe('marker');
    expect(cagePositions.slice(3 * pick.vertex, 3 * pick.vertex + 3)).toEqual(cagePositions.slice(3 * v, 3 * v + 3));
    expect(pick.point).toEqual(Array.from(cagePositions.slice(3 * pick.vertex, 3 * pick.vertex + 3)));
    expect(picker.markerAt(s.x + 30, s.y)).toBe(-1);
  });

  it('hits the mesh in front of the cage faces behind it, and maps the hit to the nearest cage vertex', () => {
    const { cam, cagePositions, picker } = setup();
    const s = screen(cam, new THREE.Vector3(0.3, 0.2, 0));
    const pick = picker.pick(s.x, s.y)!;
    expect(pick.on).toBe('mesh');
    // On the unit sphere's front.
    expect(Math.hypot(...pick.point)).toBeCloseTo(1, 2);
    expect(pick.point[2]).toBeGreaterThan(0.8);
    let best = Infinity;
    for (let v = 0; v < cagePositions.length / 3; v++)
      best = Math.min(best, Math.hypot(cagePositions[3 * v] - pick.point[0], cagePositions[3 * v + 1] - pick.point[1], cagePositions[3 * v + 2] - pick.point[2]));
    const p = pick.vertex;
    expect(Math.hypot(cagePositions[3 * p] - pick.point[0], cagePositions[3 * p + 1] - pick.point[1], cagePositions[3 * p + 2] - pick.point[2])).toBe(best);
  });

  it('falls back to the cage faces outside the mesh, and to nothing when the cage is hidden', () => {
    const visible = setup(true);
    const s = screen(visible.cam, new THREE.Vector3(1.2, 0, 1.5));
    expect(visible.picker.pick(s.x, s.y)!.on).toBe('cage');
    const hidden = setup(false);
    expect(hidden.picker.pick(s.x, s.y)).toBeNull();
    expect(hidden.picker.markerAt(screen(hidden.cam, new THREE.Vector3(1.5, 1.5, 1.5)).x, screen(hidden.cam, new THREE.Vector3(1.5, 1.5, 1.5)).y)).toBe(-1);
  });

  it('ignores a marker hidden behind the mesh', () => {
    const cam = camera();
    const mesh = indexed(new THREE.SphereGeometry(1, 32, 16));
    const cageGeometry = indexed(new THREE.BoxGeometry(3, 3, 3));
    // One cage vertex straight behind the sphere, one in front of it.
    const cagePositions = new Float64Array([0, 0, -2, 0, 0.05, 2]);
    const picker = new Picker({ camera: cam, canvas, meshGeometry: mesh, cageGeometry, cagePositions: () => cagePositions, cageVisible: () => true });
    const behind = screen(cam, new THREE.Vector3(0, 0, -2));
    expect(picker.markerAt(behind.x, behind.y, 10, false)).toBe(0);
    expect(picker.markerAt(behind.x, behind.y, 10)).toBe(1);
    expect(picker.markerAt(behind.x, behind.y, 1)).toBe(-1);
  });
});

describe('LazyBvh', () => {
  it('follows positions rewritten in place, refitting only when they changed', () => {
    const geometry = indexed(new THREE.SphereGeometry(1, 32, 16));
    const index = Array.from(geometry.getIndex()!.array);
    const bvh = new LazyBvh(geometry);
    const ray = new THREE.Ray(new THREE.Vector3(0, 0, 10), new THREE.Vector3(0, 0, -1));
    expect(bvh.raycastFirst(ray)!.point.z).toBeCloseTo(1, 2);
    expect(bvh.stale).toBe(false);
    // The drawn geometry's triangle order is untouched by the build.
    expect(Array.from(geometry.getIndex()!.array)).toEqual(index);

    const position = geometry.getAttribute('position') as THREE.BufferAttribute;
    for (let i = 0; i < position.count; i++) position.setXYZ(i, position.getX(i) * 2, position.getY(i) * 2, position.getZ(i) * 2 + 1);
    position.needsUpdate = true;
    expect(bvh.stale).toBe(true);
    expect(bvh.raycastFirst(ray)!.point.z).toBeCloseTo(3, 2);
    expect(bvh.stale).toBe(false);
  });
});
