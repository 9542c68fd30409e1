// THE keymap: every key the page answers to, and every pointer gesture, in one table. The one
// keyboard listener (keyboard.ts) dispatches from it, the help overlay lists it and the README's
// gesture table is generated from it (gesture_table.ts, `npm run gestures`), so the three cannot
// drift. How to add a key: docs/keymap.md.
//
// Rows are tried in table order; the first row whose chord matches and whose condition holds
// takes the key, the rest are not tried. So one key can mean different things in different
// states, and the order says which comes first: Esc cancels the running task if there is one,
// else the drag in progress, else closes the help, else clears the joint and the selection.
// A key that no row takes keeps its browser default.
//
//   press   keydown runs `action` (a key held down repeats it only where `repeat` is set)
//   hold    keydown/keyup hold `mode` while the key is down (J: joint mode, S: group mode);
//           Shift does not matter; the window losing focus releases every held key
//   pointer a mouse / touch gesture, dispatched by the pointer code (interaction/), listed here
//           so the help and the README show it

/** What a press row does; each has one handler (key_bindings.ts, checked by the compiler). */
export type KeyAction =
  | 'undo'
  | 'redo'
  | 'toggleHelp'
  | 'closeHelp'
  | 'cancelTask'
  | 'cancelGesture'
  | 'clearHandles'
  | 'togglePlay'
  | 'addKey'
  | 'removeKey'
  | 'beginMove'
  | 'beginTurn'
  | 'transformKey'
  | 'applyTransform'
  | 'cancelTransform'
  | 'ignoreWhileTransforming'
  | 'toggleEditCage'
  | 'subdivideFaces'
  | 'splitEdge'
  | 'collapseEdge'
  | 'dissolveVertex'
  | 'regenerateRegion';

/** When a row applies; each has one test (key_bindings.ts). A row without `when` always applies. */
export type KeyCondition =
  /** A mesh with its cage is shown. */
  | 'scene'
  /** An action (open, generate, bind, export) is running: Cancel would stop it. */
  | 'taskRunning'
  /** A pointer gesture (drag, box selection) is in progress. */
  | 'gesture'
  | 'helpShown'
  /** A joint is set or cage vertices are selected. */
  | 'handles'
  /** An animation key is selected on the timeline. */
  | 'keySelected'
  /** A modal G / R / S transform is running. */
  | 'modalTransform'
  /** Cage vertices are selected, the pointer is over the view and no gesture runs: G / R can start. */
  | 'canTransform'
  /** Edit cage mode is on (the rest cage is edited). */
  | 'editingCage';

/** A mode held by a key (or latched by a toolbar button) that changes what a press does. */
export type HeldMode = 'joint' | 'group';

/** Groups of the help overlay and of the README table, in the order shown. */
export const KEY_GROUPS = ['Camera', 'Cage handles', 'Selection', 'Transform', 'Pose tools', 'Edit cage', 'Undo', 'Animation', 'General'] as const;
export type KeyGroup = (typeof KEY_GROUPS)[number];

interface RowText {
  /** What it does, for people (the help and the README). */
  readonly description: string;
  readonly group: KeyGroup;
}

export interface PressRow extends RowText {
  readonly kind: 'press';
  /** Chords as people write them ('Ctrl+Z', 'Esc', 'Space', '?'; chord.ts); the first is shown first. */
  readonly keys: readonly string[];
  readonly action: KeyAction;
  readonly when?: KeyCondition;
  /** Whether a key held down (auto-repeat) runs the action again (default: no). */
  readonly repeat?: boolean;
  /**
   * Whether the row takes the key while a panel control that is not a text field has the focus
   * (a button, checkbox or list: the control clicked last); in a text or number field the key
   * stays the field's (default: no, every form control keeps its keys).
   */
  readonly overControls?: boolean;
}

export interface HoldRow extends RowText {
  readonly kind: 'hold';
  readonly keys: readonly string[];
  readonly mode: HeldMode;
  readonly when?: KeyCondition;
  /** How it is shown, e.g. 'Hold J + click' (default: 'Hold ' + the key). */
  readonly label?: string;
}

