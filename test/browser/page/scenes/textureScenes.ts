// Scenes for test/browser/texture*.test.ts: each builds a TextureMaterial from plain,
// serialisable arguments, renders once with the shared renderer and returns the pixels.
import {
  AmbientLight,
  DataTexture,
  DirectionalLight,
  DoubleSide,
  LinearSRGBColorSpace,
  Mesh,
  NoColorSpace,
  OrthographicCamera,
  PerspectiveCamera,
  PlaneGeometry,
  RGBAFormat,
  Scene,
  SRGBColorSpace,
  UnsignedByteType,
  type Texture,
} from 'three';
import { TextureMaterial, type TextureMaterialOptions } from '../../../../src/materials/TextureMaterial';
import { mipColorTexture } from '../../../../src/textures/mipColors';
import { checkerboardTexture } from '../../../../src/textures/checkerboard';
import { bakePattern } from '../../../../src/textures/bakePattern';
import { textureFromFile } from '../../../../src/lab/pages/textures/imageFile';
import { loadPhoto } from '../../../../src/lab/assets/photo';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';

/** A texture described in JSON: the coloured mip chain, a checkerboard, or RGBA8 bytes. */
export type TextureSpec =
  | { kind: 'mipColors'; width: number; height?: number }
  | { kind: 'checker'; size: number; checks: number }
  | { kind: 'bytes'; width: number; height: number; bytes: number[]; srgb?: boolean; mipmaps?: 'generate' | 'none' };

export interface UvTransform {
  offset?: [number, number];
  repeat?: [number, number];
  rotation?: number;
  center?: [number, number];
}

function makeTexture(spec: TextureSpec, t: UvTransform = {}): Texture {
  let tex: Texture;
  if (spec.kind === 'mipColors') tex = mipColorTexture(spec.width, spec.height ?? spec.width);
  else if (spec.kind === 'checker') tex = checkerboardTexture({ size: spec.size, checks: spec.checks });
  else {
    const d = new DataTexture(new Uint8Array(spec.bytes), spec.width, spec.height, RGBAFormat, UnsignedByteType);
    d.colorSpace = spec.srgb ? SRGBColorSpace : NoColorSpace;
    d.generateMipmaps = spec.mipmaps === 'generate';
    d.needsUpdate = true;
    tex = d;
  }
  if (t.offset) tex.offset.set(...t.offset);
  if (t.repeat) tex.repeat.set(...t.repeat);
  if (t.rotation !== undefined) tex.rotation = t.rotation;
  if (t.center) tex.center.set(...t.center);
  return tex;
}

export interface QuadArgs {
  width: number;
  height: number;
  texture?: TextureSpec;
  transform?: UvTransform;
  material: Omit<TextureMaterialOptions, 'map' | 'displacementMap' | 'fixedLights'>;
  /** 'linear' writes the shader's values unencoded (exact data checks); default 'srgb', as three renders to a canvas. */
  output?: 'srgb' | 'linear';
  /** Lit scenes: a white directional light along +z (towards the camera) and an ambient light. */
  lights?: { directional: number; ambient: number };
}

/**
 * A quad filling the canvas exactly (orthographic camera over [0,1]²), so the uv at
 * pixel (x, y) from the bottom is ((x + ½)/width, (y + ½)/height) before texture.matrix.
 */
export function textureQuad(args: QuadArgs): EncodedPixels {
  const r = renderer(args.width, args.height);
  r.outputColorSpace = args.output === 'linear' ? LinearSRGBColorSpace : SRGBColorSpace;
  const map = args.texture ? makeTexture(args.texture, args.transform) : null;
  const material = new TextureMaterial({ ...args.material, map });
  const scene = new Scene();
  const mesh = new Mesh(new PlaneGeometry(1, 1), material);
  mesh.position.set(0.5, 0.5, 0);
  scene.add(mesh);
  if (args.lights) {
    const sun = new DirectionalLight(0xffffff, args.lights.directional);
    sun.position.set(0.5, 0.5, 2);
    sun.target.position.set(0.5, 0.5, 0);
    scene.add(sun, sun.target, new AmbientLight(0xffffff, args.lights.ambient));
  }
  const camera = new OrthographicCamera(0, 1, 1, 0, 0.1, 10);
  camera.position.set(0, 0, 1);
  try {
    return renderPixels(r, scene, camera);
  } finally {
    r.outputColorSpace = SRGBColorSpace;
    mesh.geometry.dispose();
    material.dispose();
    map?.dispose();
  }
}

