import type { Material, WebGLRenderer } from 'three';
import { createCodeEditor, type CodeEditor, type EditorDiagnostic } from '../../core/codeEditor';
import type { PageContext } from '../../core/page';
import { createCompiler, type Sources } from './compiler';
import { compileAndShow } from './compileAndShow';
import type { EditorLayout } from './layout';
import { functionsIn } from './sources';
import type { Stage } from './state';
import type { ShaderTarget } from './target';
import type { UniformPanel } from './uniformPanel';
import { createUniformWriter, type ControlValue } from './uniformValues';
import type { GuardProblem } from './guardCheck';
import type { UniformControl } from '../../core/uniformControls';
import type { urlEdits } from './urlEdits';

export type SessionDeps = {
  ctx: PageContext;
  layout: EditorLayout;
  renderer: WebGLRenderer;
  render(): void;
  /** The guard's check draw of the view's scene (guardCheck.ts). */
  check(s: Sources): Promise<GuardProblem | null>;
  setMaterial(m: Material): void;
  panel(write: ReturnType<typeof createUniformWriter>['write']): UniformPanel;
};

/** What a session holds while the user edits: read and written by compileAndShow. */
export interface SessionCore {
  d: SessionDeps;
  edits: ReturnType<typeof urlEdits>;
  editor: CodeEditor;
  compiler: ReturnType<typeof createCompiler>;
  panel: UniformPanel;
  writer: ReturnType<typeof createUniformWriter>;
  target: ShaderTarget | null;
  texts: Sources;
  stage: Stage;
  diagnostics: Record<Stage, EditorDiagnostic[]>;
  /** What loading said (a URL edit refused): kept in the status through the first compile's report. */
  notices: string[];
  compiles: number;
  /** The panel is showing the controls of a compile that was just checked: its writes need no check. */
  showing: boolean;
  /** Compiles and checks queued or running: the view does not draw meanwhile (a new program or value is not drawn before its check). */
  busy: number;
  disposed: boolean;
}

/**
 * A control's write, checked: a uniform can be a loop's bound, so a new value is drawn by
 * the guard's check before the view draws it; a value that makes the loops too long is put
 * back and said why. `run` queues the check behind the compiles.
 */
function checkedWrite(s: SessionCore, run: (task: () => Promise<void>) => void) {
  const accepted = new Map<string, ControlValue>();
  return (c: UniformControl, v: ControlValue) => {
    const before = accepted.get(c.name);
    if (s.showing || before === undefined || JSON.stringify(before) === JSON.stringify(v)) {
      s.writer.write(c, v);
      accepted.set(c.name, v);
      return;
    }
    run(async () => {
      const back = accepted.get(c.name)!;
      s.writer.write(c, v);
      const problem = await s.compiler.recheck(s.compiler.lastGood() ?? s.texts);
      if (s.disposed) return;
      if (!problem) accepted.set(c.name, v);
      else {
        s.writer.write(c, back);
        const said = `${c.name} = ${JSON.stringify(v)} was not drawn: ${problem.message} ${c.name} is back to ${JSON.stringify(back)}.`;
        s.d.layout.root.dataset.uniformGuard = String(Number(s.d.layout.root.dataset.uniformGuard ?? 0) + 1);
        s.d.layout.log.textContent = said;
        s.d.ctx.report([said]);
      }
      s.d.render(); // over the check's corner
    });
  };
}

/** The editing session: the text of each stage, compiling it into the target, and what the user sees of the result. */
export function createSession(d: SessionDeps, edits: ReturnType<typeof urlEdits>, startStage: Stage) {
  let timer = 0;
  // One compile or check at a time, in order; the view is paused while any is queued.
  let chain = Promise.resolve();
  // data-busy on the layout while any is queued: the page's signal that what it shows is settled.
  const busy = (by: number) => {
    s.busy += by;
    if (s.busy > 0) d.layout.root.dataset.busy = 'true';
    else delete d.layout.root.dataset.busy;
  };
  const run = (task: () => Promise<void>) => {
    busy(1);
    chain = chain
      .then(() => (s.disposed ? undefined : task()))
      .catch((e: unknown) => void (s.disposed || d.ctx.report([`The shader editor failed: ${(e as Error).message}`])))
      .finally(() => busy(-1));
  };
  let compileQueued = false;
  const compile = () => {
    clearTimeout(timer);
    if (compileQueued) return; // the queued one reads the texts when it starts
    compileQueued = true;
    run(async () => {
      compileQueued = false;
      await compileAndShow(s);
    });
  };
  const editor = createCodeEditor(d.layout.editorHost, {
    doc: '',
    ariaLabel: 'Shader source',
    onChange(doc) {
      s.texts[s.stage] = doc;
      d.layout.setFunctions(functionsIn(doc));
      clearTimeout(timer);
      timer = window.setTimeout(compile, 400); // compiles as the user pauses typing
    },
    onRun: compile,
  });
  const s: SessionCore = {
    d, edits, editor,
    compiler: createCompiler(d.renderer, (src) => s.target!.apply(src), d.render, d.check),
    panel: d.panel((c, v) => write(c, v)),
    writer: createUniformWriter({}),
    target: null,
    texts: { vertex: '', fragment: '' },
    stage: startStage,
    diagnostics: { vertex: [], fragment: [] },
    notices: [],
    compiles: 0,
    showing: false,
    busy: 0,
    disposed: false,
  };
  const write = checkedWrite(s, run);
  const show = (stage: Stage) => {
    s.stage = stage;
    editor.setValue(s.texts[stage]);
    editor.setDiagnostics(s.diagnostics[stage]);
    d.layout.setFunctions(functionsIn(s.texts[stage]));
    d.layout.showStage(stage);
  };

  return {
    editor, show, compile,
    /** Edits `t` from now on, starting from its originals (with the URL's edits on top when `fromUrl`). */
    load(t: ShaderTarget, fromUrl: boolean) {
      run(async () => {
        load(t, fromUrl);
        await compileAndShow(s);
      });
    },
    /** A compile or check is queued or running: the view must not draw (index.ts). */
    busy: () => s.busy > 0,
    target: () => s.target!,
    texts: () => s.texts,
    lastGood: () => s.compiler.lastGood(),
    uniformValues: () => s.panel.values(),
    setText(stage: Stage, text: string) {
      s.texts[stage] = text;
      if (stage === s.stage) show(stage);
    },
    dispose() {
      s.disposed = true;
      clearTimeout(timer);
      s.compiler.dispose();
      editor.destroy();
      s.panel.destroy();
      s.writer.dispose();
      s.target?.dispose();
    },
  };

  function load(t: ShaderTarget, fromUrl: boolean) {
    s.target?.dispose();
    s.writer.dispose();
    s.target = t;
    s.writer = createUniformWriter(t.material.uniforms);
    d.setMaterial(t.material);
    s.compiler.reset();
    const start = t.originals();
    const { sources, problems } = fromUrl ? edits.read(start) : { sources: start, problems: [] };
    s.notices = problems;
    s.texts = sources;
    s.diagnostics = { vertex: [], fragment: [] };
    show(s.stage);
  }
}
