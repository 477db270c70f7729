import { EditorState, type StateEffect } from '@codemirror/state';
import { EditorView, keymap, lineNumbers, highlightActiveLine, highlightActiveLineGutter, drawSelection } from '@codemirror/view';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { bracketMatching, indentOnInput, StreamLanguage, syntaxHighlighting, HighlightStyle } from '@codemirror/language';
import { setDiagnostics, lintGutter, type Diagnostic } from '@codemirror/lint';
import { shader } from '@codemirror/legacy-modes/mode/clike';
import { tags as t } from '@lezer/highlight';
import { inlineMessages, setInlineMessages } from './inlineMessages';
import './codeEditor.css';

/** One compile message at a line of the editor's own text (1-based line and column). */
export interface EditorDiagnostic {
  line: number;
  column?: number;
  message: string;
  severity: 'error' | 'warning';
}

export interface CodeEditorOptions {
  doc: string;
  /** Called with the whole text after every edit. */
  onChange?(doc: string): void;
  /** Ctrl/Cmd+Enter: the "compile now" key. */
  onRun?(): void;
  /** The editor's accessible name ("Fragment shader"). */
  ariaLabel: string;
  /** Lines the editor shows at least before it scrolls (default 15). */
  minLines?: number;
}

export interface CodeEditor {
  getValue(): string;
  /** Replaces the whole text (does not call onChange). */
  setValue(s: string): void;
  /** Replaces the diagnostics shown; [] clears them. Lines outside the text are clamped to it. */
  setDiagnostics(list: readonly EditorDiagnostic[]): void;
  /** Puts the cursor at the start of `line` (1-based) and scrolls it into view. */
  revealLine(line: number): void;
  focus(): void;
  destroy(): void;
  /** The CodeMirror view, for tests and advanced use. */
  readonly view: EditorView;
}

// The lab's palette (style.css: --accent, --accent-2…) for GLSL's token kinds.
const labHighlight = HighlightStyle.define([
  { tag: t.keyword, color: '#c792ea' },
  { tag: [t.typeName, t.standard(t.variableName)], color: '#6cb6ff' },
  { tag: [t.number, t.bool, t.atom], color: '#f78c6c' },
  { tag: t.string, color: '#c3e88d' },
  { tag: [t.comment, t.lineComment, t.blockComment], color: '#6b7588', fontStyle: 'italic' },
  { tag: t.meta, color: '#f4b860' },
  { tag: [t.operator, t.punctuation], color: '#9aa3b2' },
  { tag: t.variableName, color: '#d6deeb' },
]);

const glsl = StreamLanguage.define(shader);

/** A CodeMirror 6 editor for GLSL in the lab's dark theme, with inline compile diagnostics. */
export function createCodeEditor(parent: HTMLElement, opts: CodeEditorOptions): CodeEditor {
  let silent = false;
  const minLines = opts.minLines ?? 15;
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc: opts.doc,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        highlightActiveLine(),
        drawSelection(),
        history(),
        indentOnInput(),
        bracketMatching(),
        glsl,
        syntaxHighlighting(labHighlight),
        lintGutter(),
        inlineMessages,
        EditorState.tabSize.of(2),
        keymap.of([{ key: 'Mod-Enter', preventDefault: true, run: () => (opts.onRun?.(), true) }, ...defaultKeymap, ...historyKeymap, indentWithTab]),
        // CodeMirror rewrites its root's class list on updates: the class is given as an attribute it keeps.
        EditorView.editorAttributes.of({ class: 'lab-code-editor' }),
        // tabindex: the content is focusable already (contenteditable); said explicitly, axe sees its scroller is keyboard-reachable.
        EditorView.contentAttributes.of({ 'aria-label': opts.ariaLabel, spellcheck: 'false', autocapitalize: 'off', autocorrect: 'off', tabindex: '0' }),
        EditorView.theme({ '.cm-scroller': { minHeight: `calc(${minLines} * 1.5em + 8px)` } }),
        EditorView.updateListener.of((u) => {
          if (u.docChanged && !silent) opts.onChange?.(u.state.doc.toString());
        }),
      ],
    }),
  });

  const toDiagnostic = (d: EditorDiagnostic): Diagnostic => {
    const doc = view.state.doc;
    const line = doc.line(Math.min(Math.max(1, Math.round(d.line)), doc.lines));
    const from = Math.min(line.from + Math.max(0, (d.column ?? 1) - 1), line.to);
    // The whole rest of the line: drivers give a column rarely and a token never.
    return { from, to: Math.max(line.to, from), severity: d.severity, message: d.message };
  };

  const editor: CodeEditor = {
    view,
    getValue: () => view.state.doc.toString(),
    setValue(s) {
      silent = true;
      try {
        view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: s } });
      } finally {
        silent = false;
      }
    },
    setDiagnostics(list) {
      const diagnostics = list.map(toDiagnostic);
      const lint = setDiagnostics(view.state, diagnostics);
      const inline = diagnostics.map((d) => ({ pos: view.state.doc.lineAt(d.from).to, text: d.message, severity: d.severity as 'error' | 'warning' }));
      view.dispatch({ effects: [...(lint.effects as readonly StateEffect<unknown>[]), setInlineMessages.of(inline)] });
    },
    revealLine(line) {
      const doc = view.state.doc;
      const at = doc.line(Math.min(Math.max(1, line), doc.lines)).from;
      view.dispatch({ selection: { anchor: at }, effects: EditorView.scrollIntoView(at, { y: 'start', yMargin: 40 }) });
      view.focus();
    },
    focus: () => view.focus(),
    destroy: () => view.destroy(),
  };
  // Tools and tests reach the editor from its DOM (`.lab-code-editor`), as a user reaches it from the page.
  Object.defineProperty(view.dom, 'labCodeEditor', { value: editor });
  return editor;
}

/** The editor whose root element is `el` (`.lab-code-editor`), for tools and tests; undefined if none. */
export const codeEditorOf = (el: Element): CodeEditor | undefined => (el as Element & { labCodeEditor?: CodeEditor }).labCodeEditor;

/**
 * The editor's keys, as a short visible note under it: Tab indents inside the editor, so the
 * way out by keyboard (Esc, then Tab within two seconds: CodeMirror's tab-focus mode) has to
 * be said where it is needed.
 */
export function codeEditorKeysNote(runWhat: string): HTMLParagraphElement {
  const note = document.createElement('p');
  note.className = 'lab-code-keys';
  note.textContent = `Keys: Tab indents · Esc then Tab (within 2 s) leaves the editor · Ctrl+Enter ${runWhat}`;
  return note;
}
