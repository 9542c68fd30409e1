// Spot with its 200-face cage, bound in place on this thread (the kernel's whole-mesh coordinates
// set into a Deformation of the given kind and store, in the store's row order): the scene the
// frame tests (key blends, stretch preview) compare their frames against full frames on.
import { createDeformation } from '../../../web/core/bind';
import { computeGreenCoordinates } from '../../../web/core/green';
import { computeWeights } from '../../../web/core/mvc';
import { pairedRowOrder } from '../../../web/core/row_pairing';
import type { Deformation } from '../../../web/core/deformation';
import type { CoordinateKind } from '../../../web/core/coordinate_kind';
import type { WeightStore } from '../../../web/core/weight_store';
import { fixturePath, loadCoreForTests } from './load_core';
import { readMeshFile } from '../../support/read_mesh';

export const spot = readMeshFile(fixturePath('spot.obj'));
export const spotCage = readMeshFile(fixturePath('spot_cage200.obj'));

export async function boundSpot(kind: CoordinateKind, weightStore: WeightStore): Promise<Deformation> {
  const core = await loadCoreForTests();
  const rowOrder = weightStore === 'fixed16' ? pairedRowOrder(spotCage.positions.length / 3, spotCage.triangles, kind === 'green') : undefined;
  const d = createDeformation(core, kind, spot.positions, spotCage, { weightStore, rowOrder });
  const compute = kind === 'green' ? computeGreenCoordinates : computeWeights;
  d.setCoordinateColumns(0, compute(core, spot.positions, spotCage.positions, spotCage.triangles), spot.positions.length / 3);
  return d;
}
