import './materials.css';
import { addSchemaControls, createPanel } from '../../core/controls';
import { meta } from './meta';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { createViewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { paneLabels, renderPanes } from './panes';
import { presets } from './presets';
import { buildSection, type Section } from './sections';
import { createMaterialsStage } from './stage';
import { MATERIALS_PAGE_SCHEMA, usedOptions } from './state';
// The course's note on this page: a file of its own in a build (no-inline: a data: URL cannot be opened from a link).
import notes from '../../../../docs/notes/04-full-model.md?url&no-inline';

/** The page's "rendered" signal (document.body.dataset.rendered), raised once a mount's first frame is drawn. */
export const RENDERED_SIGNAL = 'materials';

function mount(ctx: PageContext): () => void {
  const state = createPageState(ctx, 'Materials page', MATERIALS_PAGE_SCHEMA);
  ctx.report(state.problems);
  const view = createViewport(ctx.viewport);
  const labels = paneLabels(ctx.viewport);
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const { camera, orbit } = createOrbitCamera(view);
  camera.position.set(0, 0, 1);
  const stage = createMaterialsStage(camera);

  let section: Section | null = null;
  const apply = () => {
    const previous = section;
    section = buildSection(state.values);
    previous?.materials.forEach((m) => m.dispose());
    if (section.distance !== previous?.distance) camera.position.setLength(section.distance);
    stage.mesh.scale.set(1, section.scaleY, 1);
    labels.set(section.labels);
  };
  apply();

  const gui = createPanel(ctx.panel, 'Materials');
  const controls = addSchemaControls(gui, MATERIALS_PAGE_SCHEMA, state.values, state.control(() => (apply(), showUsed())));
  const showUsed = () => {
    const used = usedOptions(state.values);
    for (const [name, c] of Object.entries(controls.controllers)) c.show(used.includes(name));
    for (const [group, folder] of controls.folders) folder.show(used.some((n) => MATERIALS_PAGE_SCHEMA[n as keyof typeof MATERIALS_PAGE_SCHEMA].group === group));
  };
  showUsed();

  const stop = view.loop(() => {
    orbit.update();
    const { width, height } = view.size();
    const s = section!;
    renderPanes(view.renderer, camera, width, height, s.materials.length, (i, cam) => {
      stage.mesh.material = s.materials[i];
      stage.scaleLights(s.timesPi[i]);
      view.renderer.render(stage.scene, cam);
    });
    rendered.raise();
  });

  return () => {
    rendered.clear();
    stop();
    gui.destroy();
    orbit.dispose();
    labels.dispose();
    section?.materials.forEach((m) => m.dispose());
    stage.dispose();
    view.dispose();
  };
}

export const page: LabPage = {
  ...meta,
  notes,
  presets,
  schemas: [{ owner: 'Materials page', prefix: '', schema: MATERIALS_PAGE_SCHEMA }],
  mount,
};
