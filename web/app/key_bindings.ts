// The handlers of the keymap's actions and the tests of its conditions (keys/keymap.ts): the one
// place where a key's action meets the part of the page that carries it out. A new action or
// condition in the keymap fails to compile until it has its line here.
import type { KeyBindings } from './keys/keyboard';
import type { PoseEditor } from './pose_editor';
import type { TaskRunner } from './task_runner';
import type { CageInteraction } from './interaction/cage_interaction';
import type { Animator } from './animation/animator';
import type { CageEditMode } from './cage_edit/cage_edit_mode';

export interface KeyTargets {
  readonly tasks: TaskRunner;
  readonly editor: PoseEditor;
  readonly interaction: CageInteraction;
  readonly animator: Animator;
  readonly cageEdit: CageEditMode;
  /** Whether a mesh with its cage is shown. */
  hasScene(): boolean;
}

export function keyBindings(t: KeyTargets): KeyBindings {
  const { tasks, editor, interaction, animator, cageEdit } = t;
  const help = interaction.widgets.help;
  return {
    actions: {
      undo: () => editor.undo(),
      redo: () => editor.redo(),
      toggleHelp: () => help.toggle(),
      closeHelp: () => help.hide(),
      cancelTask: () => void tasks.cancel(),
      cancelGesture: () => interaction.cancelGesture(),
      clearHandles: () => interaction.clearHandles(),
      togglePlay: () => animator.togglePlay(),
      addKey: () => void animator.addKey(),
      removeKey: () => animator.removeKey(animator.selectedKey),
      beginMove: () => void interaction.beginTransform('move'),
      beginTurn: () => void interaction.beginTransform('rotate'),
      transformKey: (e) => interaction.transformKey(e),
      applyTransform: () => interaction.endTransform(true),
      cancelTransform: () => interaction.endTransform(false),
      ignoreWhileTransforming: () => {},
      toggleEditCage: () => void cageEdit.toggle(),
      subdivideFaces: () => cageEdit.topologyEdit('subdivide'),
      splitEdge: () => cageEdit.topologyEdit('splitEdge'),
      collapseEdge: () => cageEdit.topologyEdit('collapseEdge'),
      dissolveVertex: () => cageEdit.topologyEdit('dissolveVertex'),
      regenerateRegion: () => void cageEdit.regenerateRegion(),
    },
    conditions: {
      scene: () => t.hasScene(),
      taskRunning: () => tasks.busy,
      gesture: () => interaction.gestureActive,
      helpShown: () => help.shown,
      handles: () => interaction.hasHandles,
      keySelected: () => t.hasScene() && animator.selectedKey >= 0,
      modalTransform: () => interaction.modalTransform,
      canTransform: () => interaction.canTransform,
      editingCage: () => cageEdit.active,
    },
    holds: interaction.holds,
  };
}