export interface PointerRow extends RowText {
  readonly kind: 'pointer';
  readonly label: string;
}

export type KeyRow = PressRow | HoldRow | PointerRow;

const DIGITS = ['0', '1', '2', '3', '4', '5', '6', '7', '8', '9'];

export const KEYMAP: readonly KeyRow[] = [
  // While a modal G / R / S runs, its keys come first (interaction/modal_gesture.ts).
  {
    kind: 'press', group: 'Transform', keys: ['X', 'Y', 'Z'], action: 'transformKey', when: 'modalTransform',
    description: 'during G / R / S: lock to that world axis; again: the view-aligned axis; a third time: free',
  },
  { kind: 'press', group: 'Transform', keys: ['Shift+X', 'Shift+Y', 'Shift+Z'], action: 'transformKey', when: 'modalTransform', description: 'during G / R / S: exclude that axis (move or scale in the other two)' },
  {
    kind: 'press', group: 'Transform', keys: [...DIGITS, '.', '-', 'Backspace'], action: 'transformKey', when: 'modalTransform', repeat: true,
    description: 'during G / R / S: type an exact amount (units, degrees, factor; - flips the sign, Backspace deletes), shown in the status line as typed; with no axis a move goes along x',
  },
  { kind: 'press', group: 'Transform', keys: ['Enter'], action: 'applyTransform', when: 'modalTransform', description: 'apply the transform (one undo step); a left click does too' },
  { kind: 'press', group: 'Transform', keys: ['G', 'R', 'K', 'Space', 'Delete', 'Tab', 'D', 'E', 'C', 'W'], action: 'ignoreWhileTransforming', when: 'modalTransform', description: 'during G / R / S: ignored (apply or cancel first)' },
  { kind: 'press', group: 'Transform', keys: ['G'], action: 'beginMove', when: 'canTransform', description: 'move the selection, following the pointer (pointer over the view)' },
  { kind: 'press', group: 'Transform', keys: ['R'], action: 'beginTurn', when: 'canTransform', description: 'turn the selection about the pivot, following the pointer (about the view axis until X / Y / Z)' },
  { kind: 'pointer', group: 'Transform', label: 'Tap S', description: 'scale the selection about the pivot, following the pointer (S held with a click or drag is the group gesture)' },
  { kind: 'pointer', group: 'Transform', label: 'Wheel during G / R / S', description: 'grow or shrink the soft-selection radius (drawn as a yellow circle)' },
  { kind: 'pointer', group: 'Pose tools', label: 'Gizmo (panel: Pose tools)', description: 'drag an arrow, ring or box on the selection to move, turn or scale it along one axis (world or view axes, about the chosen pivot); hold Ctrl while dragging to snap' },
  { kind: 'pointer', group: 'Pose tools', label: 'Mirror X / Y / Z (panel)', description: 'every edit also moves each moved vertex\'s mirror partner by the mirrored displacement; vertices on the plane stay on it; the status line counts the unpaired ones' },
  { kind: 'pointer', group: 'Pose tools', label: 'Soft radius, Falloff (panel)', description: 'cage vertices within the radius of the selection move with it, weighted by the falloff (smooth, linear, sharp, constant) of their distance' },
  { kind: 'pointer', group: 'Camera', label: 'Drag empty space', description: 'orbit the camera (right-drag: pan, wheel / pinch: zoom)' },
  { kind: 'pointer', group: 'Cage handles', label: 'Drag a cage vertex', description: 'move it in the view plane; if it is selected, move the whole selection' },
  {
    kind: 'hold', group: 'Cage handles', keys: ['J'], mode: 'joint', label: 'Hold J + click',
    description: 'make the nearest cage vertex the joint (blue); J + click it again to clear',
  },
  {
    kind: 'hold', group: 'Cage handles', keys: ['S'], mode: 'group', label: 'Hold S + click / drag',
    description: 'a tap of S alone scales the selection instead (Transform); click: select the group (green), the cage vertices edge-connected to the one nearest the click and closer to the click than the joint is; drag: also turn the group about the joint in the view plane, scaling it by the ratio of drag lengths',
  },
  { kind: 'pointer', group: 'Selection', label: 'Shift + drag', description: 'add the cage vertices inside the rectangle to the selection' },
  { kind: 'pointer', group: 'Selection', label: 'Shift + click', description: 'add or remove one cage vertex' },
  {
    kind: 'press', group: 'Edit cage', keys: ['Tab'], action: 'toggleEditCage', when: 'scene', overControls: true,
    description: 'edit the rest cage (drags and the posing tools move it, the mesh stays) / bind the edited cage and pose again; the pose and keys follow as displacements from the rest cage. Works with a panel button, checkbox or list focused; in a text or number field Tab moves to the next field',
  },
  { kind: 'press', group: 'Edit cage', keys: ['D'], action: 'subdivideFaces', when: 'editingCage', description: 'subdivide the selected faces (those with all three corners selected); neighbours are split to stay conforming' },
  { kind: 'press', group: 'Edit cage', keys: ['E'], action: 'splitEdge', when: 'editingCage', description: 'split the edge between the two selected cage vertices at its midpoint' },
  { kind: 'press', group: 'Edit cage', keys: ['C'], action: 'collapseEdge', when: 'editingCage', description: 'collapse the edge between the two selected cage vertices (refused, with the reason, where the cage would pinch or fold)' },
  { kind: 'press', group: 'Edit cage', keys: ['X'], action: 'dissolveVertex', when: 'editingCage', description: 'dissolve the selected cage vertex of valence 3 (its three faces become one)' },
  {
    kind: 'press', group: 'Edit cage', keys: ['W'], action: 'regenerateRegion', when: 'editingCage',
    description: 'regenerate the selected faces denser (Region density: ×4 or ×16 faces) and shrink-wrap them onto the mesh; the rest of the cage stays as it is (Esc cancels)',
  },
  { kind: 'press', group: 'Undo', keys: ['Ctrl+Z'], action: 'undo', repeat: true, description: 'undo the last cage edit (drag, stretch, reset, topology edit; after leaving edit cage mode, the whole edit: the cage from before is bound again) or key edit (Cmd+Z on macOS)' },
  { kind: 'press', group: 'Undo', keys: ['Ctrl+Shift+Z', 'Ctrl+Y'], action: 'redo', repeat: true, description: 'redo what was undone' },
  { kind: 'press', group: 'Animation', keys: ['K'], action: 'addKey', when: 'scene', description: 'store the pose as a key at the playhead (an edit while the playhead is on a key updates it)' },
  { kind: 'press', group: 'Animation', keys: ['Space'], action: 'togglePlay', when: 'scene', description: 'play / pause the animation' },
  { kind: 'pointer', group: 'Animation', label: 'Timeline', description: 'drag to scrub (snapped to the frame grid); click a key marker to jump to it and select it; drag a marker to move its key in time' },
  { kind: 'press', group: 'Animation', keys: ['Delete', 'Backspace'], action: 'removeKey', when: 'keySelected', repeat: true, description: 'remove the selected key' },
  // Esc does one thing at a time, the first of these that applies.
  { kind: 'press', group: 'General', keys: ['Esc'], action: 'cancelTransform', when: 'modalTransform', description: 'cancel the G / R / S transform: the cage is exactly as before; a right click does too' },
  { kind: 'press', group: 'General', keys: ['Esc'], action: 'cancelTask', when: 'taskRunning', description: 'cancel the running action (opening, generating, binding, exporting; what was shown stays)' },
  { kind: 'press', group: 'General', keys: ['Esc'], action: 'cancelGesture', when: 'gesture', description: 'cancel the drag in progress (the cage goes back)' },
  { kind: 'press', group: 'General', keys: ['Esc'], action: 'closeHelp', when: 'helpShown', description: 'close the list of gestures' },
  { kind: 'press', group: 'General', keys: ['Esc'], action: 'clearHandles', when: 'handles', description: 'clear the joint and the selection' },
  { kind: 'press', group: 'General', keys: ['?'], action: 'toggleHelp', description: 'show or hide the list of gestures' },
];
