// Topology checks of a triangle mesh through the wasm core (wasm/src/common/mesh_topology),
// read by field name (the wasm exports the report's field names, see abi_names.ts).
import type { CoreModule } from './wasm_module';
import { abiNames } from './abi_names';
import { check, readI32, withHeap } from './wasm_heap';

export interface TopologyReport {
  boundaryEdges: number;
  nonManifoldEdges: number;
  inconsistentEdges: number;
  nonManifoldVertices: number;
  /** Triangles that repeat a vertex index. */
  degenerateTriangles: number;
  components: number;
  /** +1 when the faces point outward (positive enclosed volume), -1 inward, 0 no volume. */
  volumeSign: number;
  /** Triangles with three distinct corners but no area (relative to the bounding-box diagonal). */
  zeroAreaTriangles: number;
  /** Vertices no triangle uses. */
  unusedVertices: number;
}

/** The fields above; the wasm must report each of them (tests check the two sets are equal). */
export const TOPOLOGY_FIELDS = [
  'boundaryEdges', 'nonManifoldEdges', 'inconsistentEdges', 'nonManifoldVertices', 'degenerateTriangles',
  'components', 'volumeSign', 'zeroAreaTriangles', 'unusedVertices',
] as const satisfies readonly (keyof TopologyReport)[];

export function analyzeTopology(core: CoreModule, positions: Float64Array, triangles: Int32Array): TopologyReport {
  const names = abiNames(core, 'topology_field');
  return withHeap(core, (heap) => {
    const out = heap.alloc(names.length * 4);
    check(
      core._cd_analyze_topology(heap.copyIn(positions), positions.length / 3, heap.copyIn(triangles), triangles.length / 3, out),
      'checking topology',
    );
    const values = readI32(core, out, names.length);
    const byName = new Map(names.map((name, i) => [name, values[i]]));
    const report = {} as TopologyReport;
    for (const field of TOPOLOGY_FIELDS) {
      const value = byName.get(field);
      if (value === undefined) throw new Error(`the wasm core reports no topology field '${field}' (rebuild it: npm run build:wasm)`);
      report[field] = value;
    }
    return report;
  });
}
