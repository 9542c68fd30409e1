// Topology checks of a triangle mesh through the wasm core (wasm/src/common/mesh_topology).
import type { CoreModule } from './wasm_module';
import { check, readI32, withHeap } from './wasm_heap';

export interface TopologyReport {
  boundaryEdges: number;
  nonManifoldEdges: number;
  inconsistentEdges: number;
  nonManifoldVertices: number;
  degenerateTriangles: number;
  components: number;
  /** +1 when the faces point outward (positive enclosed volume), -1 inward, 0 flat. */
  volumeSign: number;
}

export function analyzeTopology(core: CoreModule, positions: Float64Array, triangles: Int32Array): TopologyReport {
  return withHeap(core, (heap) => {
    const out = heap.alloc(7 * 4);
    check(
      core._cd_analyze_topology(heap.copyIn(positions), positions.length / 3, heap.copyIn(triangles), triangles.length / 3, out),
      'checking topology',
    );
    const r = readI32(core, out, 7);
    return {
      boundaryEdges: r[0],
      nonManifoldEdges: r[1],
      inconsistentEdges: r[2],
      nonManifoldVertices: r[3],
      degenerateTriangles: r[4],
      components: r[5],
      volumeSign: r[6],
    };
  });
}
