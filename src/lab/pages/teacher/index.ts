import './teacher.css';
import { button, el } from '../../core/dom';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import type { Schema } from '../../../params/schema';
import { parseResults, RESULTS_FILE_NAME, RESULTS_FORMAT } from '../../../course/resultsFormat';
import { acceptDrops, readFiles, type DroppedFile } from './files';
import { resultsTable, type StudentResults } from './table';
import { meta } from './meta';

/** The page's "rendered" signal: raised once its (empty) table is on the page. */
export const RENDERED_SIGNAL = 'teacher';

/** The page keeps nothing in its URL (students' files are not put in links): any key there is reported as unknown. */
export const TEACHER_SCHEMA: Schema = {};

function intro(): HTMLElement {
  const box = el('section', 'teacher-intro');
  box.append(
    el('h2', undefined, "Students' results"),
    el('p', undefined, `Each student exports their results from the Exercises page ("Export results", a file named ${RESULTS_FILE_NAME}) and hands it in. Load the files here, several at once or by dropping them on this page: each file becomes a column, named by its file name, so rename the files after the students.`),
  );
  return box;
}

/** The panel's note: what a results file is evidence of, and what it is not. */
function caveat(): HTMLElement {
  const box = el('div', 'teacher-caveat');
  box.append(
    el('h2', undefined, 'What a results file proves'),
    el('p', undefined, "Grading runs in the student's browser, and the file is written there: it records what that browser graded and the code of each attempt, not who wrote the code, and a student can edit it. Re-grade an attempt by pasting its code into the Exercises page."),
    el('p', undefined, `Format: "${RESULTS_FORMAT}". A file that does not follow it is refused whole, with the field at fault named.`),
  );
  return box;
}

function mount(ctx: PageContext): () => void {
  const signal = renderedSignal(RENDERED_SIGNAL);
  const urlProblems = createPageState(ctx, 'Teacher page', TEACHER_SCHEMA).problems;
  const students = new Map<string, StudentResults>();
  const root = el('div', 'teacher-page');
  const input = el('input', 'teacher-input');
  input.type = 'file';
  input.multiple = true;
  input.accept = '.json,application/json';
  input.id = 'teacher-files';
  const label = el('label', 'teacher-pick', 'Open result files…');
  label.htmlFor = input.id;
  const clear = button('teacher-clear', 'Clear table', () => {
    students.clear();
    show([]);
  });
  const actions = el('div', 'teacher-actions');
  actions.append(label, input, clear, el('span', 'teacher-drop-hint', 'or drop files on this page'));
  const problems = el('ul', 'teacher-problems');
  problems.setAttribute('aria-label', 'Refused files');
  const tableBox = el('div', 'teacher-table-box');
  root.append(intro(), actions, problems, tableBox);
  ctx.viewport.append(root);
  ctx.panel.append(caveat());

  const show = (refused: string[]) => {
    problems.replaceChildren(...refused.map((m) => el('li', undefined, m)));
    ctx.report([...urlProblems, ...refused]);
    const list = [...students.values()];
    clear.disabled = list.length === 0;
    tableBox.replaceChildren(list.length ? resultsTable(list) : el('p', 'teacher-empty', 'No results loaded yet.'));
    // Tests wait on this: one more each time the page has answered a load.
    root.dataset.shown = String(Number(root.dataset.shown ?? 0) + 1);
  };
  // A refused file changes nothing: the table keeps the files that were good.
  const load = (files: DroppedFile[]) => {
    const refused: string[] = [];
    for (const f of files) {
      try {
        students.set(f.name, { name: f.name, results: parseResults(f.text) });
      } catch (e) {
        refused.push(`${f.name} refused: ${(e as Error).message}`);
      }
    }
    show(refused);
  };
  const take = (files: Iterable<File>) => void readFiles(files).then(load, (e: Error) => show([`Could not read the files: ${e.message}`]));
  input.addEventListener('change', () => {
    take(input.files ?? []);
    input.value = ''; // the same file again (corrected) is a new change
  });
  const stopDrops = acceptDrops(root, take);
  show([]);
  signal.raise();
  return () => {
    stopDrops();
    root.remove();
    signal.clear();
  };
}

export const page: LabPage = {
  ...meta,
  schemas: [{ owner: 'Teacher page', prefix: '', schema: TEACHER_SCHEMA }],
  mount,
};
