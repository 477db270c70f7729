import './procedural.css';
import { AmbientLight, Color, DirectionalLight, Scene, Vector3 } from 'three';
import { PATTERN_SCHEMA } from '../../../index';
import { meta } from './meta';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { uvFwidthAtCentre } from './blurPixels';
import { caption, overlayNote } from './caption';
import { PageMaterials, type PageValues } from './materials';
import { createProceduralPanel } from './panel';
import { drawParts } from './drawParts';
import { createProceduralView } from './view';
import { createRendererSwitch } from '../../core/rendererSwitch';
import { bindViewControls } from './viewBindings';
import { presets } from './presets';
import { createProbe, HOMES } from './probe';
import { PROCEDURAL_PAGE_SCHEMA } from './state';
// The course's note on this page: a file of its own in a build (no-inline: a data: URL cannot be opened from a link).
import notes from '../../../../docs/notes/11-stripes-aliasing.md?url&no-inline';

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

  const shown = createProceduralView(ctx, preset);
  const { view, parts, heatmap, legend, note, camera, orbit, zoom } = shown;
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const gpu = createRendererSwitch(view, { antialias: false });
  // The view moved: the truth is redrawn, and blur in pixels converted again.
  let moved = true;
  const viewChanged = () => {
    moved = true;
    heatmap.invalidate();
  };
  view.onResize(viewChanged);
  view.onRestored(viewChanged); // the heat map's truth lived in the lost context
  orbit.addEventListener('change', viewChanged);

  const scene = createScene();
  const materials = new PageMaterials();
  const probe = createProbe(scene, materials.left);
  // fwidth of u at the view's centre, for blur in pixels: kept while the centre misses the probe.
  let uvFwidth: number | null = null;
  const measureFwidth = () => {
    scene.updateMatrixWorld();
    camera.updateMatrixWorld();
    return (uvFwidth = uvFwidthAtCentre(probe.mesh, camera, view.renderer.domElement.width, view.renderer.domElement.height) ?? uvFwidth);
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
    materials.apply(mat.values, p, measureFwidth());
    heatmap.opacity = p.overlayOpacity;
    parts.setParts(materials.parts());
    panel?.relevance();
    gpu.set(p.renderer);
  };
  apply();
  panel = createProceduralPanel(ctx, { page, mat }, apply);
  panel.relevance();
  bindViewControls({ page, view, zoom, controls: panel.page, apply, given: ctx.query.has('pixelSize') || !!preset, magnified: () => heatmap.invalidate() });

  const stage = { scene, camera, probe, materials, heatmap, parts };
  const stop = view.loop((t) => {
    orbit.update();
    const p = values();
    if (p.spin) {
      probe.spin(t);
      viewChanged();
    }
    // Blur in pixels follows the view: converted again when the camera or the probe moved.
    if (moved && p.blurUnit === 'pixels') materials.apply(mat.values, p, measureFwidth());
    moved = false;
    // The heat map's passes are WebGL's: under WebGPU the picture is drawn without it, and the view says so.
    const overlay = p.overlay === 'error' && gpu.drawing === 'WebGL';
    gpu.lacking('overlay', p.overlay === 'error' ? 'The error overlay has no WebGPU version yet: the picture is drawn without it.' : null);
    drawParts(gpu.renderer, stage, overlay);
    legend.show(overlay ? materials.parts().map((part, i) => ({ label: part.label, stats: heatmap.stats.get(i) })) : null);
    note.textContent = overlay ? overlayNote(probe.name) : caption(mat.values, p, materials.frequency, view.magnifier.factor);
    rendered.raise();
  });

  return () => {
    rendered.clear();
    stop();
    for (const d of [panel, materials, probe, gpu, shown]) d?.dispose();
  };
}

export const page: LabPage = {
  ...meta,
  notes,
  presets,
  schemas: [
    { owner: 'Procedural page', prefix: '', schema: PROCEDURAL_PAGE_SCHEMA },
    { owner: 'PatternMaterial', prefix: MATERIAL_PREFIX, schema: PATTERN_SCHEMA },
  ],
  mount,
};
