// The lil-gui control panel. It only reads and writes the values below and calls the app's
// actions; all behaviour lives in the app.
import GUI, { type Controller } from 'lil-gui';
import { SAMPLES } from './samples';
import { CAGE_SETTINGS_LIMITS, DEFAULT_CAGE_SETTINGS, type CageSettings, type CageSettingsKind } from '../core/cage';

export interface PanelActions {
  loadSample(id: string): void;
  openFile(role: 'mesh' | 'cage'): void;
  exportObj(kind: 'mesh' | 'cage'): void;
  copyLink(): void;
  generateCage(): void;
  stretchChanged(axis: 0 | 1 | 2, value: number, final: boolean): void;
  reset(): void;
  cageVisibility(visible: boolean): void;
}

export class Panel {
  readonly gui = new GUI({ title: 'Cage deform' });
  readonly values = {
    sample: SAMPLES[0].id,
    openMesh: () => this.actions.openFile('mesh'),
    openCage: () => this.actions.openFile('cage'),
    exportMesh: () => this.actions.exportObj('mesh'),
    exportCage: () => this.actions.exportObj('cage'),
    copyLink: () => this.actions.copyLink(),
    cageKind: DEFAULT_CAGE_SETTINGS.kind as CageSettingsKind,
    sparseness: CAGE_SETTINGS_LIMITS.sparseness.initial as number,
    targetFaces: CAGE_SETTINGS_LIMITS.faces.initial as number,
    generate: () => this.actions.generateCage(),
    showCage: true,
    stretchX: 1,
    stretchY: 1,
    stretchZ: 1,
    reset: () => this.actions.reset(),
  };
  private readonly stretchControllers: Controller[] = [];
  private readonly report: HTMLElement;
  private sampleController: Controller;
  private cageKindController: Controller;

  constructor(private readonly actions: PanelActions) {
    const file = this.gui.addFolder('File');
    const choices = Object.fromEntries(SAMPLES.map((s) => [s.label, s.id]));
    this.sampleController = file.add(this.values, 'sample', choices).name('Sample').onChange((id: string) => actions.loadSample(id));
    file.add(this.values, 'openMesh').name('Open mesh…');
    file.add(this.values, 'openCage').name('Open cage…');
    file.add(this.values, 'exportMesh').name('Export deformed mesh (OBJ)');
    file.add(this.values, 'exportCage').name('Export cage (OBJ)');
    file.add(this.values, 'copyLink').name('Copy link');

    const cage = this.gui.addFolder('Cage');
    // The two fields are plain number boxes (their accepted range is checked by the core's
    // cageSettingsProblem when generating); editing one makes it the one used.
    this.cageKindController = cage.add(this.values, 'cageKind', { 'Target faces': 'faces', 'Sparseness s_F': 'sparseness' }).name('Cage size by');
    const useKind = (kind: CageSettingsKind) => () => {
      this.values.cageKind = kind;
      this.cageKindController.updateDisplay();
    };
    cage.add(this.values, 'targetFaces').step(1).name('Target faces').onChange(useKind('faces'));
    cage.add(this.values, 'sparseness').step(0.01).name('Sparseness s_F').onChange(useKind('sparseness'));
    cage.add(this.values, 'generate').name('Generate cage');
    cage.add(this.values, 'showCage').name('Show cage').onChange((on: boolean) => actions.cageVisibility(on));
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
    return this.values.cageKind === 'faces'
      ? { kind: 'faces', value: this.values.targetFaces }
      : { kind: 'sparseness', value: this.values.sparseness };
  }

  showSample(id: string): void {
    this.values.sample = id;
    this.sampleController.updateDisplay();
  }

  showReport(text: string): void {
    this.report.textContent = text;
  }
}
