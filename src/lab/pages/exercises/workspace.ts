import { codeEditorKeysNote, createCodeEditor, type CodeEditor, type EditorDiagnostic } from '../../core/codeEditor';
import type { CompileFailure } from '../../../course/grader';
import type { Exercise, ShaderPair } from '../../../course/format';
import { button, el } from './ui';

export interface WorkspaceActions {
  check(): void;
  edited(): void;
  hint(): void;
  solution(): void;
  reset(): void;
  share(): void;
}

export interface Workspace {
  setExercise(ex: Exercise, index: number, count: number, setTitle: string): void;
  code(): ShaderPair;
  setCode(code: ShaderPair): void;
  showHints(hints: readonly string[], total: number): void;
  /** The solution button's label: show it, or go back to the student's code. */
  setSolutionShown(shown: boolean): void;
  /** The compile messages at their lines; `reveal` moves the cursor to the first (on an explicit check). */
  showDiagnostics(failure: CompileFailure | null, reveal: boolean): void;
  shareResult(text: string, link: string | null): void;
  destroy(): void;
}

function editorBox(label: string, id: string): { box: HTMLElement; host: HTMLElement } {
  const box = el('section', `ex-editor ex-editor-${id}`);
  const head = el('h3', 'ex-editor-label', label);
  head.id = `ex-editor-${id}-label`;
  const host = el('div', 'ex-editor-host');
  box.append(head, host);
  return { box, host };
}

/** The statement, hints, actions and the two shader editors (CodeMirror, from the lab's core). */
export function createWorkspace(host: HTMLElement, actions: WorkspaceActions): Workspace {
  const card = el('section', 'ex-card');
  const kicker = el('p', 'ex-kicker');
  const title = el('h2', 'ex-title');
  const statement = el('p', 'ex-statement');
  const hints = el('ol', 'ex-hints');
  hints.setAttribute('aria-label', 'Hints');
  card.append(kicker, title, statement, hints);

  const bar = el('div', 'ex-toolbar');
  bar.setAttribute('role', 'toolbar');
  bar.setAttribute('aria-label', 'Exercise actions');
  const check = button('ex-btn ex-btn-primary', 'Check  ⌃↵', 'Grade your shader against the target (Ctrl+Enter in an editor)', actions.check);
  const hint = button('ex-btn', 'Hint', 'Show the next hint', actions.hint);
  const solution = button('ex-btn', 'Show solution', 'Put the reference solution in the editors (your code is kept: the same button brings it back)', actions.solution);
  const reset = button('ex-btn', 'Start over', 'Back to the starter code', actions.reset);
  const share = button('ex-btn', 'Share link', 'A link to this exercise with your code in it', actions.share);
  bar.append(check, hint, solution, reset, share);
  const shareBox = el('div', 'ex-share');
  const shareText = el('span', 'ex-share-text');
  const shareInput = el('input', 'ex-share-input');
  shareInput.readOnly = true;
  shareInput.setAttribute('aria-label', 'Share link');
  shareBox.append(shareText, shareInput);
  shareBox.hidden = true;

  const vertex = editorBox('Vertex shader', 'vertex');
  const fragment = editorBox('Fragment shader', 'fragment');
  const make = (h: HTMLElement, label: string, minLines: number): CodeEditor => createCodeEditor(h, { doc: '', ariaLabel: label, onChange: actions.edited, onRun: actions.check, minLines });
  const editors = { vertex: make(vertex.host, 'Vertex shader', 6), fragment: make(fragment.host, 'Fragment shader', 12) };
  const editorsBox = el('div', 'ex-editors');
  editorsBox.append(vertex.box, fragment.box, codeEditorKeysNote('checks'));
  host.append(card, bar, shareBox, editorsBox);

  return {
    setExercise(ex, index, count, setTitle) {
      kicker.textContent = `${setTitle} · exercise ${index + 1} of ${count}${ex.section ? ` · lecture: “${ex.section}”` : ''}`;
      title.textContent = ex.title;
      statement.textContent = ex.statement;
      shareBox.hidden = true;
    },
    code: () => ({ vertex: editors.vertex.getValue(), fragment: editors.fragment.getValue() }),
    setCode(code) {
      editors.vertex.setValue(code.vertex);
      editors.fragment.setValue(code.fragment);
    },
    showHints(shown, total) {
      hints.replaceChildren(...shown.map((h) => el('li', undefined, h)));
      hint.textContent = shown.length < total ? `Hint ${shown.length + 1} of ${total}` : 'No more hints';
      hint.disabled = shown.length >= total;
    },
    setSolutionShown(shown) {
      solution.textContent = shown ? 'Back to my code' : 'Show solution';
    },
    showDiagnostics(failure, reveal) {
      const list = (stage: string): EditorDiagnostic[] => (failure && failure.stage === stage ? failure.diagnostics : []);
      editors.vertex.setDiagnostics(list('vertex'));
      editors.fragment.setDiagnostics(list('fragment'));
      const first = failure?.diagnostics[0];
      if (reveal && first && failure && failure.stage !== 'link') editors[failure.stage].revealLine(first.line);
    },
    shareResult(text, link) {
      shareBox.hidden = false;
      shareText.textContent = text;
      shareInput.hidden = link === null;
      shareInput.value = link ?? '';
    },
    destroy() {
      editors.vertex.destroy();
      editors.fragment.destroy();
    },
  };
}
