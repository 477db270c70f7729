import type { Graded } from '../../../course/grader';
import { setOf, type Progress } from '../../../course/progress';
import type { ShownSet } from './catalog';
import { el } from './ui';

export interface ExerciseList {
  /** The sets' exercises, numbered per set; the passed ones ticked; the current set's count. */
  render(sets: readonly ShownSet[], progress: Progress, current: Graded): void;
}

/** The exercises in the panel, one list per set, with the student's progress in the current set. */
export function createExerciseList(host: HTMLElement, onSelect: (setKey: string, id: string) => void): ExerciseList {
  const root = el('nav', 'ex-list-box');
  root.setAttribute('aria-label', 'Exercises');
  const head = el('div', 'ex-list-head');
  const count = el('span', 'ex-list-count');
  const bar = el('div', 'ex-progress');
  bar.setAttribute('role', 'progressbar');
  bar.setAttribute('aria-label', 'Exercises passed');
  bar.setAttribute('aria-valuemin', '0');
  const fill = el('div', 'ex-progress-fill');
  bar.append(fill);
  head.append(el('h2', undefined, 'Exercises'), count);
  const groups = el('div', 'ex-list-groups');
  const note = el('p', 'ex-list-note', 'Progress and your code are kept in this browser (localStorage), per set.');
  root.append(head, bar, groups, note);
  host.append(root);

  return {
    render(sets, progress, current) {
      groups.replaceChildren(
        ...sets.map((s) => {
          const passed = setOf(progress, s.key).passed;
          const group = el('section', 'ex-list-group');
          group.dataset.set = s.key;
          const list = el('ol', 'ex-list');
          list.setAttribute('aria-label', s.set.title);
          s.set.exercises.forEach((ex, i) => {
            const b = el('button', 'ex-item');
            b.type = 'button';
            b.dataset.exercise = ex.id;
            b.dataset.set = s.key;
            const ok = passed.includes(ex.id);
            const isCurrent = s.key === current.setKey && ex.id === current.ex.id;
            b.classList.toggle('passed', ok);
            b.classList.toggle('current', isCurrent);
            if (isCurrent) b.setAttribute('aria-current', 'step');
            const text = el('span', 'ex-item-text');
            text.append(el('span', 'ex-item-title', ex.title), el('span', 'ex-item-slide', ex.section ?? ''));
            // The button's name is its visible text, "(passed)" added for screen readers (axe: label-content-name-mismatch).
            const mark = el('span', 'ex-item-mark');
            if (ok) mark.append('✓', el('span', 'sr-only', ' (passed)'));
            b.append(el('span', 'ex-item-num', String(i + 1)), text, mark);
            b.addEventListener('click', () => onSelect(s.key, ex.id));
            const li = el('li');
            li.append(b);
            list.append(li);
          });
          group.append(el('h3', 'ex-list-set', sets.length > 1 ? `${s.set.title} (${s.source})` : s.set.title), list);
          return group;
        }),
      );
      const shown = sets.find((s) => s.key === current.setKey) ?? sets[0];
      const done = shown.set.exercises.filter((e) => setOf(progress, shown.key).passed.includes(e.id)).length;
      const total = shown.set.exercises.length;
      count.textContent = `${done} / ${total} passed`;
      bar.setAttribute('aria-valuemax', String(total));
      bar.setAttribute('aria-valuenow', String(done));
      fill.style.width = `${(100 * done) / total}%`;
    },
  };
}