/** A large plane seen at a grazing angle (perspective), for checks that hold at every pixel. */
export function texturePlane(args: { width: number; height: number; texture: TextureSpec; repeat?: number; material: QuadArgs['material'] }): EncodedPixels {
  const r = renderer(args.width, args.height);
  const map = makeTexture(args.texture, { repeat: [args.repeat ?? 8, args.repeat ?? 8] });
  const material = new TextureMaterial({ ...args.material, map });
  const scene = new Scene();
  const mesh = new Mesh(new PlaneGeometry(40, 40), material);
  mesh.rotation.x = -Math.PI / 2;
  scene.add(mesh);
  const camera = new PerspectiveCamera(50, args.width / args.height, 0.1, 100);
  camera.position.set(0, 1, 6);
  camera.lookAt(0, 0, -4);
  try {
    return renderPixels(r, scene, camera);
  } finally {
    mesh.geometry.dispose();
    material.dispose();
    map.dispose();
  }
}

export interface StripArgs {
  width: number;
  height: number;
  /** World units across the canvas (x from 0) and up it (y from 0). */
  worldWidth: number;
  worldHeight: number;
  segments: number;
  /** Height texture: (segments + 1) × 2 texels, R of row 1 is the height at vertex column i (row 0: the base row). */
  heightBytes: number[];
  scale: number;
}

/**
 * The vertex-shader height map: a strip (segments × 1 quads) lying flat, normal +y,
 * seen from the front by an orthographic camera, so it is invisible until displaced.
 * The height texture's matrix puts every vertex on a texel centre, and the vertex
 * shader reads it with textureLod level 0: the strip's top edge is the heights × scale.
 */
export function textureDisplacedStrip(args: StripArgs): EncodedPixels {
  const r = renderer(args.width, args.height);
  const cols = args.segments + 1;
  const heightMap = new DataTexture(new Uint8Array(args.heightBytes), cols, 2, RGBAFormat, UnsignedByteType);
  heightMap.colorSpace = NoColorSpace;
  heightMap.needsUpdate = true;
  // Vertex u = i/segments lands on texel centre (i + ½)/cols; v = 0, 1 on rows 0, 1.
  heightMap.repeat.set(args.segments / cols, 0.5);
  heightMap.offset.set(0.5 / cols, 0.25);
  const material = new TextureMaterial({ displacementMap: heightMap, displacementScale: args.scale, displacementLevel: 0 });
  material.side = DoubleSide;
  const geometry = new PlaneGeometry(args.worldWidth, 0.2, args.segments, 1);
  const mesh = new Mesh(geometry, material);
  mesh.rotation.x = -Math.PI / 2;
  mesh.position.x = args.worldWidth / 2;
  const scene = new Scene().add(mesh);
  const camera = new OrthographicCamera(0, args.worldWidth, args.worldHeight, 0, 0.1, 10);
  camera.position.set(0, 0, 2);
  try {
    return renderPixels(r, scene, camera);
  } finally {
    geometry.dispose();
    material.dispose();
    heightMap.dispose();
  }
}

/** Sampler state as three uploads it, for checking that the material leaves the map alone. */
export function textureOverrideKeepsMap(): { before: number[]; after: number[]; sampled: number[]; same: boolean } {
  const r = renderer(8, 8);
  const map = checkerboardTexture({ size: 16, checks: 2 });
  const state = (t: Texture) => [t.magFilter, t.minFilter, t.wrapS, t.wrapT, t.anisotropy];
  const before = state(map);
  const material = new TextureMaterial({ map, magFilter: 'nearest', minFilter: 'nearest', wrap: 'mirror', anisotropy: 4 });
  const mesh = new Mesh(new PlaneGeometry(1, 1), material);
  r.render(new Scene().add(mesh), new OrthographicCamera(-0.5, 0.5, 0.5, -0.5, 0.1, 10).translateZ(1));
  const sampled = material.sampledTexture!;
  const out = { before, after: state(map), sampled: state(sampled), same: sampled === map };
  mesh.geometry.dispose();
  material.dispose();
  map.dispose();
  return out;
}

