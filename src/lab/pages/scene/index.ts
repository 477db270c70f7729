import './scene.css';
import type { Fog, Group } from 'three';
import { meta } from './meta';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { createRendererSwitch } from '../../core/rendererSwitch';
import { AddedLights } from './addedLights';
import { stateApplier } from './applyState';
import { createSceneCamera } from './camera';
import { drawFrame, type ViewMode } from './frame';
import { createManyLights } from './manyLights';
import { MaterialSwitch } from './materials';
import { addModels } from './modelsInScene';
import { createScenePanel } from './panel';
import { presets } from './presets';
import { Problems } from './problems';
import { countLights, createProgramOverlay } from './programs';
import { createStage } from './stage';
import { SCENE_PAGE_SCHEMA } from './state';
// The course's note on this page: a file of its own in a build (no-inline: a data: URL cannot be opened from a link).
import notes from '../../../../docs/notes/07-three-lights.md?url&no-inline';

/** The page's "rendered" signal: document.body.dataset.rendered, set once the first frame with the models loaded is drawn. */
export const RENDERED_SIGNAL = 'scene';

function mount(ctx: PageContext): () => void {
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const problems = new Problems(ctx.report);
  const state = createPageState(ctx, 'Scene page', SCENE_PAGE_SCHEMA);
  problems.set('url', state.problems);
  const view = createViewport(ctx.viewport);
  const gpu = createRendererSwitch(view);
  const split = createSplitView(ctx.viewport);
  const overlay = createProgramOverlay(ctx.viewport);
  const unwatch = problems.watchShaders(view.renderer);
  const { camera, orbit } = createSceneCamera(view);

  const { scene, ground } = createStage(view.renderer);
  const added = new AddedLights();
  scene.add(added, camera);
  const materials = new MaterialSwitch();
  materials.add(ground);
  problems.set('materials', materials.problems);
  const applyScene = stateApplier({ state, scene, fog: scene.fog as Fog, added, materials, split });
  const many = createManyLights({ host: ctx.viewport, scene, materials, state, split });
  const apply = () => (applyScene(), many.apply(), gpu.set(state.values.renderer as string));
  const panel = createScenePanel(ctx.panel, state, () => (apply(), panel.refresh()));
  apply();

  let alive = true;
  let models: Group[] | null = null;
  // The models' programs are compiled in parallel before they are first drawn (a compile pass).
  void addModels(scene, materials, problems, () => alive).then((m) => ((models = m), apply(), view.precompile()));

  let frames = 0;
  const parts = { renderer: view.renderer, scene, camera, split, materials, problems };
  const stop = view.loop((t) => {
    // A throw would end the animation loop: reported instead, and the next frame tries again.
    try {
      orbit.update();
      many.frame(t);
      if (state.values.turntable) models?.forEach((m, i) => (m.rotation.y += i % 2 ? -0.004 : 0.004));
      overlay.show(drawFrame({ ...parts, renderer: gpu.renderer }, many.mode(state.values.view as ViewMode)), countLights(scene), ++frames);
      if (models) rendered.raise();
    } catch (e) {
      problems.add('render', `A frame failed: ${(e as Error).message}`);
    }
  });

  return () => {
    alive = false;
    rendered.clear();
    stop();
    unwatch();
    panel.gui.destroy();
    orbit.dispose();
    split.dispose();
    overlay.dispose();
    many.dispose();
    for (const k of ['point', 'spot', 'dir'] as const) added.set(k, 0);
    materials.dispose();
    ground.geometry.dispose();
    (ground.material as { dispose(): void }).dispose();
    gpu.dispose();
    view.dispose();
  };
}

export const page: LabPage = {
  ...meta,
  notes,
  presets,
  schemas: [{ owner: 'Scene page', prefix: '', schema: SCENE_PAGE_SCHEMA }],
  mount,
};
