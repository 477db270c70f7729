import { el } from '../../core/dom';
import type { ExerciseResult, ResultsFile } from '../../../course/resultsFormat';

/** One student's file, under the name it was loaded with (the column's heading). */
export interface StudentResults {
  name: string;
  results: ResultsFile;
}

const rowKey = (r: { set: string; id: string }) => JSON.stringify([r.set, r.id]);

/** The exercises of every file, each once, in the order the files first list them. */
function exerciseRows(students: readonly StudentResults[]): { set: string; id: string }[] {
  const rows = new Map<string, { set: string; id: string }>();
  for (const s of students) for (const e of s.results.exercises) if (!rows.has(rowKey(e))) rows.set(rowKey(e), { set: e.set, id: e.id });
  return [...rows.values()];
}

function cell(result: ExerciseResult | undefined): HTMLTableCellElement {
  const td = el('td', `teacher-cell teacher-${result?.status ?? 'absent'}`);
  if (!result) {
    td.textContent = '—';
    td.title = 'not in this file';
    return td;
  }
  const n = result.attempts.length;
  td.append(el('span', 'teacher-status', result.status), el('span', 'teacher-attempts', `${n} ${n === 1 ? 'attempt' : 'attempts'}`));
  return td;
}

/**
 * The table exercise × student: each cell the exercise's status in that student's file and
 * its number of attempts; a last row counts the passes. Every name is text (textContent):
 * file names and exercise ids come from the students' files.
 */
export function resultsTable(students: readonly StudentResults[]): HTMLTableElement {
  const table = el('table', 'teacher-table');
  table.append(el('caption', 'sr-only', 'Results: one row per exercise, one column per student file'));
  const head = el('tr');
  head.append(Object.assign(el('th', undefined, 'Exercise'), { scope: 'col' }));
  for (const s of students) head.append(Object.assign(el('th', 'teacher-student', s.name), { scope: 'col' }));
  const thead = el('thead');
  thead.append(head);
  const tbody = el('tbody');
  const rows = exerciseRows(students);
  const byKey = students.map((s) => new Map(s.results.exercises.map((e) => [rowKey(e), e])));
  for (const r of rows) {
    const tr = el('tr');
    const th = Object.assign(el('th', 'teacher-exercise'), { scope: 'row' });
    th.append(el('span', 'teacher-id', r.id), el('span', 'teacher-set', r.set));
    tr.append(th, ...byKey.map((m) => cell(m.get(rowKey(r)))));
    tbody.append(tr);
  }
  const total = el('tr', 'teacher-total');
  total.append(Object.assign(el('th', undefined, 'Passed'), { scope: 'row' }));
  for (const s of students) total.append(el('td', undefined, `${s.results.exercises.filter((e) => e.status === 'pass').length} of ${rows.length}`));
  const tfoot = el('tfoot');
  tfoot.append(total);
  table.append(thead, tbody, tfoot);
  return table;
}
