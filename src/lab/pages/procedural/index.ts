import { renderedSignal } from '../../core/renderedSignal';
import { AmbientLight, Color, DirectionalLight, Mesh, PlaneGeometry, Scene, SphereGeometry, type BufferGeometry, type Material } from 'three';
import { PatternGroundTruthMaterial } from '../../../materials/pattern/PatternGroundTruthMaterial';
import { PatternMaterial, type PatternOptions } from '../../../materials/PatternMaterial';
import { PATTERN_SCHEMA } from '../../../params/pattern';
import { addSchemaControls, createPanel } from '../../core/controls';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { ErrorHeatmap } from './heatmap';
import { presets } from './presets';
import { PROCEDURAL_PAGE_SCHEMA } from './state';

const MATERIAL_PREFIX = 'm.';
/** The page's "rendered" signal: document.body.dataset.rendered, set once the first frame of a mount is drawn. */
export const RENDERED_SIGNAL = 'procedural';
const ERROR_SCALE = 0.15; // ErrorHeatmap.maxError
// A long plane seen at a grazing angle: near its camera end it is magnified, far away minified.
const PLANE_SIZE = 4;

function probeGeometry(probe: string): BufferGeometry {
  // The plane must be a PlaneGeometry: its ground truth is derived from the plane's projective map.
  // Many small triangles: float32 perspective interpolation across one huge clipped triangle
  // loses whole periods of uv in the far distance.
  return probe === 'sphere' ? new SphereGeometry(0.75, 160, 96) : new PlaneGeometry(PLANE_SIZE, PLANE_SIZE, 64, 64);
}

/** The heatmap's colour scale (the same ramp as heatmap.ts), bottom right of the viewport. */
function errorLegend(): HTMLElement {
  const box = document.createElement('div');
  box.className = 'procedural-legend';
  // The look of the shell's .lab-overlay-note, on the right.
  Object.assign(box.style, {
    position: 'absolute',
    right: '10px',
    bottom: '10px',
    padding: '4px 9px',
    borderRadius: '5px',
    background: 'rgba(10, 12, 16, 0.72)',
    color: 'var(--muted)',
    fontSize: '12px',
    fontFamily: 'var(--mono)',
    zIndex: '2',
    pointerEvents: 'none',
    display: 'flex',
    alignItems: 'center',
    gap: '6px',
  });
  const bar = document.createElement('span');
  Object.assign(bar.style, {
    display: 'inline-block',
    width: '120px',
    height: '10px',
    borderRadius: '2px',
    background: 'linear-gradient(to right, #000 0%, #57106e 33%, #ed6925 70%, #fcf7a3 100%)',
  });
  const lo = Object.assign(document.createElement('span'), { textContent: '0' });
  const hi = Object.assign(document.createElement('span'), { textContent: `≥ ${ERROR_SCALE} RMS error` });
  box.append(lo, bar, hi);
  return box;
}

