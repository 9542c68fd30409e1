// The lil-gui control panel. It only reads and writes the values below and calls the app's
// actions; all behaviour lives in the app.
import GUI, { type Controller } from 'lil-gui';
import { SAMPLES } from './samples';
import type { UpAxis } from './up_axis';
import {
  CAGE_GENERATOR_CHOICES, CAGE_GENERATOR_VERSION, CAGE_SETTINGS_LIMITS, CAGE_SYMMETRY_AXES, DEFAULT_CAGE_SETTINGS, type CageSettings, type CageSettingsKind, type CageSymmetry,
} from '../core/cage';
import { COORDINATE_KINDS, COORDINATE_LABELS, DEFAULT_COORDINATE_KIND, type CoordinateKind } from '../core/coordinate_kind';
import { AUTO_WEIGHT_STORE, WEIGHT_STORE_CHOICE_LABELS, type WeightStoreChoice } from '../core/weight_store';
import { DEFAULT_REGION_DENSITY, REGION_DENSITIES, isRegionDensity, type RegionDensity } from '../core/cage_edit/region_subdivide';

/** The Precision menu: label → choice. */
const PRECISION_LABELS = Object.fromEntries(Object.entries(WEIGHT_STORE_CHOICE_LABELS).map(([choice, label]) => [label, choice]));
import { negativeCss, viridisCss, type InfluenceRange } from './influence';
import { ANIMATION_LIMITS, DEFAULT_ANIMATION_SETTINGS, type AnimationSettings } from '../core/animation/key_track';

export interface PanelActions {
  loadSample(id: string): void;
  openFile(role: 'mesh' | 'cage'): void;
  exportObj(kind: 'mesh' | 'cage'): void;
  exportGlb(kind: 'animation' | 'pose' | 'compressed'): void;
  copyLink(): void;
  recentSessions(): void;
  generateCage(): void;
  stretchChanged(axis: 0 | 1 | 2, value: number, final: boolean): void;
  reset(): void;
  cageVisibility(visible: boolean): void;
  upAxisChanged(axis: UpAxis): void;
  coordinatesChanged(kind: CoordinateKind): void;
  weightStoreChanged(weightStore: WeightStoreChoice): void;
  influenceVisibility(visible: boolean): void;
  uvCheckerVisibility(visible: boolean): void;
  animationSettings(change: Partial<AnimationSettings>): void;
  addKey(): void;
  togglePlay(): void;
  /** Edit cage mode on or off (Tab). */
  editCage(on: boolean): void;
  topologyEdit(kind: TopologyEditKind): void;
  /** Regenerate region on the selected faces (W), at the density last chosen. */
  regenerateRegion(): void;
  regionDensityChanged(density: RegionDensity): void;
}

/** The topology edits of edit cage mode, as the panel names them. */
export type TopologyEditKind = 'subdivide' | 'splitEdge' | 'collapseEdge' | 'dissolveVertex';

const SAMPLE_CHOICES: Record<string, string> = Object.fromEntries(SAMPLES.map((s) => [s.label, s.id]));
/** The Sample menu's value while a file (or URL) is open, or nothing yet; no sample has an empty id. */
const OPENED_FILE = '';
/** The menu's entry before any mesh is shown (e.g. while a link waits for its file), so picking any sample is a change. */
const NO_MESH_YET = 'No mesh open yet';