/** A baked pattern (bakePattern) on the canvas-filling quad, read at an explicit level with nearest filtering. */
export function textureBakedQuad(args: { width: number; height: number; pattern: Record<string, unknown>; size: number; level: number }): EncodedPixels {
  const r = renderer(args.width, args.height);
  const map = bakePattern(args.pattern, args.size);
  return renderUnitQuad(r, new TextureMaterial({ map, lod: 'level', level: args.level, magFilter: 'nearest', minFilter: 'nearestMipmapNearest' }), map);
}

/** Draws `material` on a quad exactly filling the canvas (orthographic), then frees it and `map`. */
function renderUnitQuad(r: ReturnType<typeof renderer>, material: TextureMaterial, map: Texture): EncodedPixels {
  const mesh = new Mesh(new PlaneGeometry(1, 1), material);
  mesh.position.set(0.5, 0.5, 0);
  const camera = new OrthographicCamera(0, 1, 1, 0, 0.1, 10);
  camera.position.set(0, 0, 1);
  try {
    return renderPixels(r, new Scene().add(mesh), camera);
  } finally {
    mesh.geometry.dispose();
    material.dispose();
    map.dispose();
  }
}

/**
 * textureFromFile on a PNG made in the page (a canvas with four coloured quadrants), drawn
 * on the canvas-filling quad; or, with `bad`, the message a broken file gets.
 */
export async function textureFileQuad(args: { size: number; bad?: 'type' | 'data'; image?: [number, number]; material?: QuadArgs['material'] }): Promise<EncodedPixels | { error: string; name: string }> {
  const c = document.createElement('canvas');
  const [w, h] = args.image ?? [4, 4];
  c.width = w;
  c.height = h;
  const g = c.getContext('2d')!;
  const colours = ['#ff0000', '#00ff00', '#0000ff', '#ffffff'];
  colours.forEach((col, k) => {
    g.fillStyle = col;
    g.fillRect((k % 2) * (w / 2), Math.floor(k / 2) * (h / 2), w / 2, h / 2);
  });
  const png = await new Promise<Blob>((ok) => c.toBlob((b) => ok(b!), 'image/png'));
  const file =
    args.bad === 'type'
      ? new File(['hello'], 'notes.txt', { type: 'text/plain' })
      : args.bad === 'data'
        ? new File([new Uint8Array([1, 2, 3, 4])], 'broken.png', { type: 'image/png' })
        : new File([png], 'quadrants.png', { type: 'image/png' });
  let map: Texture;
  try {
    map = await textureFromFile(file);
  } catch (e) {
    return { error: (e as Error).message, name: (e as Error).name };
  }
  return renderUnitQuad(renderer(args.size, args.size), new TextureMaterial({ map, magFilter: 'nearest', minFilter: 'nearest', ...args.material }), map);
}

/** The bundled photograph as loadPhoto gives it, drawn at level 9 (1×1: its mean colour) on an 8×8 quad. */
export async function texturePhoto(): Promise<{ width: number; height: number; colorSpace: string; mips: boolean; mean: EncodedPixels; full: EncodedPixels }> {
  const map = await loadPhoto('forest');
  const draw = (options: TextureMaterialOptions, size: number) => {
    const r = renderer(size, size);
    const material = new TextureMaterial({ map, ...options });
    const mesh = new Mesh(new PlaneGeometry(1, 1), material);
    mesh.position.set(0.5, 0.5, 0);
    const camera = new OrthographicCamera(0, 1, 1, 0, 0.1, 10);
    camera.position.set(0, 0, 1);
    const px = renderPixels(r, new Scene().add(mesh), camera);
    mesh.geometry.dispose();
    material.dispose();
    return px;
  };
  const img = map.image as { width: number; height: number };
  const out = {
    width: img.width,
    height: img.height,
    colorSpace: map.colorSpace,
    mips: map.generateMipmaps,
    mean: draw({ lod: 'level', level: 9 }, 8),
    full: draw({ lod: 'level', level: 0, magFilter: 'nearest', minFilter: 'nearest' }, 64),
  };
  map.dispose();
  return out;
}
