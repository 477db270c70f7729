import { codeEditorKeysNote } from '../../core/codeEditor';
import type { Stage } from './state';

const el = <K extends keyof HTMLElementTagNameMap>(tag: K, className: string, text?: string): HTMLElementTagNameMap[K] => {
  const e = document.createElement(tag);
  e.className = className;
  if (text !== undefined) e.textContent = text; // text only: nothing is parsed as HTML
  return e;
};
const button = (className: string, text: string, title: string) => Object.assign(el('button', className, text), { type: 'button', title });

export type EditorLayout = ReturnType<typeof createEditorLayout>;

/** The page's DOM: the code pane (stage tabs, tools, editor, log) beside the view and its actions. */
export function createEditorLayout(host: HTMLElement) {
  const root = el('div', 'editor-layout');
  const code = el('div', 'editor-code');
  const toolbar = el('div', 'editor-toolbar');
  const tabs = el('div', 'editor-tabs');
  tabs.setAttribute('role', 'group');
  tabs.setAttribute('aria-label', 'Shader stage');
  const tab: Record<Stage, HTMLButtonElement> = {
    fragment: button('editor-tab', 'Fragment', 'Show the fragment shader'),
    vertex: button('editor-tab', 'Vertex', 'Show the vertex shader'),
  };
  tabs.append(tab.fragment, tab.vertex);
  const jump = el('select', 'editor-jump');
  jump.setAttribute('aria-label', 'Jump to a function');
  const compile = button('editor-compile', 'Compile ⌃↵', 'Compile now (Ctrl+Enter; edits also compile as you pause typing)');
  const reset = button('editor-reset', 'Reset', 'Back to the starting shader of this material or template');
  toolbar.append(tabs, jump, compile, reset);
  const editorHost = el('div', 'editor-cm');
  const log = el('div', 'editor-log');
  log.tabIndex = 0; // it scrolls: reachable from the keyboard (axe: scrollable-region-focusable)
  log.setAttribute('role', 'status');
  log.setAttribute('aria-live', 'polite');
  code.append(toolbar, editorHost, codeEditorKeysNote('compiles'), log);

  const view = el('div', 'editor-view');
  const canvasHost = el('div', 'editor-canvas');
  const note = el('div', 'lab-overlay-note editor-programs');
  const actions = el('div', 'editor-actions');
  const copy = button('editor-copy', 'Copy as module', 'A standalone ES module that builds this THREE.ShaderMaterial (free mode)');
  const png = button('editor-png', 'Download PNG', 'Save the view as a PNG image');
  actions.append(copy, png);
  const exported = el('div', 'editor-export');
  exported.hidden = true;
  const exportHead = el('div', 'editor-export-head');
  const exportTitle = el('span', 'editor-export-title', 'Your module');
  const download = Object.assign(el('a', 'editor-download', 'Download .js'), { download: 'shader-material.js' });
  const close = button('editor-export-close', 'Close', 'Hide the exported module');
  exportHead.append(exportTitle, download, close);
  const exportText = el('textarea', 'editor-export-text');
  exportText.readOnly = true;
  exportText.spellcheck = false;
  exportText.setAttribute('aria-label', 'Exported ES module');
  exported.append(exportHead, exportText);
  close.addEventListener('click', () => (exported.hidden = true));
  canvasHost.append(note, actions);
  view.append(canvasHost, exported);
  root.append(code, view);
  host.append(root);

  return {
    root, tab, jump, compile, reset, editorHost, log, canvasHost, note, copy, png, exported, exportText, download,
    /** Marks the tab of the stage shown. */
    showStage(stage: Stage) {
      for (const s of ['fragment', 'vertex'] as const) tab[s].setAttribute('aria-pressed', String(s === stage));
    },
    /** The jump menu: one entry per function definition (line numbers 1-based). */
    setFunctions(fns: { name: string; line: number }[]) {
      const head = Object.assign(el('option', '', `Jump to a function (${fns.length})`), { value: '' });
      jump.replaceChildren(head, ...fns.map((f) => Object.assign(el('option', '', f.name), { value: String(f.line) })));
    },
    remove: () => root.remove(),
  };
}
