import { fromFile, type Loaded } from '../../../course/load';
import { button, el } from './ui';

/**
 * "Open exercise file" (a file input), drag and drop onto the page, and "Export results":
 * the panel's controls for sets. What a refused set says is shown as text, one line a fault.
 */
export function createSetControls(panel: HTMLElement, dropTarget: HTMLElement, actions: { loaded(l: Loaded): void; exportResults(): void }) {
  const box = el('section', 'ex-sets');
  box.setAttribute('aria-label', 'Exercise sets');
  const label = el('label', 'ex-btn ex-open', 'Open exercise file');
  const input = el('input', 'ex-open-input');
  input.type = 'file';
  input.accept = '.json,application/json';
  label.append(input);
  const exportButton = button('ex-btn ex-export', 'Export results', 'Download shading-lab-results.json: every exercise’s status and the code of each attempt', actions.exportResults);
  const message = el('div', 'ex-set-message');
  message.setAttribute('aria-live', 'polite');
  box.append(label, exportButton, el('p', 'ex-drop-note', 'or drop a set’s .json file on the page'), message);
  panel.append(box);

  const open = async (file: File | undefined) => {
    if (file) actions.loaded(await fromFile(file));
  };
  input.addEventListener('change', () => {
    void open(input.files?.[0]).then(() => (input.value = ''));
  });
  const over = (e: DragEvent) => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    e.preventDefault();
    dropTarget.classList.add('ex-dropping');
  };
  const leave = () => dropTarget.classList.remove('ex-dropping');
  const drop = (e: DragEvent) => {
    leave();
    if (!e.dataTransfer?.files.length) return;
    e.preventDefault();
    void open(e.dataTransfer.files[0]);
  };
  dropTarget.addEventListener('dragover', over);
  dropTarget.addEventListener('dragleave', leave);
  dropTarget.addEventListener('drop', drop);

  return {
    /** What the last load said: '' clears; a refusal lists its faults. */
    say(title: string, lines: readonly string[] = [], refused = false): void {
      message.classList.toggle('ex-set-refused', refused);
      const list = el('ul');
      list.append(...lines.map((l) => el('li', undefined, l)));
      message.replaceChildren(...(title ? [el('p', undefined, title)] : []), ...(lines.length ? [list] : []));
    },
  };
}
