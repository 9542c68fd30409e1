// `cagedeform info MESH`: reads a mesh and prints its summary as JSON.
import { analyzeTopology } from '../core/topology';
import { parse } from './args';
import { loadNodeCore, readMesh } from './node_core';

export const infoHelp = 'info MESH                      counts, bounding box and topology of a mesh file';

export async function infoCommand(args: string[]): Promise<object> {
  const { files } = parse(args, {}, ['MESH']);
  const mesh = await readMesh(files[0]);
  const core = await loadNodeCore();
  const topology = analyzeTopology(core, mesh.positions, mesh.triangles);
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < mesh.positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], mesh.positions[i]);
    max[i % 3] = Math.max(max[i % 3], mesh.positions[i]);
  }
  return {
    name: mesh.name,
    vertices: mesh.positions.length / 3,
    triangles: mesh.triangles.length / 3,
    polygons: mesh.polygonCount,
    bboxMin: min,
    bboxMax: max,
    closed: topology.boundaryEdges === 0,
    boundaryEdges: topology.boundaryEdges,
    manifold: topology.nonManifoldEdges === 0 && topology.nonManifoldVertices === 0,
    components: topology.components,
    outward: topology.inconsistentEdges === 0 && topology.volumeSign > 0,
  };
}
