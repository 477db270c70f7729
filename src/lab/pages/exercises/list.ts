import type { Exercise } from './types';
import { el } from './ui';

export interface ExerciseList {
  update(passed: readonly string[], current: string): void;
}

/** The exercises in the panel, numbered, the passed ones ticked, with the student's progress. */
export function createExerciseList(panel: HTMLElement, exercises: readonly Exercise[], onSelect: (id: string) => void): ExerciseList {
  const root = el('nav', 'ex-list-box');
  root.setAttribute('aria-label', 'Exercises');
  const head = el('div', 'ex-list-head');
  const title = el('h2', undefined, 'Exercises');
  const count = el('span', 'ex-list-count');
  const bar = el('div', 'ex-progress');
  bar.setAttribute('role', 'progressbar');
  bar.setAttribute('aria-label', 'Exercises passed');
  bar.setAttribute('aria-valuemin', '0');
  bar.setAttribute('aria-valuemax', String(exercises.length));
  const fill = el('div', 'ex-progress-fill');
  bar.append(fill);
  head.append(title, count);
  const list = el('ol', 'ex-list');
  const items = exercises.map((ex, i) => {
    const b = el('button', 'ex-item');
    b.type = 'button';
    b.dataset.exercise = ex.id;
    const num = el('span', 'ex-item-num', String(i + 1));
    const text = el('span', 'ex-item-text');
    text.append(el('span', 'ex-item-title', ex.title), el('span', 'ex-item-slide', ex.slide));
    const mark = el('span', 'ex-item-mark');
    b.append(num, text, mark);
    b.addEventListener('click', () => onSelect(ex.id));
    const li = el('li');
    li.append(b);
    list.append(li);
    return { ex, b, mark };
  });
  const note = el('p', 'ex-list-note', 'Progress and your code are kept in this browser (localStorage).');
  root.append(head, bar, list, note);
  panel.append(root);
  return {
    update(passed, current) {
      const done = items.filter((it) => passed.includes(it.ex.id)).length;
      count.textContent = `${done} / ${exercises.length} passed`;
      bar.setAttribute('aria-valuenow', String(done));
      fill.style.width = `${(100 * done) / exercises.length}%`;
      for (const it of items) {
        const ok = passed.includes(it.ex.id);
        it.b.classList.toggle('passed', ok);
        it.b.classList.toggle('current', it.ex.id === current);
        if (it.ex.id === current) it.b.setAttribute('aria-current', 'step');
        else it.b.removeAttribute('aria-current');
        // The button's name is its visible text, "(passed)" added for screen readers (axe: label-content-name-mismatch).
        it.mark.replaceChildren(...(ok ? ['✓', el('span', 'sr-only', ' (passed)')] : []));
      }
    },
  };
}
