// Picking cost on a dense mesh (Node, no browser): BVH build, refit after a deformation, and one
// ray cast, for a ~200k-triangle sphere — three-mesh-bvh called as the page's LazyBvh
// (web/app/interaction/lazy_bvh.ts) calls it: { indirect: false }, refit(), raycastFirst on both
// sides. Run: npx tsx bench/pick_bvh.bench.ts [segments]
import * as THREE from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { median } from './support/median';

const segments = Number(process.argv[2] ?? 317); // 317×316×2 ≈ 200k triangles
const geometry = new THREE.SphereGeometry(1, segments, segments - 1);
const triangles = geometry.getIndex()!.count / 3;
const position = geometry.getAttribute('position') as THREE.BufferAttribute;


const builds: number[] = [], refits: number[] = [], casts: number[] = [];
for (let run = 0; run < 5; run++) {
  let t0 = performance.now();
  const bvh = new MeshBVH(geometry, { indirect: false });
  builds.push(performance.now() - t0);
  for (let k = 0; k < 5; k++) {
    // A bend: every vertex moves (worst case for a refit).
    for (let i = 0; i < position.count; i++) position.setX(i, position.getX(i) + 0.01 * position.getY(i));
    position.needsUpdate = true;
    t0 = performance.now();
    bvh.refit();
    refits.push(performance.now() - t0);
    for (let r = 0; r < 20; r++) {
      const ray = new THREE.Ray(new THREE.Vector3(Math.random() - 0.5, Math.random() - 0.5, 10), new THREE.Vector3(0, 0, -1));
      t0 = performance.now();
      bvh.raycastFirst(ray, THREE.DoubleSide);
      casts.push(performance.now() - t0);
    }
  }
}
console.log(`${triangles} triangles, ${position.count} vertices`);
console.log(`build   median ${median(builds).toFixed(1)} ms`);
console.log(`refit   median ${median(refits).toFixed(1)} ms`);
console.log(`raycast median ${(median(casts) * 1000).toFixed(1)} µs`);
console.log(JSON.stringify({ triangles, buildMs: median(builds), refitMs: median(refits), raycastUs: median(casts) * 1000 }));
