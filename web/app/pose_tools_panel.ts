// The panel's "Pose tools" folder: mirror editing, soft selection, the pivot and the gizmo. The
// settings object is the interaction's own (interaction/pose_tools.ts owns its type and defaults);
// the folder edits it in place and says when it changed.
import type GUI from 'lil-gui';
import { FALLOFF_LABELS, PIVOT_LABELS, type PoseToolSettings } from './interaction/pose_tools';

export function addPoseToolsFolder(gui: GUI, settings: PoseToolSettings, changed: () => void): GUI {
  const folder = gui.addFolder('Pose tools');
  folder.add(settings, 'mirror', { Off: 'off', X: 'x', Y: 'y', Z: 'z' }).name('Mirror').onChange(changed);
  folder.add(settings, 'softRadius').min(0).step(0.001).name('Soft radius (0 off)').onFinishChange(changed);
  folder.add(settings, 'falloff', FALLOFF_LABELS).name('Falloff').onChange(changed);
  folder.add(settings, 'pivot', PIVOT_LABELS).name('Pivot').onChange(changed);
  folder.add(settings, 'gizmo', { Off: 'off', Move: 'translate', Turn: 'rotate', Scale: 'scale' }).name('Gizmo').onChange(changed);
  folder.add(settings, 'gizmoSpace', { World: 'world', View: 'view' }).name('Gizmo axes').onChange(changed);
  folder.add(settings, 'snapMove', 0.001, 1, 0.001).name('Ctrl snap (units)');
  folder.add(settings, 'snapDegrees', 1, 90, 1).name('Ctrl snap (°)');
  return folder;
}
