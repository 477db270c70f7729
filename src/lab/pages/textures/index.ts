import './textures.css';
import { AmbientLight, Color, DirectionalLight, Scene, Vector3, type Texture } from 'three';
import { TextureMaterial, TEXTURE_SCHEMA, type ValuesOf } from '../../../index';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { describeMaterial, LEFT_LABELS, LEFT_OPTIONS, showsLevels } from './compare';
import { PageImages } from './images';
import { createLevelLegend } from './legend';
import { mipLevelCount } from './mipLevels';
import { createTexturesPanel } from './panel';
import { presets } from './presets';
import { createProbes, VIEWS } from './probes';
import { TEXTURES_PAGE_SCHEMA } from './state';
import { setUvTransform } from './uvTransform';

const MATERIAL_PREFIX = 'm.';
/** The page's "rendered" signal: document.body.dataset.rendered, set once a frame of a mount is drawn with its image loaded. */
export const RENDERED_SIGNAL = 'textures';
// The page's starting look: good filtering, so 'no filtering' on the left shows what it buys.
const BASE_STATE = { 'm.magFilter': 'linear', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16', 'm.wrap': 'repeat' };
const ABOVE_THE_FLOOR = Math.PI / 2 - 0.06;
// Survives remounts (presets remount the page); the user loaded it, the user replaces it.
let userImage: { texture: Texture; name: string } | null = null;

function createScene(): Scene {
  const scene = new Scene();
  scene.background = new Color(0x0b0d12);
  const sun = new DirectionalLight(0xffffff, 1.4);
  sun.position.set(2, 4, 3);
  scene.add(sun, new AmbientLight(0xffffff, 0.35));
  return scene;
}

function mount(given: PageContext): () => void {
  const query = new URLSearchParams(BASE_STATE);
  for (const [k, v] of given.query) query.set(k, v);
  const ctx = { ...given, query };
  const page = createPageState(ctx, 'Textures page', TEXTURES_PAGE_SCHEMA, '', [MATERIAL_PREFIX]);
  const mat = createPageState(ctx, 'TextureMaterial', TEXTURE_SCHEMA, MATERIAL_PREFIX);
  const problems = [...mat.problems, ...page.problems];
  ctx.report(problems);

  const view = createViewport(ctx.viewport);
  const split = createSplitView(ctx.viewport);
  const legend = createLevelLegend(ctx.viewport);
  const note = Object.assign(document.createElement('div'), { className: 'lab-overlay-note' });
  ctx.viewport.append(note);
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const preset = presets.find((p) => p.id === ctx.query.get('demo'));
  const { camera, orbit } = createOrbitCamera(view, { fov: 50, near: 0.05, far: 200, fresh: preset?.ownCamera });
  split.setLayout(preset?.layout ?? 'split', { camera, target: orbit.target });
  const scene = createScene();
  const ours = new TextureMaterial();
  const left = new TextureMaterial();
  const probes = createProbes(scene, ours);
  const deviceMax = view.renderer.capabilities.getMaxAnisotropy();
  const images = new PageImages(
    () => apply(),
    (message) => ctx.report([message]),
  );
  images.user = userImage?.texture ?? null;

  let probe = '';
  let current: Texture | null = null;
  let panel: ReturnType<typeof createTexturesPanel> | null = null;
  const apply = () => {
    const p = page.values as ValuesOf<typeof TEXTURES_PAGE_SCHEMA>;
    let image: string = p.image;
    if (image === 'your image' && !images.user) {
      ctx.report([...problems, "No image of yours is loaded yet: drop one on the view or use 'Load image…'. Showing the photograph meanwhile."]);
      image = 'photo';
    }
    current = images.get(image, p.bakedPattern, p.bakedFrequency);
    if (current) setUvTransform(current, p);
    const options = { ...mat.values, map: current, displacementMap: p.probe === 'height map' ? images.hills : null };
    ours.setOptions(options);
    left.setOptions({ ...options, ...(LEFT_OPTIONS[p.compare] ?? {}) });
    probes.show(p.probe);
    if (p.probe !== probe) {
      probe = p.probe;
      // Orbit stays above the floors (from below they show nothing); round the sphere it is free.
      orbit.maxPolarAngle = probe === 'sphere' ? Math.PI : ABOVE_THE_FLOOR;
      orbit.setHome(new Vector3(...VIEWS[probe].position), new Vector3(...VIEWS[probe].target));
    }
    split.setEnabled(p.compare !== 'off');
    const right = describeMaterial(mat.values, ours.sampledTexture, deviceMax);
    // With no comparison the left label names the one view.
    if (p.compare === 'off') split.setLabels(right, '');
    else split.setLabels(p.compare === 'no bias' ? `no bias: ${describeMaterial({ ...mat.values, bias: 0 }, left.sampledTexture, deviceMax)}` : LEFT_LABELS[p.compare], right);
    const sampled = ours.sampledTexture ?? current;
    legend.show(showsLevels(p.compare, mat.values.display) && sampled ? mipLevelCount(sampled) - 1 : null);
    panel?.relevance();
  };

  panel = createTexturesPanel(ctx, { page, mat }, apply, (texture, name) => {
    userImage?.texture.dispose();
    userImage = { texture, name };
    images.user = texture;
    ctx.report([]);
    page.set('image', 'your image');
    panel?.pageControls.set('image', 'your image');
    apply();
    page.save();
  });
  apply();

  const stop = view.loop(() => {
    orbit.update();
    const r = view.renderer;
    const drawLeft = () => {
      probes.use(left);
      r.render(scene, camera);
      probes.use(ours);
    };
    split.render(r, drawLeft, () => r.render(scene, camera), camera);
    const img = current?.image as { width?: number; height?: number } | undefined;
    const size = current && img?.width ? `${img.width}×${img.height}, ${mipLevelCount(current)} levels` : 'loading…';
    const name = page.values.image === 'your image' && userImage ? userImage.name : String(page.values.image);
    note.textContent = `${name}: ${size} · device max anisotropy ${deviceMax}`;
    if (current) rendered.raise();
  });

  return () => {
    rendered.clear();
    stop();
    panel?.dispose();
    orbit.dispose();
    split.dispose();
    legend.dispose();
    note.remove();
    ours.dispose();
    left.dispose();
    probes.dispose();
    images.user = null; // kept across remounts; not the cache's to dispose
    images.dispose();
    view.dispose();
  };
}

export const page: LabPage = {
  id: 'textures',
  title: 'Textures',
  order: 2,
  description:
    'Image textures as the lecture explains them: the texture object carries the image, its mip-maps and the sampling parameters; the fragment shader knows how far the next pixel is and picks the level; a bias shifts it. Drag to orbit, drag the divider to compare, drop an image of yours on the view.',
  presets,
  schemas: [
    { owner: 'Textures page', prefix: '', schema: TEXTURES_PAGE_SCHEMA },
    { owner: 'TextureMaterial', prefix: MATERIAL_PREFIX, schema: TEXTURE_SCHEMA },
  ],
  mount,
};