export class Panel {
  readonly gui = new GUI({ title: 'Cage deform' });
  readonly values = {
    sample: OPENED_FILE,
    upAxis: 'y' as UpAxis,
    openMesh: () => this.actions.openFile('mesh'),
    openCage: () => this.actions.openFile('cage'),
    exportMesh: () => this.actions.exportObj('mesh'),
    exportCage: () => this.actions.exportObj('cage'),
    exportAnimation: () => this.actions.exportGlb('animation'),
    exportPose: () => this.actions.exportGlb('pose'),
    exportCompressed: () => this.actions.exportGlb('compressed'),
    duration: DEFAULT_ANIMATION_SETTINGS.duration as number,
    fps: DEFAULT_ANIMATION_SETTINGS.fps as number,
    loop: DEFAULT_ANIMATION_SETTINGS.loop as boolean,
    interpolation: DEFAULT_ANIMATION_SETTINGS.interpolation as string,
    addKey: () => this.actions.addKey(),
    togglePlay: () => this.actions.togglePlay(),
    copyLink: () => this.actions.copyLink(),
    recentSessions: () => this.actions.recentSessions(),
    cageKind: DEFAULT_CAGE_SETTINGS.kind as CageSettingsKind,
    sparseness: CAGE_SETTINGS_LIMITS.sparseness.initial as number,
    targetFaces: CAGE_SETTINGS_LIMITS.faces.initial as number,
    cageSymmetry: 'none' as CageSymmetry | 'none',
    cageGenerator: CAGE_GENERATOR_VERSION as number,
    generate: () => this.actions.generateCage(),
    showCage: true,
    stretchX: 1,
    stretchY: 1,
    stretchZ: 1,
    reset: () => this.actions.reset(),
    coordinates: DEFAULT_COORDINATE_KIND as CoordinateKind,
    weightStore: AUTO_WEIGHT_STORE as WeightStoreChoice,
    showInfluence: false,
    editCage: false,
    subdivide: () => this.actions.topologyEdit('subdivide'),
    splitEdge: () => this.actions.topologyEdit('splitEdge'),
    collapseEdge: () => this.actions.topologyEdit('collapseEdge'),
    dissolveVertex: () => this.actions.topologyEdit('dissolveVertex'),
    regionDensity: DEFAULT_REGION_DENSITY as number,
    regenerateRegion: () => this.actions.regenerateRegion(),
    uvChecker: false,
  };
  private editCageController!: Controller;
  private readonly topologyControllers: Controller[] = [];
  private readonly stretchControllers: Controller[] = [];
  private readonly report: HTMLElement;
  private sampleController: Controller;
  private upAxisController: Controller;
  private cageKindController: Controller;
  private coordinatesController: Controller;
  private weightStoreController: Controller;
  private readonly legend: HTMLElement;
  private legendParts?: LegendParts;
  private readonly animationControllers: Controller[] = [];

