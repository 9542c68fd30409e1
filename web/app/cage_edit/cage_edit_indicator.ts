// How the page shows that edit cage mode is on: a banner across the top of the view (what the
// mode does, and that keys and the pose follow the edited cage) and a mark on the status line
// (its data-mode attribute, drawn by style.css before the status text), with the edited cage's
// counts and its live check.
import type { CageEditMode } from './cage_edit_mode';
export const EDIT_MODE_TEXT =
  'EDIT CAGE — drags move the rest cage; the mesh stays. Tab binds the edited cage and returns to posing; ' +
  'the pose and every key are kept as displacements from the rest cage, so the animation carries over.';

export class CageEditIndicator {
  private readonly badge: HTMLElement;

  constructor(
    viewport: HTMLElement,
    private readonly status: HTMLElement,
  ) {
    this.badge = document.createElement('div');
    this.badge.id = 'cage-edit-badge';
    this.badge.setAttribute('role', 'status');
    this.badge.textContent = EDIT_MODE_TEXT;
    this.badge.hidden = true;
    viewport.appendChild(this.badge);
  }

  /** Shows the mode on or off; `detail` (counts, live check) follows the mode's text. */
  show(on: boolean, detail = ''): void {
    this.badge.hidden = !on;
    this.badge.textContent = EDIT_MODE_TEXT + (detail ? '\n' + detail : '');
    if (on) this.status.dataset.mode = 'EDIT CAGE';
    else delete this.status.dataset.mode;
  }
}

/** The counts of the edited cage and what the live check found ('' outside the mode). */
export function describeEditedCage(mode: CageEditMode): string {
  const cage = mode.editedCage();
  if (!cage) return '';
  const lines = [`${cage.positions.length / 3} vertices, ${cage.triangles.length / 3} triangles`];
  const live = mode.liveCheck;
  const c = live?.contacts?.contacts;
  if (c) lines.push(`live check: ${c.outside.length} mesh vertices outside (red points) · ${c.crossing.length} cage triangles cross the mesh (red)`);
  const q = live?.tightness;
  if (q) lines.push(`tightness: mean distance ${q.meanDistance.toFixed(4)}, Hausdorff ${q.hausdorff.toFixed(4)} of the diagonal; volume ×${q.volumeRatio.toFixed(2)}`);
  return lines.join('\n');
}