function mount(ctx: PageContext): () => void {
  const page = createPageState(ctx, 'Procedural page', PROCEDURAL_PAGE_SCHEMA, '', [MATERIAL_PREFIX]);
  const mat = createPageState(ctx, 'PatternMaterial', PATTERN_SCHEMA, MATERIAL_PREFIX);
  ctx.report([...mat.problems, ...page.problems]);

  // No MSAA: the page is about what a shader does with one sample per pixel.
  const view = createViewport(ctx.viewport, { antialias: false });
  const split = createSplitView(ctx.viewport);
  const heatmap = new ErrorHeatmap();
  const note = Object.assign(document.createElement('div'), { className: 'lab-overlay-note' });
  ctx.viewport.append(note);
  const legend = errorLegend();
  ctx.viewport.append(legend);
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const devicePixels = view.renderer.getPixelRatio();

  const { camera, orbit } = createOrbitCamera(view, { near: 0.01 });
  const home = (probe: string) => {
    // The plane is seen at a grazing angle, so one frame holds magnified and minified parts.
    if (probe === 'plane') camera.position.set(0, 0.22, 0.35);
    else camera.position.set(0, 0.3, 2.4);
    orbit.target.set(0, 0, probe === 'plane' ? -0.6 : 0);
    orbit.update();
  };
  view.onResize(() => heatmap.invalidate());

  const scene = new Scene();
  scene.background = new Color(0x07080b);
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, 2, 1.5);
  scene.add(sun, new AmbientLight(0xffffff, 0.25));

  const left = new PatternMaterial();
  const right = new PatternMaterial();
  const truthPlane = new PatternGroundTruthMaterial({ samples: 16 });
  const truthSphere = new PatternMaterial({ antialias: 'supersample', samples: 8 });
  const mesh = new Mesh<BufferGeometry, Material>(probeGeometry('plane'), left);
  scene.add(mesh);
  orbit.addEventListener('change', () => heatmap.invalidate());

  let probe = '';
  const apply = () => {
    heatmap.invalidate();
    const m = { ...mat.values } as Record<string, unknown>;
    const p = page.values;
    // Minification by zooming out: the pattern gets finer by 2^-zoom, the probe keeps its size.
    const zoom = p.zoom as number;
    const frequency = (m.frequency as number) * Math.pow(2, Math.max(-zoom, 0));
    left.setOptions({ ...m, frequency });
    right.setOptions({ ...m, frequency, antialias: (p.compare === 'off' ? m.antialias : p.compare) as PatternOptions['antialias'] });
    const shared = { pattern: m.pattern, color1: m.color1, color2: m.color2, frequency, width: m.width };
    truthPlane.setOptions(shared);
    truthSphere.setOptions({ ...m, frequency, antialias: 'supersample', samples: 8 });
    camera.zoom = Math.pow(2, Math.max(zoom, 0));
    camera.updateProjectionMatrix();
    // The magnifier: fewer drawing-buffer pixels, each shown as a block (no smoothing).
    const pixelSize = p.pixelSize as number;
    if (view.renderer.getPixelRatio() !== devicePixels / pixelSize) {
      view.renderer.setPixelRatio(devicePixels / pixelSize);
      heatmap.invalidate();
    }
    view.canvas.style.imageRendering = pixelSize > 1 ? 'pixelated' : '';
    if (p.probe !== probe) {
      probe = p.probe as string;
      mesh.geometry.dispose();
      mesh.geometry = probeGeometry(probe);
      mesh.rotation.set(probe === 'plane' ? -Math.PI / 2 : 0, 0, 0);
      mesh.position.set(0, 0, probe === 'plane' ? -PLANE_SIZE / 2 + 0.4 : 0);
      home(probe);
    }
    split.setEnabled(p.compare !== 'off');
    const label = (mode: unknown) => `${String(mode)}${mode === 'supersample' ? ` ${m.samples}×${m.samples}` : ''}`;
    split.setLabels(label(m.antialias), label(right.antialias));
  };
  apply();

  const gui = createPanel(ctx.panel, 'Procedural textures');
  addSchemaControls(gui, PROCEDURAL_PAGE_SCHEMA, page.values, page.control(apply));
  const materialControls = addSchemaControls(gui, PATTERN_SCHEMA, mat.values, mat.control(apply));
  // The lighting model's folders only matter when lit; keep them out of the way.
  for (const group of ['Material', 'Model', 'Lights']) materialControls.folders.get(group)?.close();

  const stop = view.loop((t) => {
    orbit.update();
    if (page.values.spin) heatmap.invalidate();
    if (page.values.spin) mesh.rotation.z = probe === 'plane' ? t * 0.00005 : 0;
    if (page.values.spin && probe === 'sphere') mesh.rotation.y = t * 0.0002;
    const r = view.renderer;
    const overlay = page.values.overlay === 'error';
    const truth = probe === 'plane' ? truthPlane : truthSphere;
    const draw = (material: PatternMaterial) => () => {
      if (overlay) {
        heatmap.render(r, scene, camera, mesh, material, truth);
      } else {
        mesh.material = material;
        r.render(scene, camera);
      }
    };
    split.render(r, draw(left), draw(right));
    mesh.material = left;
    const f = left.frequency;
    legend.style.display = overlay ? 'flex' : 'none';
    note.textContent = overlay
      ? `error against ${probe === 'plane' ? 'the ground truth: 16×16 samples over each pixel’s exact footprint' : 'an 8×8 supersampled reference'} (linear RGB)`
      : `${String(mat.values.pattern)} · ${f.toPrecision(4)} periods per uv unit · zoom ${(page.values.zoom as number).toFixed(2)}${(page.values.pixelSize as number) > 1 ? ` · pixels ×${page.values.pixelSize}` : ''}`;
    rendered.raise();
  });

  return () => {
    rendered.clear();
    stop();
    gui.destroy();
    orbit.dispose();
    split.dispose();
    left.dispose();
    right.dispose();
    truthPlane.dispose();
    truthSphere.dispose();
    heatmap.dispose();
    legend.remove();
    mesh.geometry.dispose();
    view.dispose();
  };
}

export const page: LabPage = {
  id: 'procedural',
  title: 'Procedural',
  order: 3,
  description:
    'Stripes, checker, grid, dots and rings that stay anti-aliased magnified and minified: step, blur, fwidth, the exact box average and supersampling, side by side, with the error against the ground truth. Drag to orbit; drag the divider to compare.',
  presets,
  schemas: [
    { owner: 'Procedural page', prefix: '', schema: PROCEDURAL_PAGE_SCHEMA },
    { owner: 'PatternMaterial', prefix: MATERIAL_PREFIX, schema: PATTERN_SCHEMA },
  ],
  mount,
};