  constructor(private readonly actions: PanelActions) {
    const file = this.gui.addFolder('File');
    this.sampleController = file
      .add(this.values, 'sample', { [NO_MESH_YET]: OPENED_FILE, ...SAMPLE_CHOICES })
      .name('Sample')
      .onChange((id: string) => {
        if (id !== OPENED_FILE) actions.loadSample(id);
      });
    this.upAxisController = file
      .add(this.values, 'upAxis', { 'Y up': 'y', 'Z up': 'z', 'X up': 'x' })
      .name('Up axis')
      .onChange((axis: UpAxis) => actions.upAxisChanged(axis));
    file.add(this.values, 'openMesh').name('Open mesh…');
    file.add(this.values, 'openCage').name('Open cage…');
    file.add(this.values, 'exportMesh').name('Export deformed mesh (OBJ)');
    file.add(this.values, 'exportCage').name('Export cage (OBJ)');
    file.add(this.values, 'exportAnimation').name('Export animation (GLB)');
    file.add(this.values, 'exportPose').name('Export pose (GLB)');
    file.add(this.values, 'exportCompressed').name('Export animation (compressed GLB)');
    file.add(this.values, 'copyLink').name('Copy link');
    file.add(this.values, 'recentSessions').name('Recent sessions…');

    const cage = this.gui.addFolder('Cage');
    // One size field at a time: the chooser says which one the generator uses and only that one
    // is shown (both at once read as if both applied). The fields are plain number boxes; their
    // accepted range is checked by the core's cageSettingsProblem when generating.
    const targetFaces = cage.add(this.values, 'targetFaces').step(1).name('Target faces');
    const sparseness = cage.add(this.values, 'sparseness').step(0.01).name('Sparseness s_F');
    const showKind = (kind: CageSettingsKind) => {
      targetFaces.show(kind === 'faces');
      sparseness.show(kind === 'sparseness');
    };
    this.cageKindController = cage
      .add(this.values, 'cageKind', { 'Target faces': 'faces', 'Sparseness s_F': 'sparseness' })
      .name('Cage size by')
      .onChange(showKind);
    // The chooser above its field.
    targetFaces.domElement.before(this.cageKindController.domElement);
    showKind(this.values.cageKind);
    // A cage mirrored about the mesh's bounding-box centre plane, so mirror editing pairs its vertices.
    cage.add(this.values, 'cageSymmetry', { None: 'none', ...Object.fromEntries(CAGE_SYMMETRY_AXES.map((a) => [`Mirror ${a.toUpperCase()}`, a])) })
      .name('Symmetry');
    const generators = Object.fromEntries(Object.entries(CAGE_GENERATOR_CHOICES).map(([v, note]) => [`${v} (${note})`, Number(v)]));
    cage.add(this.values, 'cageGenerator', generators).name('Generator');
    cage.add(this.values, 'generate').name('Generate cage');
    cage.add(this.values, 'showCage').name('Show cage').onChange((on: boolean) => actions.cageVisibility(on));
    this.addEditCage(cage);
    this.report = document.createElement('pre');
    this.report.className = 'cage-report';
    this.report.style.cssText = 'margin:4px 8px;white-space:pre-wrap;font-size:11px;color:#bbb';
    (cage.domElement.querySelector('.children') ?? cage.domElement).appendChild(this.report);

    const deform = this.gui.addFolder('Deform');
    (['stretchX', 'stretchY', 'stretchZ'] as const).forEach((key, axis) => {
      const controller = deform
        .add(this.values, key, 0.25, 4, 0.01)
        .name('Stretch ' + 'xyz'[axis])
        .onChange((v: number) => actions.stretchChanged(axis as 0 | 1 | 2, v, false))
        .onFinishChange((v: number) => actions.stretchChanged(axis as 0 | 1 | 2, v, true));
      this.stretchControllers.push(controller);
    });
    deform.add(this.values, 'reset').name('Reset pose');
    const kinds = Object.fromEntries(COORDINATE_KINDS.map((k) => [COORDINATE_LABELS[k], k]));
    this.coordinatesController = deform
      .add(this.values, 'coordinates', kinds)
      .name('Coordinates')
      .onChange((kind: CoordinateKind) => actions.coordinatesChanged(kind));
    // The weight store (weight_store.ts): 'auto' keeps float32 up to 128 MiB and takes fixed16 above.
    this.weightStoreController = deform
      .add(this.values, 'weightStore', PRECISION_LABELS)
      .name('Precision')
      .onChange((weightStore: WeightStoreChoice) => actions.weightStoreChanged(weightStore));
    deform.add(this.values, 'showInfluence').name('Show influence').onChange((on: boolean) => actions.influenceVisibility(on));
    deform.add(this.values, 'uvChecker').name('UV checker').onChange((on: boolean) => actions.uvCheckerVisibility(on));
    this.legend = document.createElement('div');
    this.legend.className = 'influence-legend';
    this.legend.hidden = true;
    this.legend.style.cssText = 'margin:4px 8px;font-size:11px;color:#bbb';
    (deform.domElement.querySelector('.children') ?? deform.domElement).appendChild(this.legend);

    const animate = this.gui.addFolder('Animate');
    const L = ANIMATION_LIMITS;
    this.animationControllers.push(
      animate.add(this.values, 'duration', L.minDuration, L.maxDuration, 0.1).name('Duration (s)').onFinishChange((v: number) => actions.animationSettings({ duration: v })),
      animate.add(this.values, 'fps', L.minFps, 120, 1).name('Frame rate').onFinishChange((v: number) => actions.animationSettings({ fps: v })),
      animate.add(this.values, 'loop').name('Loop').onChange((v: boolean) => actions.animationSettings({ loop: v })),
      animate.add(this.values, 'interpolation', { Spline: 'spline', Linear: 'linear' }).name('Interpolation')
        .onChange((v: string) => actions.animationSettings({ interpolation: v as AnimationSettings['interpolation'] })),
    );
    animate.add(this.values, 'addKey').name('Add key (K)');
    animate.add(this.values, 'togglePlay').name('Play / pause (Space)');
  }

  /** The Edit cage toggle and the edits of the mode (shown only in it). */
  private addEditCage(cage: GUI): void {
    const actions = this.actions;
    this.editCageController = cage.add(this.values, 'editCage').name('Edit cage (Tab)').onChange((on: boolean) => actions.editCage(on));
    this.topologyControllers.push(
      cage.add(this.values, 'subdivide').name('Subdivide selected faces (D)'),
      cage.add(this.values, 'splitEdge').name('Split edge (E)'),
      cage.add(this.values, 'collapseEdge').name('Collapse edge (C)'),
      cage.add(this.values, 'dissolveVertex').name('Dissolve vertex (X)'),
      cage.add(this.values, 'regionDensity', Object.fromEntries(REGION_DENSITIES.map((d) => [`×${d} faces`, d])))
        .name('Region density')
        .onChange((d: number) => isRegionDensity(d) && actions.regionDensityChanged(d)),
      cage.add(this.values, 'regenerateRegion').name('Regenerate region (W)'),
    );
    this.showEditing(false);
  }

  /** Shows whether edit cage mode is on; its topology edits are shown only then. */
  showEditing(on: boolean): void {
    this.values.editCage = on;
    this.editCageController.updateDisplay();
    for (const c of this.topologyControllers) c.show(on);
  }

  /** Shows the weight store asked for (after a failed or cancelled switch). */
  showWeightStore(weightStore: WeightStoreChoice): void {
    this.values.weightStore = weightStore;
    this.weightStoreController.updateDisplay();
  }

