// The undo step "edit cage": leaving edit cage mode records it in the posing history, over the
// steps made before the mode began (the mode's own steps end with it). Its undo binds the rest
// cage from before the mode again and shows the pose and keys as they were when the mode began;
// its redo binds the edited cage with the pose and keys carried to it. Each runs in the workers
// with progress and Cancel, as leaving does; a cancelled or failed one changes nothing and the
// step stays where it was (EditHistory's pending edits).
//
// What the step keeps is small: the two cage documents (positions, faces, their reports), the
// two poses and the two sets of keys; never weights, which each bind computes again.
import type { Edit } from '../edit_history';
import type { PoseSnapshot } from '../cage_pose';
import type { CageDocument } from '../documents';
import type { AnimationState } from '../animation/animator';

/** A cage with the pose and keys shown on it. */
export interface BoundCage {
  readonly cage: CageDocument;
  readonly pose: PoseSnapshot;
  readonly animation: AnimationState;
}

export interface StepBinder {
  /**
   * Binds `state.cage` (progress, Cancel) and shows its pose and keys; calls `beforeShow` just
   * before the new scene replaces the shown one. False when cancelled or failed.
   */
  bind(state: BoundCage, action: string, beforeShow: () => void): Promise<boolean>;
  /** The scene about to be shown keeps the history (PoseEditor.keepHistoryOnAttach). */
  keepHistory(): void;
}

export const CAGE_EDIT_STEP_LABEL = 'edit cage';

/** The step from `before` (the bound cage when the mode began) to `after` (the edited cage, bound). */
export function cageEditStep(binder: StepBinder, before: BoundCage, after: BoundCage): Edit {
  const rebind = (state: BoundCage, action: string) => binder.bind(state, action, () => binder.keepHistory());
  return {
    label: CAGE_EDIT_STEP_LABEL,
    undo: () => rebind(before, 'Undo edit cage: binding the cage from before'),
    redo: () => rebind(after, 'Redo edit cage: binding the edited cage'),
  };
}
