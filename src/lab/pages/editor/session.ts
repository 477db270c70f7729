import type { Material, WebGLRenderer } from 'three';
import { createCodeEditor, type EditorDiagnostic } from '../../core/codeEditor';
import { describeDiagnostics } from '../../core/glslErrors';
import { parseUniformControls } from '../../core/uniformControls';
import type { PageContext } from '../../core/page';
import { createCompiler, type Sources } from './compiler';
import type { EditorLayout } from './layout';
import { functionsIn } from './sources';
import type { Stage } from './state';
import type { ShaderTarget } from './target';
import type { UniformPanel } from './uniformPanel';
import { createUniformWriter } from './uniformValues';
import { urlEdits } from './urlEdits';

type Deps = { ctx: PageContext; layout: EditorLayout; renderer: WebGLRenderer; render(): void; setMaterial(m: Material): void; panel(write: ReturnType<typeof createUniformWriter>['write']): UniformPanel };

/** The editing session: the text of each stage, compiling it into the target, and what the user sees of the result. */
export function createSession(d: Deps, edits: ReturnType<typeof urlEdits>, startStage: Stage) {
  let target: ShaderTarget | null = null;
  let writer = createUniformWriter({});
  const panel = d.panel((c, v) => writer.write(c, v));
  let texts: Sources = { vertex: '', fragment: '' };
  let stage = startStage;
  let diagnostics: Record<Stage, EditorDiagnostic[]> = { vertex: [], fragment: [] };
  let timer = 0;
  const editor = createCodeEditor(d.layout.editorHost, {
    doc: '',
    ariaLabel: 'Shader source',
    onChange(doc) {
      texts[stage] = doc;
      d.layout.setFunctions(functionsIn(doc));
      clearTimeout(timer);
      timer = window.setTimeout(compile, 400); // compiles as the user pauses typing
    },
    onRun: () => compile(),
  });
  const compiler = createCompiler(d.renderer, (s) => target!.apply(s), d.render);
  let compiles = 0;

  function show(s: Stage) {
    stage = s;
    editor.setValue(texts[s]);
    editor.setDiagnostics(diagnostics[s]);
    d.layout.setFunctions(functionsIn(texts[s]));
    d.layout.showStage(s);
  }

  function compile() {
    clearTimeout(timer);
    const t = target!;
    const { controls, problems } = parseUniformControls([texts.vertex, texts.fragment], t.reserved);
    for (const c of controls) writer.declare(c);
    const result = compiler.compile(texts);
    d.layout.root.dataset.compiles = String(++compiles);
    d.layout.root.dataset.compile = result.ok ? 'ok' : 'error';
    d.layout.log.classList.toggle('has-error', !result.ok);
    if (!result.ok) {
      diagnostics = result.diagnostics;
      const where = result.failure.stage === 'link' ? 'The shaders did not link' : `The ${result.failure.stage} shader did not compile`;
      const first = describeDiagnostics(result.diagnostics[result.failure.stage === 'vertex' ? 'vertex' : 'fragment']);
      d.layout.log.textContent = `${where} — still drawing the last good one.\n${first}`;
      d.ctx.report([`${where}: ${first.split('\n')[0]}`]);
      // Nothing good yet (a link made with a broken edit): draw the starting shaders meanwhile.
      if (!compiler.lastGood()) compiler.compile(t.originals());
    } else {
      diagnostics = { vertex: [], fragment: [] };
      panel.show(controls);
      d.layout.log.textContent = `Compiled. ${controls.length} uniform control${controls.length === 1 ? '' : 's'}; orbit with the mouse.`;
      d.ctx.report([...problems, ...edits.save(t.originals(), texts)]);
    }
    editor.setDiagnostics(diagnostics[stage]);
  }

  return {
    editor,
    /** Edits `t` from now on, starting from its originals (with the URL's edits on top when `fromUrl`). */
    load(t: ShaderTarget, fromUrl: boolean) {
      target?.dispose();
      writer.dispose();
      target = t;
      writer = createUniformWriter(t.material.uniforms);
      d.setMaterial(t.material);
      compiler.reset();
      const start = t.originals();
      const { sources, problems } = fromUrl ? edits.read(start) : { sources: start, problems: [] };
      if (problems.length) d.ctx.report(problems);
      texts = sources;
      diagnostics = { vertex: [], fragment: [] };
      show(stage);
      compile();
    },
    show,
    compile,
    target: () => target!,
    texts: () => texts,
    lastGood: () => compiler.lastGood(),
    uniformValues: () => panel.values(),
    setText(s: Stage, text: string) {
      texts[s] = text;
      if (s === stage) show(s);
    },
    dispose() {
      clearTimeout(timer);
      compiler.dispose();
      editor.destroy();
      panel.destroy();
      writer.dispose();
      target?.dispose();
    },
  };
}
