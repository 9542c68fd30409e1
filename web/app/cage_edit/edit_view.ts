// What edit cage mode shows and the interaction edits: the rest cage being edited (its own
// CageView and a Deformer over a CagePose of it) beside the bound mesh, which stays at rest.
// Every gesture that moves cage vertices goes through the Deformer as in posing; here the
// "deformation" is the mesh's rest positions whatever the cage does, so nothing is bound
// until the mode is left.
import type { Deformation } from '../../core/deformation';
import { CagePose } from '../cage_pose';
import { CageView } from '../cage_view';
import { Deformer } from '../deformer';
import type { MeshView } from '../mesh_view';
import type { EditableScene } from '../interaction/cage_interaction';

/** The mesh at rest for any cage: edit mode moves the rest cage, not the mesh. */
class RestPositions implements Pick<Deformation, 'full' | 'beginMoved' | 'moved'> {
  constructor(private readonly rest: Float32Array) {}
  full(): Float32Array {
    return this.rest;
  }
  beginMoved(): void {}
  moved(): Float32Array {
    return this.rest;
  }
}

/** The mesh is drawn once at rest when the mode starts; a cage edit leaves it alone. */
const KEEP_MESH = { update: () => undefined, showGpuFrame: () => undefined };

export class EditView implements EditableScene {
  readonly deformer: Deformer;
  readonly cageView: CageView;
  readonly cage: { readonly triangles: Int32Array };
  /** The mesh at rest, as the posing tools read it (its bounding box centres the mirror plane). */
  readonly mesh: { readonly mesh: { readonly positions: ArrayLike<number> } };

  /**
   * @param meshView   the bound scene's mesh view (shown at rest by the caller)
   * @param positions  the rest cage to edit (copied)
   */
  constructor(
    readonly meshView: MeshView,
    meshRest: Float32Array,
    positions: Float64Array,
    triangles: Int32Array,
  ) {
    this.cage = { triangles };
    this.mesh = { mesh: { positions: meshRest } };
    this.cageView = new CageView(positions, triangles);
    this.deformer = new Deformer(new RestPositions(meshRest), new CagePose(positions), KEEP_MESH, this.cageView);
  }

  /** The rest cage as edited now. */
  positions(): Float64Array {
    this.deformer.flush();
    return this.deformer.pose.pose;
  }

  dispose(): void {
    this.cageView.dispose();
  }
}
