import './procedural.css';
import { AmbientLight, Color, DirectionalLight, Scene, Vector3 } from 'three';
import { PATTERN_SCHEMA } from '../../../index';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { uvFwidthAtCentre } from './blurPixels';
import { caption, overlayNote } from './caption';
import { ErrorHeatmap } from './heatmap';
import { createErrorLegend } from './legend';
import { PageMaterials, type PageValues } from './materials';
import { createProceduralPanel } from './panel';
import { createPartsView } from './partsView';
import { presets } from './presets';
import { createProbe, HOMES } from './probe';
import { PROCEDURAL_PAGE_SCHEMA } from './state';

const MATERIAL_PREFIX = 'm.';
/** The page's "rendered" signal: document.body.dataset.rendered, set once the first frame of a mount is drawn. */
export const RENDERED_SIGNAL = 'procedural';
// Orbit stays above the plane (looking at it from below shows nothing).
const ABOVE_THE_PLANE = Math.PI / 2 - 0.06;

function createScene(): Scene {
  const scene = new Scene();
  scene.background = new Color(0x07080b);
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, 2, 1.5);
  scene.add(sun, new AmbientLight(0xffffff, 0.25));
  return scene;
}

function mount(ctx: PageContext): () => void {
  const page = createPageState(ctx, 'Procedural page', PROCEDURAL_PAGE_SCHEMA, '', [MATERIAL_PREFIX]);
  const mat = createPageState(ctx, 'PatternMaterial', PATTERN_SCHEMA, MATERIAL_PREFIX);
  ctx.report([...mat.problems, ...page.problems]);
  const values = () => page.values as PageValues;
  const preset = presets.find((p) => p.id === ctx.query.get('demo'));

  // No MSAA: the page is about what a shader does with one sample per pixel.
  const view = createViewport(ctx.viewport, { antialias: false });
  const split = createSplitView(ctx.viewport);
  const parts = createPartsView(ctx.viewport, split);
  const heatmap = new ErrorHeatmap();
  const legend = createErrorLegend(ctx.viewport, heatmap.maxError);
  const note = Object.assign(document.createElement('div'), { className: 'lab-overlay-note' });
  ctx.viewport.append(note);
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const { camera, orbit, zoom } = createOrbitCamera(view, { near: 0.01, fresh: preset?.ownCamera, zoom: { mode: 'value', min: -5, max: 5 } });
  split.setLayout(preset?.layout ?? 'split', { camera, target: orbit.target });
  // The view moved: the truth is redrawn, and blur in pixels converted again.
  let moved = true;
  const viewChanged = () => {
    moved = true;
    heatmap.invalidate();
  };
  view.onResize(viewChanged);
  orbit.addEventListener('change', viewChanged);

  const scene = createScene();
  const materials = new PageMaterials();
  const probe = createProbe(scene, materials.left);
  // fwidth of u at the view's centre, for blur in pixels: kept while the centre misses the probe.
  let uvFwidth: number | null = null;
  const measureFwidth = () => {
    scene.updateMatrixWorld();
    camera.updateMatrixWorld();
    uvFwidth = uvFwidthAtCentre(probe.mesh, camera, view.renderer.domElement.width, view.renderer.domElement.height) ?? uvFwidth;
  };

  let panel: ReturnType<typeof createProceduralPanel> | null = null;
  const apply = () => {
    heatmap.invalidate();
    const p = values();
    if (probe.show(p.probe)) {
      orbit.maxPolarAngle = p.probe === 'plane' ? ABOVE_THE_PLANE : Math.PI;
      orbit.setHome(new Vector3(...HOMES[p.probe].position), new Vector3(...HOMES[p.probe].target));
    }
    // Zoomed in, the lens magnifies (camera.zoom); zoomed out, the pattern gets finer (materials.apply).
    camera.zoom = Math.pow(2, Math.max(p.zoom, 0));
    camera.updateProjectionMatrix();
    zoom.set(p.zoom);
    measureFwidth();
    materials.apply(mat.values, p, uvFwidth);
    heatmap.opacity = p.overlayOpacity;
    parts.setParts(materials.parts());
    panel?.relevance();
  };
  apply();
  panel = createProceduralPanel(ctx, { page, mat }, apply);
  panel.relevance();
  const controls = panel.page;

  // The wheel, the + / − keys and Reset view drive the page's zoom; the control shows it.
  zoom.onChange((z) => {
    if (!page.set('zoom', Math.round(z * 100) / 100)) return;
    controls.set('zoom', page.values.zoom);
    apply();
    page.save();
  });
  // The view's pixel magnifier is the pixelSize setting: a demo's or the URL's is applied (a demo
  // without one is unmagnified); otherwise the toolbar's choice, kept for the tab, is written back.
  if (ctx.query.has('pixelSize') || preset) view.magnifier.set(Number(values().pixelSize));
  else page.set('pixelSize', String(view.magnifier.factor));
  view.magnifier.onChange((n) => {
    if (page.set('pixelSize', String(n))) page.save();
    heatmap.invalidate();
  });

  const stop = view.loop((t) => {
    orbit.update();
    const p = values();
    if (p.spin) {
      probe.spin(t);
      viewChanged();
    }
    // Blur in pixels follows the view: converted again when the camera or the probe moved.
    if (moved && p.blurUnit === 'pixels') {
      measureFwidth();
      materials.apply(mat.values, p, uvFwidth);
    }
    moved = false;
    const shown = materials.parts();
    const overlay = p.overlay === 'error';
    const truth = materials.truth(probe.name);
    const r = view.renderer;
    parts.render(
      r,
      shown.length,
      (i) => {
        const material = shown[i]?.material ?? materials.left;
        if (overlay) heatmap.render(r, scene, camera, probe.mesh, material, truth, i);
        else {
          probe.mesh.material = material;
          r.render(scene, camera);
        }
      },
      camera,
    );
    probe.mesh.material = materials.left;
    legend.show(overlay ? shown.map((part, i) => ({ label: part.label, stats: heatmap.stats.get(i) })) : null);
    note.textContent = overlay ? overlayNote(probe.name) : caption(mat.values, p, materials.frequency, view.magnifier.factor);
    rendered.raise();
  });

  return () => {
    rendered.clear();
    stop();
    panel?.dispose();
    orbit.dispose();
    parts.dispose();
    split.dispose();
    materials.dispose();
    heatmap.dispose();
    legend.dispose();
    note.remove();
    probe.dispose();
    view.dispose();
  };
}

export const page: LabPage = {
  id: 'procedural',
  title: 'Procedural',
  order: 3,
  description:
    'Stripes, checker, grid, dots and rings that stay anti-aliased magnified and minified: step, blur, fwidth, the exact box average and supersampling, side by side, with the error against the ground truth. Drag (or arrow keys) to orbit, wheel or + / − to zoom; drag the divider to compare.',
  presets,
  schemas: [
    { owner: 'Procedural page', prefix: '', schema: PROCEDURAL_PAGE_SCHEMA },
    { owner: 'PatternMaterial', prefix: MATERIAL_PREFIX, schema: PATTERN_SCHEMA },
  ],
  mount,
};
