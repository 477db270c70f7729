import { PHONG_MODEL_SCHEMA } from '../../../index';
import { addSchemaControls, createPanel } from '../../core/controls';
import { meta } from './meta';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { createRendererSwitch } from '../../core/rendererSwitch';
import { createOrbitCamera } from '../../core/orbitCamera';
import { createCameraPlacer, layoutOf, SECOND_VIEWPOINT } from './camera';
import { applyColorManagement, colorsAsWritten } from './colors';
import { drawComparison } from './comparison';
import { explain, sideLabels } from './explanation';
import { addLightCostSection } from './lightCost';
import { createOverlay } from './overlay';
import { presets } from './presets';
import { BACKGROUND, createStage } from './stage';
import { LIGHTING_PAGE_SCHEMA } from './state';
// The course's note on this page: a file of its own in a build (no-inline: a data: URL cannot be opened from a link).
import notes from '../../../../docs/notes/01-lighting-model.md?url&no-inline';

const MATERIAL_PREFIX = 'm.';
/** The page's "rendered" signal: document.body.dataset.rendered, set once the first frame of a mount is drawn. */
export const RENDERED_SIGNAL = 'lighting';
// The page's starting look (a warm diffuse colour, a white highlight); URL and presets override it.
const BASE_STATE = { 'm.diffuse': 'c8743a', 'm.specular': 'ffffff', 'm.shininess': '40' };
// Options with a control elsewhere: vertexColors follows the page's colorSource (as map does).
const MATERIAL_CONTROLS_SKIPPED = ['vertexColors'];
const CLOSED_GROUPS = ['Compare', 'View', 'Ambient light', 'Directional light', 'Point light', 'Spot light'];

function mount(given: PageContext): () => void {
  const query = new URLSearchParams(BASE_STATE);
  for (const [k, v] of given.query) query.set(k, v);
  const ctx = { ...given, query };
  const page = createPageState(ctx, 'Lighting page', LIGHTING_PAGE_SCHEMA, '', [MATERIAL_PREFIX]);
  const mat = createPageState(ctx, 'PhongModelMaterial', PHONG_MODEL_SCHEMA, MATERIAL_PREFIX);
  ctx.report([...mat.problems, ...page.problems]);
  const view = createViewport(ctx.viewport);
  const gpu = createRendererSwitch(view);
  const split = createSplitView(ctx.viewport);
  const overlay = createOverlay(ctx.viewport);
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const demo = presets.find((d) => d.id === ctx.query.get('demo'));
  const { camera, orbit } = createOrbitCamera(view, { fresh: demo?.ownCamera });
  const placeCamera = createCameraPlacer(orbit);

  const stage = createStage(camera);
  const { scene, background, lights, standIn, texture, materials, mesh } = stage;

  const asLecture = () => page.values.colorManagement === 'none';
  // three's lights × π for its side, when ours is on the classic model (no π) and compensation is on.
  const compensated = () => !!page.values.piCompensate && mat.values.brdf === 'classic';
  const apply = () => {
    const p = page.values;
    const lecture = asLecture();
    applyColorManagement(view.renderer, background, BACKGROUND, texture, lecture);
    materials.update({ material: lecture ? colorsAsWritten(mat.values) : mat.values, page: p, texture });
    placeCamera(p, !!mat.values.twoSided);
    stage.setProbe(p.probe as string, p.segments as number);
    lights.apply(lecture ? colorsAsWritten(p) : p);
    split.setLayout(layoutOf(p, demo), { camera, target: orbit.target, ...SECOND_VIEWPOINT(p) });
    split.setEnabled(p.compare !== 'off');
    split.setLabels(...sideLabels(p, materials.ours, materials.alt, compensated()));
    overlay.explain(explain(p.compare as string, mat.values.brdf as string, compensated(), lecture));
    gpu.set(p.renderer as string);
  };
  apply();

  const gui = createPanel(ctx.panel, 'Lighting');
  const removeLightCost = addLightCostSection(ctx.panel);
  addSchemaControls(gui, PHONG_MODEL_SCHEMA, mat.values, mat.control(apply), { skip: MATERIAL_CONTROLS_SKIPPED });
  const pageControls = addSchemaControls(gui, LIGHTING_PAGE_SCHEMA, page.values, page.control(apply));
  for (const group of CLOSED_GROUPS) pageControls.folders.get(group)?.close();

  const parts = { renderer: view.renderer, scene, camera, mesh, materials, lights, standIn, split, page: page.values };
  const stop = view.loop((t) => {
    orbit.update();
    lights.animate(t);
    drawComparison({ ...parts, renderer: gpu.renderer, compensated: compensated() });
    overlay.countPrograms(view.renderer);
    rendered.raise();
  });

  return () => {
    rendered.clear();
    stop();
    gui.destroy();
    removeLightCost();
    orbit.dispose();
    split.dispose();
    overlay.dispose();
    stage.dispose();
    gpu.dispose();
    view.dispose();
  };
}

export const page: LabPage = {
  ...meta,
  notes,
  presets,
  schemas: [
    { owner: 'Lighting page', prefix: '', schema: LIGHTING_PAGE_SCHEMA },
    { owner: 'PhongModelMaterial', prefix: MATERIAL_PREFIX, schema: PHONG_MODEL_SCHEMA },
  ],
  mount,
};
