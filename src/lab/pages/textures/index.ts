import { renderedSignal } from '../../core/renderedSignal';
import './textures.css';
import { AmbientLight, Color, DirectionalLight, Mesh, PlaneGeometry, Scene, SphereGeometry, type Texture } from 'three';
import { TextureMaterial } from '../../../materials/TextureMaterial';
import { lastMipLevel } from '../../../materials/texture/samplerSettings';
import { TEXTURE_SCHEMA } from '../../../params/texture';
import { addSchemaControls, createPanel } from '../../core/controls';
import type { LabPage, PageContext } from '../../core/page';
import { createPageState } from '../../core/pageState';
import { createSplitView } from '../../core/splitView';
import { createViewport } from '../../core/viewport';
import { createOrbitCamera } from '../../core/orbitCamera';
import { attachImageInput } from './fileInput';
import { PageImages } from './images';
import { createLevelLegend } from './legend';
import { presets } from './presets';
import { TEXTURES_PAGE_SCHEMA } from './state';

const MATERIAL_PREFIX = 'm.';
/** The page's "rendered" signal: document.body.dataset.rendered, set once a frame of a mount is drawn with its image loaded. */
export const RENDERED_SIGNAL = 'textures';
// The page's starting look: good filtering, so 'no filtering' on the left shows what it buys.
const BASE_STATE = { 'm.magFilter': 'linear', 'm.minFilter': 'linearMipmapLinear', 'm.anisotropy': '16', 'm.wrap': 'repeat' };
// Survives remounts (presets remount the page); the user loaded it, the user replaces it.
let userImage: { texture: Texture; name: string } | null = null;

const VIEWS: Record<string, { position: [number, number, number]; target: [number, number, number] }> = {
  plane: { position: [0, 1.5, 6], target: [0, 0, -1] },
  sphere: { position: [0, 0.4, 3.4], target: [0, 0, 0] },
  'height map': { position: [0, 2.6, 4.2], target: [0, 0, 0] },
};

/** What the left half shows for each compare mode: the right half's options with these changed. */
const LEFT: Record<string, Record<string, unknown>> = {
  'no filtering': { magFilter: 'nearest', minFilter: 'nearest', anisotropy: 1, lod: 'auto', bias: 0, display: 'map' },
  'mip colours': { display: 'mipColors' },
  'level heat map': { display: 'level' },
};
const LEFT_LABEL: Record<string, string> = {
  'no filtering': 'no filtering (nearest, no mip-maps)',
  'mip colours': 'mip colours: the levels read',
  'level heat map': 'heat map: λ from derivatives',
};

