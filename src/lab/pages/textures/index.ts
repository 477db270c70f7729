import './textures.css';
import { AmbientLight, Color, DirectionalLight, Scene, type Texture } from 'three';
import { TextureMaterial, TEXTURE_SCHEMA, type ValuesOf } from '../../../index';
import { meta } from './meta';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { renderedSignal } from '../../core/renderedSignal';
import { LEFT_OPTIONS, showsLevels } from './compare';
import { PageImages } from './images';
import { mipLevelCount } from './mipLevels';
import { createTexturesPanel } from './panel';
import { presets } from './presets';
import { createProbes } from './probes';
import { TEXTURES_PAGE_SCHEMA } from './state';
import { setUvTransform } from './uvTransform';
import { createTexturesView } from './view';
import { createRendererSwitch } from '../../core/rendererSwitch';
// The course's note on this page: a file of its own in a build (no-inline: a data: URL cannot be opened from a link).
import notes from '../../../../docs/notes/08-image-textures.md?url&no-inline';

const MATERIAL_PREFIX = 'm.';
/** The page's "rendered" signal: document.body.dataset.rendered, set once a frame of a mount is drawn with its image loaded. */
export const RENDERED_SIGNAL = 'textures';
// The page's starting look: good filtering, so 'no filtering' on the left shows what it buys.
const BASE_STATE = { 'm.magFilter': 'linear', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16', 'm.wrap': 'repeat' };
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

/** "512×256, 10 levels", or that the image is still on its way. */
function imageSummary(tex: Texture | null): string {
  const img = tex?.image as { width?: number; height?: number } | undefined;
  return tex && img?.width ? `${img.width}×${img.height}, ${mipLevelCount(tex)} levels` : 'loading…';
}

function mount(given: PageContext): () => void {
  const query = new URLSearchParams(BASE_STATE);
  for (const [k, v] of given.query) query.set(k, v);
  const ctx = { ...given, query };
  const page = createPageState(ctx, 'Textures page', TEXTURES_PAGE_SCHEMA, '', [MATERIAL_PREFIX]);
  const mat = createPageState(ctx, 'TextureMaterial', TEXTURE_SCHEMA, MATERIAL_PREFIX);
  const problems = [...mat.problems, ...page.problems];
  ctx.report(problems);

  const preset = presets.find((p) => p.id === ctx.query.get('demo'));
  const shown = createTexturesView(ctx, preset);
  const { view, split, legend, note, camera, orbit, deviceMax } = shown;
  const rendered = renderedSignal(RENDERED_SIGNAL);
  const gpu = createRendererSwitch(view);
  const scene = createScene();
  const ours = new TextureMaterial();
  const left = new TextureMaterial();
  const probes = createProbes(scene, ours);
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
    if (p.probe !== probe) shown.home((probe = p.probe));
    shown.label(p.compare, mat.values, ours.sampledTexture, left.sampledTexture);
    const sampled = ours.sampledTexture ?? current;
    legend.show(showsLevels(p.compare, mat.values.display) && sampled ? mipLevelCount(sampled) - 1 : null);
    panel?.relevance();
    gpu.set(p.renderer);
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
    const r = gpu.renderer;
    split.render(r, () => probes.drawWith(left, () => r.render(scene, camera)), () => r.render(scene, camera), camera);
    const name = page.values.image === 'your image' && userImage ? userImage.name : String(page.values.image);
    note.textContent = `${name}: ${imageSummary(current)} · device max anisotropy ${deviceMax}`;
    if (current) rendered.raise();
  });

  return () => {
    rendered.clear();
    stop();
    images.user = null; // kept across remounts; not the cache's to dispose
    for (const d of [panel, ours, left, probes, images, gpu, shown]) d?.dispose();
  };
}

export const page: LabPage = {
  ...meta,
  notes,
  presets,
  schemas: [
    { owner: 'Textures page', prefix: '', schema: TEXTURES_PAGE_SCHEMA },
    { owner: 'TextureMaterial', prefix: MATERIAL_PREFIX, schema: TEXTURE_SCHEMA },
  ],
  mount,
};
