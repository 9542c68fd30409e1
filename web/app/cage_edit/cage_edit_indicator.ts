// How the page shows that edit cage mode is on: a banner across the top of the view (what the
// mode does, and that keys and the pose follow the edited cage) and a mark on the status line
// (its data-mode attribute, drawn by style.css before the status text).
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