function describeRight(m: Record<string, unknown>): string {
  const lod = m.lod === 'level' ? `level ${m.level}` : m.lod === 'grad' ? `grad ×${m.gradScale}` : Number(m.bias) !== 0 ? `bias ${Number(m.bias) > 0 ? '+' : ''}${m.bias}` : 'auto level';
  const display = m.display === 'mipColors' ? ' · mip colours' : m.display === 'level' ? ' · heat map' : '';
  return `${m.minFilter} / ${m.magFilter}, aniso ${m.anisotropy || 'map'} · ${lod}${display}`;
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

  const { camera, orbit } = createOrbitCamera(view, { fov: 50, near: 0.05, far: 200 });

  const scene = new Scene();
  scene.background = new Color(0x0b0d12);
  const sun = new DirectionalLight(0xffffff, 1.4);
  sun.position.set(2, 4, 3);
  scene.add(sun, new AmbientLight(0xffffff, 0.35));

  const ours = new TextureMaterial();
  const left = new TextureMaterial();
  const meshes: Record<string, Mesh> = {
    // Many segments: one huge triangle clipped by the near plane loses uv precision far away.
    plane: new Mesh(new PlaneGeometry(40, 40, 64, 64), ours),
    sphere: new Mesh(new SphereGeometry(1, 128, 64), ours),
    'height map': new Mesh(new PlaneGeometry(4, 4, 160, 160), ours),
  };
  meshes.plane.rotation.x = -Math.PI / 2;
  meshes['height map'].rotation.x = -Math.PI / 2;
  for (const m of Object.values(meshes)) scene.add(m);

  let maxAnisotropy = view.renderer.capabilities.getMaxAnisotropy();
  const images = new PageImages(
    () => apply(),
    (message) => ctx.report([message]),
  );
  images.user = userImage?.texture ?? null;

  let probe = '';
  let current: Texture | null = null;
  const apply = () => {
    const p = page.values;
    let image = p.image as string;
    if (image === 'your image' && !images.user) {
      ctx.report([...problems, "No image of yours is loaded yet: drop one on the view or use 'Load image…'. Showing the photograph meanwhile."]);
      image = 'photo';
    }
    const tex = images.get(image, p.bakedPattern as string, p.bakedFrequency as number);
    current = tex;
    if (tex) {
      // The page owns these textures, so it sets their uv transform itself.
      // On the square planes, keep texels square whatever the image's aspect (the sphere's uv is 2:1 already).
      const img = tex.image as { width?: number; height?: number } | null;
      const aspect = p.probe !== 'sphere' && img?.width && img.height ? img.width / img.height : 1;
      tex.repeat.set(p.repeat as number, (p.repeat as number) * aspect);
      tex.offset.set(p.offset as number, p.offset as number);
      tex.center.set(0.5, 0.5);
      tex.rotation = p.rotation as number;
    }
    const displaced = p.probe === 'height map';
    const options = { ...mat.values, map: tex, displacementMap: displaced ? images.hills : null };
    ours.setOptions(options);
    left.setOptions({ ...options, ...(LEFT[p.compare as string] ?? {}) });
    for (const [name, m] of Object.entries(meshes)) m.visible = name === p.probe;
    if (p.probe !== probe) {
      probe = p.probe as string;
      const v = VIEWS[probe];
      camera.position.set(...v.position);
      orbit.target.set(...v.target);
      orbit.update();
    }
    split.setEnabled(p.compare !== 'off');
    // With no comparison the left label names the one view.
    if (p.compare === 'off') split.setLabels(describeRight(mat.values), '');
    else split.setLabels(LEFT_LABEL[p.compare as string], describeRight(mat.values));
    const usesColours = p.compare === 'mip colours' || p.compare === 'level heat map' || mat.values.display !== 'map';
    legend.show(usesColours && tex ? Math.max(lastMipLevel(ours.sampledTexture ?? tex), 0) : null);
  };

  const gui = createPanel(ctx.panel, 'Textures');
  const onPage = page.control(() => {
    ctx.report([]);
    apply();
  });
  const onMaterial = mat.control(apply);
  const pageControls = addSchemaControls(gui, TEXTURES_PAGE_SCHEMA, page.values, onPage);
  const input = attachImageInput(
    ctx.viewport,
    (texture, name) => {
      userImage?.texture.dispose();
      userImage = { texture, name };
      images.user = texture;
      ctx.report([]);
      page.set('image', 'your image');
      pageControls.set('image', 'your image');
      apply();
      page.save();
    },
    (message) => ctx.report([`${message} — the page keeps its current image.`]),
  );
  const sceneFolder = gui.folders.find((f) => f._title === 'Scene') ?? gui;
  sceneFolder.add({ load: () => input.open() }, 'load').name('Load image… (or drop one)');
  addSchemaControls(gui, TEXTURE_SCHEMA, mat.values, onMaterial);
  for (const f of gui.folders) if (['Material', 'Model', 'Lights', 'Displacement'].includes(f._title)) f.close();
  apply();

  const stop = view.loop(() => {
    orbit.update();
    const r = view.renderer;
    maxAnisotropy = r.capabilities.getMaxAnisotropy();
    split.render(
      r,
      () => {
        for (const m of Object.values(meshes)) m.material = left;
        r.render(scene, camera);
        for (const m of Object.values(meshes)) m.material = ours;
      },
      () => r.render(scene, camera),
    );
    const img = current?.image as { width?: number; height?: number } | undefined;
    const size = img?.width ? `${img.width}×${img.height}, ${lastMipLevel(current!) + 1} levels` : 'loading…';
    const name = page.values.image === 'your image' && userImage ? userImage.name : String(page.values.image);
    note.textContent = `${name}: ${size} · device max anisotropy ${maxAnisotropy}`;
    if (current) rendered.raise();
  });

  return () => {
    rendered.clear();
    stop();
    input.dispose();
    gui.destroy();
    orbit.dispose();
    split.dispose();
    legend.dispose();
    note.remove();
    ours.dispose();
    left.dispose();
    for (const m of Object.values(meshes)) m.geometry.dispose();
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
