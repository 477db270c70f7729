import './branches.css';
import { OrthographicCamera, Scene } from 'three';
import { addSchemaControls, createPanel } from '../../core/controls';
import { meta } from './meta';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { createViewport } from '../../core/viewport';
import { costTableView } from './costTable';
import { presets } from './presets';
import { branchMaterial, fullScreenQuad } from './shaders';
import { BRANCHES_PAGE_SCHEMA, type BranchVariant } from './state';
import { lectureCases, measureCosts, MeasurementAborted } from './timing';
// The course's note on this page: a file of its own in a build (no-inline: a data: URL cannot be opened from a link).
import notes from '../../../../docs/notes/10-shader-thinking.md?url&no-inline';

/** The page's "rendered" signal (document.body.dataset.rendered), raised once a mount's first frame is drawn. */
export const RENDERED_SIGNAL = 'branches';

function mount(ctx: PageContext): () => void {
  const state = createPageState(ctx, 'Branches page', BRANCHES_PAGE_SCHEMA);
  ctx.report(state.problems);
  // The picture and the cost table side by side: the table never covers what it measures.
  const layout = document.createElement('div');
  layout.className = 'branches-layout';
  const picture = document.createElement('div');
  picture.className = 'branches-picture';
  layout.append(picture);
  ctx.viewport.append(layout);
  const view = createViewport(picture, { antialias: false });
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const quad = fullScreenQuad();
  const scene = new Scene().add(quad);
  const camera = new OrthographicCamera();
  const costs = costTableView(layout);

  let dirty = true;
  const apply = () => {
    const v = state.values;
    quad.material?.dispose();
    quad.material = branchMaterial({ variant: v.variant as BranchVariant, everyOtherPixel: v.condition === 'every other pixel', work: v.work as number, bigPath: !!v.big });
    dirty = true;
  };
  apply();
  view.onResize(() => (dirty = true));

  const gui = createPanel(ctx.panel, 'Branches');
  addSchemaControls(gui, BRANCHES_PAGE_SCHEMA, state.values, state.control(apply));

  let alive = true;
  // One measurement at a time; the context's loss stops it (its timer queries die with that context).
  let running: AbortController | null = null;
  const measure = async () => {
    running?.abort();
    const run = (running = new AbortController());
    costs.measuring();
    try {
      const table = await measureCosts(view.renderer, lectureCases(state.values.work as number), { signal: run.signal });
      if (!alive || run.signal.aborted) return;
      costs.show(table);
      document.body.dataset.measured = RENDERED_SIGNAL;
    } catch (e) {
      if (!(e instanceof MeasurementAborted)) throw e;
      if (alive && run === running) costs.stopped(e.message);
    } finally {
      if (run === running) running = null;
      dirty = true; // the measurement drew into its own target; draw the picture again
    }
  };
  costs.button.addEventListener('click', () => void measure());
  view.context.onChange((lost) => {
    if (lost) running?.abort();
  });
  // three rebuilt its state in the new context: the picture is drawn again, the costs measured again there.
  view.onRestored(() => {
    dirty = true;
    void measure();
  });

  let first = true;
  const stop = view.loop(() => {
    if (!dirty) return;
    dirty = false;
    view.renderer.render(scene, camera);
    rendered.raise();
    if (first) void measure();
    first = false;
  });

  return () => {
    alive = false;
    running?.abort();
    delete document.body.dataset.measured;
    rendered.clear();
    stop();
    gui.destroy();
    costs.dispose();
    quad.material.dispose();
    quad.geometry.dispose();
    view.dispose();
    layout.remove();
  };
}

export const page: LabPage = {
  ...meta,
  notes,
  presets,
  schemas: [{ owner: 'Branches page', prefix: '', schema: BRANCHES_PAGE_SCHEMA }],
  mount,
};
