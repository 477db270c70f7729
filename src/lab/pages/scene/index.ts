import { renderedSignal } from '../../core/renderedSignal';
import './scene.css';
import type { DirectionalLight, Fog, Group, Light, Object3D, Scene, SpotLight } from 'three';
import { SHADOW_BUDGET } from '../../../params/lighting';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState, type PageState } from '../../core/pageState';
import { createSplitView, type SplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { AddedLights } from './addedLights';
import { drawFrame, type ViewMode } from './frame';
import { MaterialSwitch, type ThreeKind } from './materials';
import { loadModels } from './models';
import { createScenePanel } from './panel';
import { presets } from './presets';
import { Problems } from './problems';
import { createProgramOverlay } from './programs';
import { createStage } from './stage';
import { SCENE_PAGE_SCHEMA } from './state';

/** The page's "rendered" signal: document.body.dataset.rendered, set once the first frame with the models loaded is drawn. */
export const RENDERED_SIGNAL = 'scene';

const LABELS: Record<ThreeKind, string> = { MeshPhongMaterial: 'three.js — MeshPhongMaterial', 'as loaded': 'three.js — as loaded (MeshStandardMaterial)' };
const OURS_LABEL = "ours — PhongModelMaterial, brdf 'three'";

function countLights(root: Object3D): number {
  let n = 0;
  root.traverse((o) => void ((o as Light).isLight && n++));
  return n;
}

/** Pushes the page's state into the scene: which three material, added lights, shadows, fog, the split. */
function applier(state: PageState, scene: Scene, fog: Fog, added: AddedLights, materials: MaterialSwitch, split: SplitView) {
  return () => {
    const v = state.values;
    materials.three = v.three as ThreeKind;
    for (const k of ['point', 'spot', 'dir'] as const) added.set(k, v[`add.${k}`] as number);
    // The scene's own casters come first in the graph; added ones cast while our budget lasts.
    let casters = 0;
    scene.traverse((o) => {
      const l = o as Partial<SpotLight & DirectionalLight>;
      if (l.isSpotLight || l.isDirectionalLight) l.castShadow = !!v.shadows && casters++ < SHADOW_BUDGET.directionalAndSpot;
    });
    scene.fog = v.fog ? fog : null;
    split.setEnabled(v.view === 'split');
    split.setLabels(v.view === 'PhongModelMaterial' ? OURS_LABEL : LABELS[materials.three], OURS_LABEL);
  };
}

/** Loads the models into the scene (converting their materials); resolves when done, failed or not. */
async function addModels(scene: Scene, materials: MaterialSwitch, problems: Problems, alive: () => boolean): Promise<Group[]> {
  try {
    const { models, problems: failed } = await loadModels();
    if (!alive()) return [];
    for (const m of models) {
      materials.add(m);
      scene.add(m);
    }
    problems.set('models', failed);
    problems.set('materials', materials.problems);
    return models;
  } catch (e) {
    problems.set('models', [`The models did not load: ${(e as Error).message}`]);
    return [];
  }
}

function mount(ctx: PageContext): () => void {
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const problems = new Problems(ctx.report);
  const state = createPageState(ctx, 'Scene page', SCENE_PAGE_SCHEMA);
  problems.set('url', state.problems);
  const view = createViewport(ctx.viewport);
  const split = createSplitView(ctx.viewport);
  const overlay = createProgramOverlay(ctx.viewport);
  const unwatch = problems.watchShaders(view.renderer);
  const { camera, orbit } = createOrbitCamera(view, { fov: 38, far: 80 });
  camera.position.set(0.9, 2.3, 6.4);
  orbit.target.set(0.1, 0.7, -0.2);
  orbit.maxPolarAngle = Math.PI * 0.48;

  const { scene, ground } = createStage(view.renderer);
  const added = new AddedLights();
  scene.add(added, camera);
  const materials = new MaterialSwitch();
  materials.add(ground);
  problems.set('materials', materials.problems);
  const apply = applier(state, scene, scene.fog as Fog, added, materials, split);
  const panel = createScenePanel(ctx.panel, state, () => (apply(), panel.refresh()));
  apply();

  let alive = true;
  let models: Group[] | null = null;
  void addModels(scene, materials, problems, () => alive).then((m) => ((models = m), apply()));

  let frames = 0;
  const parts = { renderer: view.renderer, scene, camera, split, materials, problems };
  const stop = view.loop(() => {
    // A throw would end the animation loop: reported instead, and the next frame tries again.
    try {
      orbit.update();
      if (state.values.turntable) models?.forEach((m, i) => (m.rotation.y += i % 2 ? -0.004 : 0.004));
      overlay.show(drawFrame(parts, state.values.view as ViewMode), countLights(scene), ++frames);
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
    for (const k of ['point', 'spot', 'dir'] as const) added.set(k, 0);
    materials.dispose();
    ground.geometry.dispose();
    (ground.material as { dispose(): void }).dispose();
    view.dispose();
  };
}

export const page: LabPage = {
  id: 'scene',
  title: 'Scene',
  order: 5,
  description:
    "The drop-in, demonstrated: glTF models (CC0, @pmndrs/assets) under three's five light kinds, with shadows and fog. Left, every mesh with three's MeshPhongMaterial; right, the same meshes converted to ours by convertToPhongModel. Add lights and watch the program counts.",
  presets,
  schemas: [{ owner: 'Scene page', prefix: '', schema: SCENE_PAGE_SCHEMA }],
  mount,
};
