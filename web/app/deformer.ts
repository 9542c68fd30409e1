// Drives the dense mesh from the cage every frame: a full W·cage when everything may have
// moved, or the moved-columns update during a drag (cost follows the moved count). A drag
// ends with a full recompute, so every resting state is exactly W·cage and undo is exact.
// Where the mesh is affine in the cage (mean value coordinates), two kinds of frame skip the pass
// over the weights: between keys of an animation the keys' meshes are blended
// (web/core/animation/key_meshes.ts; on a key that is the key's full frame), and while a stretch
// slider moves the mesh shown when it started is scaled (web/core/stretch_preview.ts; its
// release runs the full frame).
import type { Deformation } from '../core/deformation';
import type { CagePose } from './cage_pose';
import type { MeshView } from './mesh_view';
import type { CageView } from './cage_view';
import type { GpuFrames } from './gpu_frames';
import type { KeyBlend, KeyMeshes } from '../core/animation/key_meshes';
import type { StretchPreview } from '../core/stretch_preview';

/** What a scene whose mesh is affine in the cage (MVC) adds: frames that skip the weights. */
export interface AffineFrames {
  keyMeshes: KeyMeshes;
  stretch: StretchPreview;
  /** The mesh shown now (MeshView.current): the stretch preview's base. */
  shown(): Float32Array;
}

export class Deformer {
  private pendingFull = false;
  private dragIndices: Int32Array | null = null;
  private pendingDrag = false;
  /** Milliseconds of the last interpolation (for the status line and benchmarks). */
  lastInterpolationMs = 0;
  /** Set when a resting state (not mid-drag) was applied and not yet saved. */
  private unsaved = false;
  /** Full frames on the GPU (gpu_frames.ts) when set; drags stay on the CPU's moved-columns update. */
  private gpu: GpuFrames | null = null;
  /** The blend of key meshes the next full frame shows (showKeyBlend), else null. */
  private blendRequest: KeyBlend | null = null;
  /** The next full frame may scale the stretch preview's base (previewStretch). */
  private stretchRequest = false;
  /** The stretch the mesh shown was computed for. */
  private readonly shownStretch = Float64Array.of(1, 1, 1);

  constructor(
    /** What moves the mesh (edit cage mode passes one that keeps it at rest). */
    private readonly interpolator: Pick<Deformation, 'full' | 'beginMoved' | 'moved'>,
    readonly pose: CagePose,
    /** Where the deformed mesh goes (a MeshView; edit cage mode passes one that keeps the mesh at rest). */
    private readonly meshView: Pick<MeshView, 'update' | 'showGpuFrame'>,
    private readonly cageView: CageView,
    /** Threads the core's full frames run on (wasm_module.ts coreThreadCount), for the readout. */
    private readonly cpuThreads = 1,
    /** Scenes whose mesh is affine in the cage (MVC): key blends and stretch previews; else null. */
    private readonly affine: AffineFrames | null = null,
  ) {}

  /** Plays full frames on the GPU from now on (null: on the CPU); the previous GPU frames are disposed. */
  useGpu(frames: GpuFrames | null): void {
    if (this.gpu && this.gpu !== frames) this.gpu.dispose();
    this.gpu = frames;
    this.pendingFull = true;
  }

  /** Everything may have changed: recompute from pose and stretch on the next frame. */
  invalidate(): void {
    this.pendingFull = true;
    this.blendRequest = null;
    this.stretchRequest = false;
    this.affine?.stretch.end();
  }

  /** Only the stretch changed, and a slider still moves it: the next frame may scale the mesh (stretch_preview.ts). */
  previewStretch(): void {
    this.pendingFull = true;
    this.blendRequest = null;
    this.stretchRequest = true;
  }

  /**
   * The pose was set to the curve's cage Σ value[i] · keys[index[i]] (an animation frame): the
   * next frame may show the same blend of the keys' meshes (kept by the caller, read then).
   */
  showKeyBlend(blend: KeyBlend): void {
    this.invalidate();
    this.blendRequest = blend;
  }

  /** Frees the GPU frames and the key meshes. */
  dispose(): void {
    this.useGpu(null);
    this.affine?.keyMeshes.dispose();
  }

  beginDrag(indices: Iterable<number>): void {
    this.flush();
    this.dragIndices = Int32Array.from(indices);
    this.interpolator.beginMoved(this.pose.display);
  }

  /** The dragged vertices' displayed positions changed (already written into pose). */
  dragged(): void {
    this.pendingDrag = true;
  }

  endDrag(): void {
    this.dragIndices = null;
    this.pendingDrag = false;
    this.pendingFull = true;
    this.flush();
  }

  /** Whether a resting state changed since the last call (then it should be saved). */
  takeUnsaved(): boolean {
    const unsaved = this.unsaved;
    this.unsaved = false;
    return unsaved;
  }

  /** The key meshes this scene's frames blend (MVC on the CPU), or null (Green; GPU frames). */
  get keyMeshes(): KeyMeshes | null {
    return this.gpu ? null : this.affine?.keyMeshes ?? null;
  }

  /** Where a frame's deformation runs, as the playback readout names it. */
  get framePath(): string {
    return this.gpu ? 'GPU' : `CPU, ${this.cpuThreads} thread${this.cpuThreads === 1 ? '' : 's'}`;
  }

  get dragging(): boolean {
    return this.dragIndices !== null;
  }

  /** Applies what changed since the last frame; returns whether anything was drawn anew. */
  flush(): boolean {
    const start = performance.now();
    if (this.pendingFull) {
      this.pendingFull = false;
      this.pendingDrag = false;
      this.pose.updateDisplay();
      if (this.gpu && !this.dragIndices) {
        this.gpu.evaluate(this.pose.display);
        this.meshView.showGpuFrame(this.gpu);
      } else this.meshView.update(this.affineFrame() ?? this.interpolator.full(this.pose.display));
      this.blendRequest = null;
      this.stretchRequest = false;
      for (let k = 0; k < 3; k++) this.shownStretch[k] = this.pose.stretch[k];
      // A drag in progress continues from the freshly computed state.
      if (this.dragIndices) this.interpolator.beginMoved(this.pose.display);
    } else if (this.pendingDrag && this.dragIndices) {
      this.pendingDrag = false;
      this.meshView.update(this.interpolator.moved(this.dragIndices, this.pose.display));
    } else {
      return false;
    }
    this.cageView.update(this.pose.display);
    if (!this.dragIndices) this.unsaved = true;
    this.lastInterpolationMs = performance.now() - start;
    return true;
  }

  /** The frame asked for as a key blend or a stretch preview, where this scene allows it; else null (a full frame). */
  private affineFrame(): Float32Array | null {
    const affine = this.affine;
    if (!affine || this.dragIndices) return null;
    if (this.blendRequest) return affine.keyMeshes.blend(this.blendRequest);
    if (!this.stretchRequest) return null;
    if (!affine.stretch.started) affine.stretch.begin(affine.shown(), this.shownStretch);
    return affine.stretch.frame(this.pose.stretch, this.pose.barycentre);
  }
}