  /** Shows the coordinates in use (after a rebind, a link or a failed switch). */
  showCoordinates(kind: CoordinateKind): void {
    this.values.coordinates = kind;
    this.coordinatesController.updateDisplay();
  }

  /**
   * The influence legend: viridis from 0 to the largest value, and the negative scale when
   * some value is below 0; null hides it. `what` names the values (weight or φ). Its elements
   * are built once; an update only sets their text.
   */
  showInfluenceLegend(range: InfluenceRange | null, what = 'weight', selected = 0): void {
    this.legend.hidden = range === null;
    if (!range) return;
    const format = (x: number) => (Math.abs(x) >= 0.01 || x === 0 ? x.toFixed(3) : x.toExponential(2));
    const parts = (this.legendParts ??= buildLegend(this.legend));
    parts.title.textContent = `summed ${what} of ${selected} selected cage vertices`;
    parts.max.textContent = format(range.max);
    parts.negative.hidden = !(range.min < 0);
    parts.negativeTitle.textContent = `negative ${what}`;
    parts.min.textContent = format(range.min);
    this.legend.dataset.min = String(range.min);
    this.legend.dataset.max = String(range.max);
  }

  /** Shows animation settings set by something other than the controls (links, sessions, files). */
  showAnimationSettings(settings: AnimationSettings): void {
    this.values.duration = settings.duration;
    this.values.fps = settings.fps;
    this.values.loop = settings.loop;
    this.values.interpolation = settings.interpolation;
    for (const c of this.animationControllers) c.updateDisplay();
  }

  /** Shows stretch factors set by something other than the sliders (undo, reset, links). */
  showStretch(stretch: readonly number[]): void {
    this.values.stretchX = stretch[0];
    this.values.stretchY = stretch[1];
    this.values.stretchZ = stretch[2];
    for (const c of this.stretchControllers) c.updateDisplay();
  }

  /** The cage settings the panel describes (not yet checked). */
  cageSettings(): CageSettings {
    const size: CageSettings = this.values.cageKind === 'faces'
      ? { kind: 'faces', value: this.values.targetFaces }
      : { kind: 'sparseness', value: this.values.sparseness };
    const generator = Number(this.values.cageGenerator);
    const versioned = generator === CAGE_GENERATOR_VERSION ? size : { ...size, generator };
    return this.values.cageSymmetry === 'none' ? versioned : { ...versioned, symmetry: this.values.cageSymmetry };
  }

  showUpAxis(axis: UpAxis): void {
    this.values.upAxis = axis;
    this.upAxisController.updateDisplay();
  }

  /** The menu shows the mesh that is open: a sample, or a file's name as an extra entry (nothing yet: its own entry). */
  showMesh(mesh: { name: string; sampleId?: string } | null): void {
    const entries = !mesh ? { [NO_MESH_YET]: OPENED_FILE, ...SAMPLE_CHOICES } : mesh.sampleId === undefined ? { ...SAMPLE_CHOICES, [mesh.name]: OPENED_FILE } : SAMPLE_CHOICES;
    (this.sampleController as unknown as { options(o: Record<string, string>): Controller }).options(entries);
    this.values.sample = mesh?.sampleId ?? OPENED_FILE;
    this.sampleController.updateDisplay();
  }

  showReport(text: string): void {
    this.report.textContent = text;
  }
}

interface LegendParts {
  title: HTMLElement;
  max: HTMLElement;
  negative: HTMLElement;
  negativeTitle: HTMLElement;
  min: HTMLElement;
}

function buildLegend(root: HTMLElement): LegendParts {
  const add = (parent: HTMLElement, tag: string, css = '') => {
    const e = document.createElement(tag);
    e.style.cssText = css;
    parent.appendChild(e);
    return e;
  };
  const bar = 'height:8px;border-radius:2px;background:';
  const row = 'display:flex;justify-content:space-between';
  const title = add(root, 'div');
  add(root, 'div', bar + viridisCss());
  const scale = add(root, 'div', row);
  add(scale, 'span').textContent = '0';
  const max = add(scale, 'span');
  max.className = 'influence-max';
  const negative = add(root, 'div', 'margin-top:3px');
  const negativeTitle = add(negative, 'div');
  add(negative, 'div', bar + negativeCss());
  const negativeScale = add(negative, 'div', row);
  const min = add(negativeScale, 'span');
  min.className = 'influence-min';
  add(negativeScale, 'span').textContent = '0';
  return { title, max, negative, negativeTitle, min };
}
