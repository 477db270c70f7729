import './editor.css';
import { addSchemaControls, createPanel } from '../../core/controls';
import { meta } from './meta';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { createViewport } from '../../core/viewport';
import { wireExport } from './exportActions';
import { createGuardCheck } from './guardCheck';
import { createEditorLayout } from './layout';
import { createSession } from './session';
import { createEditorStage } from './stage3d';
import { EDITOR_SCHEMA, type Shape, type Stage } from './state';
import { freeTarget, libraryTarget } from './target';
import { freeTemplate } from './template';
import { createUniformPanel } from './uniformPanel';
import { urlEdits } from './urlEdits';
// The course's note on this page: a file of its own in a build (no-inline: a data: URL cannot be opened from a link).
import notes from '../../../../docs/notes/06-coordinates-normals.md?url&no-inline';

/** The page's "rendered" signal (document.body.dataset.rendered), raised once a mount's first frame is drawn. */
export const RENDERED_SIGNAL = 'editor';

function mount(ctx: PageContext): () => void {
  const state = createPageState(ctx, 'Shader editor', EDITOR_SCHEMA);
  ctx.report(state.problems);
  const v = state.values as { mode: 'library' | 'free'; material: 'PhongModelMaterial'; shape: Shape; lights: boolean; stage: Stage };
  const layout = createEditorLayout(ctx.viewport);
  const view = createViewport(layout.canvasHost, { antialias: true });
  const stage = createEditorStage(view, v.shape);
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const gui = createPanel(ctx.panel, 'Shader editor');
  const edits = urlEdits(state);
  const guard = createGuardCheck(view.renderer, stage.scene, stage.camera);
  const session = createSession(
    { ctx, layout, renderer: view.renderer, render: stage.render, check: guard.run, setMaterial: (m) => (stage.mesh.material = m), panel: (write) => createUniformPanel(gui, write) },
    edits,
    v.stage,
  );
  const targetFor = () => (v.mode === 'free' ? freeTarget(v.lights) : libraryTarget(v.material));

  addSchemaControls(gui, EDITOR_SCHEMA, v, (name, value) => {
    const was = { ...v };
    if (!state.set(name, value)) return false;
    if (name === 'shape') stage.setShape(v.shape);
    else if (name === 'stage') session.show(v.stage);
    else if (name === 'lights' && session.target().free) {
      // The switch swaps the template for its lit twin while the text is still the template.
      const untouched = session.texts().fragment === freeTemplate(was.lights).fragment;
      session.target().free!.setLights(v.lights);
      if (untouched) session.setText('fragment', freeTemplate(v.lights).fragment);
      session.compile();
    } else if (name === 'mode' || name === 'material') {
      edits.clear();
      session.load(targetFor(), false);
    }
    state.save();
  }, { skip: ['stage'] });

  for (const s of ['fragment', 'vertex'] as const)
    layout.tab[s].addEventListener('click', () => {
      state.set('stage', s);
      state.save();
      session.show(s);
    });
  layout.compile.addEventListener('click', () => session.compile());
  layout.reset.addEventListener('click', () => {
    const o = session.target().originals();
    session.setText('vertex', o.vertex);
    session.setText('fragment', o.fragment);
    session.compile();
  });
  layout.jump.addEventListener('change', () => layout.jump.value && session.editor.revealLine(Number(layout.jump.value)));
  const unwireExport = wireExport(ctx, layout, session, { canvas: view.canvas, camera: stage.camera, shape: () => v.shape });

  session.load(targetFor(), true);
  const stop = view.loop(() => {
    if (session.busy()) return; // a program or value not yet checked is never drawn
    stage.render();
    layout.note.textContent = `${view.renderer.info.programs?.length ?? 0} programs compiled`;
    rendered.raise();
  });
  return () => {
    rendered.clear();
    stop();
    unwireExport();
    session.dispose();
    guard.dispose();
    gui.destroy();
    stage.dispose();
    view.dispose();
    layout.remove();
  };
}

export const page: LabPage = {
  ...meta,
  notes,
  schemas: [{ owner: 'Shader editor', prefix: '', schema: EDITOR_SCHEMA }],
  mount,
};
