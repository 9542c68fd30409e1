// TaskRunner and the status line: a note made while an action runs (e.g. the up axis chosen for
// the file) is still shown when the action ends with "ready", and the next action starts clean.
import { describe, expect, it } from 'vitest';
import { TaskRunner } from '../../web/app/task_runner';
import { StatusLine } from '../../web/app/status_line';
import type { CoreWorkerPool } from '../../web/core/worker_pool';
import type { MessageBanner } from '../../web/app/message_banner';

/** The part of an element the status line writes. */
function fakeElement() {
  return { textContent: '', dataset: {} as Record<string, string>, appendChild() {} } as unknown as HTMLElement;
}

function setUp() {
  const element = fakeElement();
  const status = new StatusLine(element);
  const errors: string[] = [];
  const banner = { clearError() {}, error: (m: string) => errors.push(m) } as unknown as MessageBanner;
  const pool = { cancelAll() {} } as unknown as CoreWorkerPool;
  return { element, status, errors, runner: new TaskRunner(pool, status, banner) };
}

describe('TaskRunner', () => {
  it('keeps a note made during an action after the action ends with "ready"', async () => {
    const { element, status, runner } = setUp();
    await runner.run('Opening man.obj', {}, async () => {
      status.done('man.obj: 100 vertices', 12);
      status.note('Opened Z-up (the mesh is taller along z); change it under File > Up axis.');
      status.progress('binding…');
    });
    expect(element.textContent).toContain('ready in');
    expect(element.textContent).toContain('man.obj: 100 vertices in 12 ms');
    expect(element.textContent).toContain('Opened Z-up');
    expect(element.textContent!.indexOf('ready')).toBeLessThan(element.textContent!.indexOf('Opened Z-up'));
  });

  it('starts the next action without the last one\'s note; a note made after an action replaces it', async () => {
    const { element, status, runner } = setUp();
    await runner.run('first', {}, async () => status.note('a note of the first action'));
    await runner.run('second', {}, async () => {});
    expect(element.textContent).toContain('ready');
    expect(element.textContent).not.toContain('a note of the first action');
    status.note('Moved 4 cage vertices (Ctrl+Z to undo).');
    expect(element.textContent).toContain('Moved 4 cage vertices');
    status.note('Undid vertex drag.');
    expect(element.textContent).not.toContain('Moved 4');
  });

  it('keeps the note when the action fails, after the failure', async () => {
    const { element, status, runner, errors } = setUp();
    const ok = await runner.run('Opening bad.obj', {}, async () => {
      status.note('a note before the failure');
      throw new Error('line 3: not a number');
    });
    expect(ok).toBe(false);
    expect(errors).toEqual(['line 3: not a number']);
    expect(element.textContent).toContain('failed: line 3: not a number');
    expect(element.textContent).toContain('a note before the failure');
  });
});
