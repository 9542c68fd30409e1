// The cage as drawn: translucent faces, a wireframe of its edges, and vertex markers whose
// colour shows their role (plain, joint = blue, selected group = green); in edit cage mode the
// triangles that cross the mesh drawn red over it.
import * as THREE from 'three';

const PLAIN = new THREE.Color(0xffb347);
const JOINT = new THREE.Color(0x2f7bff);
const SELECTED = new THREE.Color(0x33dd66);
const CROSSING = 0xff2020;

export class CageView {
  readonly object = new THREE.Group();
  readonly faces: THREE.Mesh;
  private readonly positions: Float32Array;
  private readonly colors: Float32Array;
  private readonly geometry = new THREE.BufferGeometry();
  private readonly edgeGeometry = new THREE.BufferGeometry();
  private readonly pointGeometry = new THREE.BufferGeometry();
  private readonly crossingGeometry = new THREE.BufferGeometry();
  private crossing: THREE.Mesh | null = null;

  constructor(
    positions: Float64Array,
    readonly triangles: Int32Array,
  ) {
    this.positions = Float32Array.from(positions);
    const position = new THREE.BufferAttribute(this.positions, 3).setUsage(THREE.DynamicDrawUsage);
    this.colors = new Float32Array(this.positions.length);

    this.geometry.setAttribute('position', position);
    this.geometry.setIndex(new THREE.BufferAttribute(Uint32Array.from(triangles), 1));
    this.faces = new THREE.Mesh(
      this.geometry,
      new THREE.MeshBasicMaterial({ color: 0x7aa7ff, transparent: true, opacity: 0.12, depthWrite: false, side: THREE.DoubleSide }),
    );
    this.faces.renderOrder = 2;

    this.edgeGeometry.setAttribute('position', position);
    this.edgeGeometry.setIndex(new THREE.BufferAttribute(uniqueEdges(triangles), 1));
    const edges = new THREE.LineSegments(this.edgeGeometry, new THREE.LineBasicMaterial({ color: 0x9fc0ff, transparent: true, opacity: 0.75 }));
    edges.renderOrder = 3;

    this.pointGeometry.setAttribute('position', position);
    this.pointGeometry.setAttribute('color', new THREE.BufferAttribute(this.colors, 3));
    const points = new THREE.Points(this.pointGeometry, new THREE.PointsMaterial({ size: 7, sizeAttenuation: false, vertexColors: true }));
    points.renderOrder = 4;

    this.object.add(this.faces, edges, points);
    // Never culled (the cage is what the user works on, framed in the view), so no bounding
    // sphere is kept per frame: recomputing three of them boxed doubles in every frame. The
    // rest-pose sphere only orders the transparent parts, which renderOrder already does.
    for (const part of [this.faces, edges, points]) part.frustumCulled = false;
    this.highlight(null, []);
    this.geometry.computeBoundingSphere();
  }

  update(positions: Float64Array): void {
    this.positions.set(positions); // float64 → float32 inside the engine, no boxed doubles
    this.geometry.attributes.position.needsUpdate = true;
  }

  /** Colours the joint blue and the selected vertices green. */
  highlight(joint: number | null, selected: Iterable<number>): void {
    for (let v = 0; v < this.positions.length / 3; v++) PLAIN.toArray(this.colors, 3 * v);
    for (const v of selected) SELECTED.toArray(this.colors, 3 * v);
    if (joint !== null) JOINT.toArray(this.colors, 3 * joint);
    this.pointGeometry.attributes.color.needsUpdate = true;
  }

  /**
   * Draws these triangles red over the cage (the live check's crossing triangles), on the same
   * positions as the cage, so they follow a drag; empty: none.
   */
  showCrossing(triangles: Int32Array): void {
    if (!this.crossing) {
      this.crossingGeometry.setAttribute('position', this.geometry.attributes.position);
      this.crossing = new THREE.Mesh(
        this.crossingGeometry,
        new THREE.MeshBasicMaterial({ color: CROSSING, transparent: true, opacity: 0.6, depthTest: false, side: THREE.DoubleSide }),
      );
      this.crossing.renderOrder = 5;
      this.crossing.frustumCulled = false; // as the cage's parts: it moves with them
      this.object.add(this.crossing);
    }
    const index = new Uint32Array(3 * triangles.length);
    for (let i = 0; i < triangles.length; i++) for (let k = 0; k < 3; k++) index[3 * i + k] = this.triangles[3 * triangles[i] + k];
    this.crossingGeometry.setIndex(new THREE.BufferAttribute(index, 1));
    this.crossing.visible = triangles.length > 0;
  }

  set visible(on: boolean) {
    this.object.visible = on;
  }

  dispose(): void {
    for (const child of this.object.children) {
      const drawable = child as THREE.Mesh;
      drawable.geometry.dispose();
      (drawable.material as THREE.Material).dispose();
    }
  }
}

/** Each undirected edge of the triangles once, as index pairs. */
export function uniqueEdges(triangles: Int32Array): Uint32Array {
  const seen = new Set<number>();
  const out: number[] = [];
  for (let t = 0; t < triangles.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[t + k], b = triangles[t + ((k + 1) % 3)];
      const lo = Math.min(a, b), hi = Math.max(a, b);
      const key = lo * 0x200000 + hi;
      if (!seen.has(key)) {
        seen.add(key);
        out.push(lo, hi);
      }
    }
  }
  return Uint32Array.from(out);
}
