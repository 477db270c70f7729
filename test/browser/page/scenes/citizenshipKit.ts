// Shared pieces of the "citizenship" scenes (test/browser/citizenship*.test.ts): our materials
// must behave as three.js materials do in any scene — fog, clipping, shadows, every map and
// base Material parameter. Every case builds one scene twice, once with three's material and
// once with ours, and renders both with the same renderer.
//
// Only a const object is exported: registerScenes exposes every exported *function* of the
// scene modules to the Node side, and these helpers are not scenes.
import {
  AmbientLight,
  ClampToEdgeWrapping,
  CubeTexture,
  DataTexture,
  DirectionalLight,
  HemisphereLight,
  LinearFilter,
  LinearMipmapLinearFilter,
  Mesh,
  MeshBasicMaterial,
  MeshPhongMaterial,
  NearestFilter,
  NoColorSpace,
  NoToneMapping,
  Object3D,
  PCFShadowMap,
  PerspectiveCamera,
  PlaneGeometry,
  PointLight,
  RepeatWrapping,
  RGBAFormat,
  Scene,
  SpotLight,
  SRGBColorSpace,
  type Camera,
  type ColorSpace,
  type Light,
  type Material,
  type MeshPhongMaterialParameters,
  type WebGLRenderer,
} from 'three';
import { PhongModelMaterial, type PhongModelOptions } from '../../../../src/materials/PhongModelMaterial';
import { renderPixels, type EncodedPixels } from '../../../../tools/page/gl';

export type V3 = [number, number, number];
export type RGBA = [number, number, number, number];

/** Makes the material of one mesh: three's MeshPhongMaterial(P), or ours with the same P. */
export interface Make {
  readonly which: 'three' | 'ours';
  phong(p?: MeshPhongMaterialParameters): Material;
}

export const threeMake: Make = { which: 'three', phong: (p = {}) => new MeshPhongMaterial(p) };
// The contract: PhongModelMaterial({ brdf: 'three', ...P }) draws as MeshPhongMaterial(P).
// `brdf` and three's parameter names are what the new core accepts; cast until its option
// types say so.
export const oursMake: Make = { which: 'ours', phong: (p = {}) => new PhongModelMaterial({ brdf: 'three', ...p } as unknown as PhongModelOptions) as unknown as Material };

export interface Built {
  scene: Scene;
  camera: Camera;
  /** Renderer state for this case (shadows, clipping, tone mapping); undone by resetRenderer. */
  setup?: (r: WebGLRenderer) => void;
}

/** Back to the state every case starts from. */
function resetRenderer(r: WebGLRenderer): void {
  r.shadowMap.enabled = false;
  r.shadowMap.type = PCFShadowMap;
  r.clippingPlanes = [];
  r.localClippingEnabled = false;
  r.toneMapping = NoToneMapping;
  r.toneMappingExposure = 1;
}

/** Geometries and shadow maps of a scene (materials and textures stay: their programs are reused by later cases). */
function disposeScene(scene: Object3D): void {
  scene.traverse((o) => {
    (o as Mesh).geometry?.dispose();
    const light = o as Light & { shadow?: { dispose(): void } };
    if (light.isLight && light.shadow) light.shadow.dispose();
  });
}

/** Renders a scene built by `build` with the given maker and tears it down. */
function renderBuilt(r: WebGLRenderer, build: () => Built): EncodedPixels {
  const b = build();
  resetRenderer(r);
  try {
    b.setup?.(r);
    b.scene.updateMatrixWorld(true);
    return renderPixels(r, b.scene, b.camera);
  } finally {
    resetRenderer(r);
    disposeScene(b.scene);
  }
}

function perspective(position: V3, target: V3, fov = 40, near = 0.1, far = 60): PerspectiveCamera {
  const c = new PerspectiveCamera(fov, 1, near, far);
  c.position.fromArray(position);
  c.lookAt(...target);
  c.updateMatrixWorld(true);
  return c;
}

/** Adds a light and, for lights with one, its target (so its matrix updates). */
function addLight<L extends Light>(scene: Scene, light: L, position?: V3, target?: V3): L {
  if (position) light.position.fromArray(position);
  scene.add(light);
  const t = (light as unknown as DirectionalLight).target;
  if (t) {
    if (target) t.position.fromArray(target);
    scene.add(t);
  }
  return light;
}

/** The usual lights: ambient, a directional key light and a warm point light. */
function standardLights(scene: Scene): void {
  addLight(scene, new AmbientLight(0x404040, 1));
  addLight(scene, new DirectionalLight(0xffffff, 1.1), [2, 3, 4], [0, 0, 0]);
  addLight(scene, new PointLight(0xffbb88, 5, 0, 2), [-2, 1, 2.5]);
}

/** Every light kind three has (but LightProbe and RectAreaLight). */
function everyLight(scene: Scene): void {
  addLight(scene, new AmbientLight(0x303040, 1));
  addLight(scene, new HemisphereLight(0x88aaff, 0x442211, 0.6), [0, 1, 0]);
  addLight(scene, new DirectionalLight(0xffffff, 0.8), [3, 4, 5], [0, 0, 0]);
  addLight(scene, new PointLight(0xffcc88, 6, 8, 2), [1.6, 1.2, 2.0]);
  addLight(scene, new SpotLight(0x88ccff, 12, 0, Math.PI / 9, 0.4, 1.5), [-0.5, 2.2, 2.4], [0, 0, 0]);
}

// ---- textures, all generated in code (cached per page: the same objects are given to both materials)

interface TexOptions {
  colorSpace?: ColorSpace;
  filter?: 'linear' | 'nearest' | 'mipmap';
  wrap?: 'repeat' | 'clamp';
}

/** A DataTexture of w×h texels, texel (i, j) at uv ((i+½)/w, (j+½)/h) (row 0 is v = 0), values 0…1. */
function dataTexture(w: number, h: number, f: (u: number, v: number, i: number, j: number) => RGBA, o: TexOptions = {}): DataTexture {
  const data = new Uint8Array(w * h * 4);
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const c = f((i + 0.5) / w, (j + 0.5) / h, i, j);
      for (let k = 0; k < 4; k++) data[(j * w + i) * 4 + k] = Math.max(0, Math.min(255, Math.round(c[k] * 255)));
    }
  }
  const t = new DataTexture(data, w, h, RGBAFormat);
  t.colorSpace = o.colorSpace ?? SRGBColorSpace;
  const filter = o.filter ?? 'mipmap';
  t.magFilter = filter === 'nearest' ? NearestFilter : LinearFilter;
  t.minFilter = filter === 'nearest' ? NearestFilter : filter === 'linear' ? LinearFilter : LinearMipmapLinearFilter;
  t.generateMipmaps = filter === 'mipmap';
  t.wrapS = t.wrapT = o.wrap === 'clamp' ? ClampToEdgeWrapping : RepeatWrapping;
  t.needsUpdate = true;
  return t;
}

const cache = new Map<string, unknown>();
function cached<T>(key: string, make: () => T): T {
  if (!cache.has(key)) cache.set(key, make());
  return cache.get(key) as T;
}

const TAU = 2 * Math.PI;
const normalRGB = (x: number, y: number, z: number): RGBA => {
  const l = Math.hypot(x, y, z);
  return [0.5 + (0.5 * x) / l, 0.5 + (0.5 * y) / l, 0.5 + (0.5 * z) / l, 1];
};
/** Object-space normal of three's SphereGeometry at uv (theta = (1 − v)·π, phi = u·2π). */
const sphereNormal = (u: number, v: number): V3 => {
  const theta = (1 - v) * Math.PI;
  const phi = u * TAU;
  return [-Math.cos(phi) * Math.sin(theta), Math.cos(theta), Math.sin(phi) * Math.sin(theta)];
};

export const textures = {
  /** A smooth colour image (sRGB), mip-mapped. */
  color: () => cached('color', () => dataTexture(64, 64, (u, v) => [0.5 + 0.45 * Math.cos(TAU * u), 0.2 + 0.7 * v, 0.5 + 0.45 * Math.sin(TAU * 2 * u), 1])),
  /** The colour image with an alpha channel of bands (for alphaTest). */
  colorAlpha: () => cached('colorAlpha', () => dataTexture(64, 64, (u, v) => [0.8, 0.3 + 0.6 * u, 0.3 + 0.5 * v, 0.5 + 0.5 * Math.sin(TAU * 4 * u + TAU * 2 * v)])),
  /** Tangent-space bumps. */
  normalTangent: () =>
    cached('normalTangent', () => dataTexture(64, 64, (u, v) => normalRGB(0.6 * Math.sin(TAU * 6 * u), 0.6 * Math.cos(TAU * 4 * v), 1), { colorSpace: NoColorSpace })),
  /** Object-space normals of three's sphere, tilted by a wave (for ObjectSpaceNormalMap). */
  normalObject: () =>
    cached('normalObject', () =>
      dataTexture(
        128,
        64,
        (u, v) => {
          const [x, y, z] = sphereNormal(u, v);
          const w = 0.35 * Math.sin(TAU * 5 * u) * Math.sin(Math.PI * v);
          return normalRGB(x + w, y + 0.5 * w, z - w);
        },
        { colorSpace: NoColorSpace, filter: 'linear' },
      ),
    ),
  /** A height field of soft bumps (bumpMap, displacementMap). */
  height: () =>
    cached('height', () =>
      dataTexture(
        64,
        64,
        (u, v) => {
          const hgt = 0.5 + 0.25 * Math.sin(TAU * 4 * u) + 0.25 * Math.cos(TAU * 3 * v);
          return [hgt, hgt, hgt, 1];
        },
        { colorSpace: NoColorSpace, filter: 'linear' },
      ),
    ),
  /** Bands in the green channel (alphaMap reads green). */
  alpha: () => cached('alpha', () => dataTexture(64, 64, (u, v) => [0, 0.15 + 0.85 * (0.5 + 0.5 * Math.sin(TAU * 5 * u + TAU * v)), 0, 1], { colorSpace: NoColorSpace })),
  /** A coloured grid (emissiveMap). */
  emissive: () => cached('emissive', () => dataTexture(32, 32, (_u, _v, i, j) => (i % 8 < 2 || j % 8 < 2 ? [1, 0.6, 0.1, 1] : [0.05, 0.1, 0.3, 1]))),
  /** Stripes in red (specularMap reads red). */
  specular: () => cached('specular', () => dataTexture(64, 64, (u) => [0.5 + 0.5 * Math.sin(TAU * 8 * u), 0, 0, 1], { colorSpace: NoColorSpace })),
  /** Occlusion in red (aoMap reads red). */
  ao: () => cached('ao', () => dataTexture(64, 64, (u, v) => [0.2 + 0.8 * Math.abs(Math.sin(TAU * 3 * u) * Math.cos(TAU * 2 * v)), 0, 0, 1], { colorSpace: NoColorSpace })),
  /** A coloured light map. */
  light: () => cached('light', () => dataTexture(64, 64, (u, v) => [0.2 + 0.6 * u, 0.3 + 0.5 * v, 0.6 - 0.4 * u * v, 1])),
  /** Stripes for backdrops (behind transparent objects). */
  stripes: () => cached('stripes', () => dataTexture(16, 16, (_u, _v, i, j) => ((i + j) % 4 < 2 ? [0.9, 0.85, 0.2, 1] : [0.1, 0.3, 0.7, 1]), { filter: 'nearest' })),
  /** A cube map of six DataTextures, each face its own colour and gradient. */
  cube: (mapping?: number) =>
    cached(`cube${mapping ?? ''}`, () => {
      const base: V3[] = [
        [0.9, 0.3, 0.2],
        [0.2, 0.8, 0.3],
        [0.3, 0.4, 0.95],
        [0.9, 0.9, 0.3],
        [0.8, 0.3, 0.9],
        [0.3, 0.9, 0.9],
      ];
      const faces = base.map((c) => dataTexture(32, 32, (u, v) => [c[0] * (0.4 + 0.6 * u), c[1] * (0.4 + 0.6 * v), c[2] * (0.7 + 0.3 * u * v), 1]));
      const cube = new CubeTexture(faces as unknown as HTMLImageElement[]);
      cube.colorSpace = SRGBColorSpace;
      cube.format = RGBAFormat;
      cube.generateMipmaps = true;
      cube.minFilter = LinearMipmapLinearFilter;
      if (mapping !== undefined) cube.mapping = mapping as CubeTexture['mapping'];
      cube.needsUpdate = true;
      return cube;
    }),
};

/** A striped, unlit backdrop plane facing +z (the same in both renders). */
function backdrop(z = -1.5, size = 8): Mesh {
  const m = new Mesh(new PlaneGeometry(size, size), new MeshBasicMaterial({ map: textures.stripes() }));
  m.position.z = z;
  return m;
}

export interface PairResult {
  three: EncodedPixels;
  ours: EncodedPixels;
  /** three's scene without the feature under test, to show that the feature changes the picture. */
  control?: EncodedPixels;
}

/** Renders `build` with three's materials, with ours, and optionally three's control. */
function renderPair(r: WebGLRenderer, build: (m: Make, on: boolean) => Built, control: boolean): PairResult {
  const three = renderBuilt(r, () => build(threeMake, true));
  const ours = renderBuilt(r, () => build(oursMake, true));
  return { three, ours, control: control ? renderBuilt(r, () => build(threeMake, false)) : undefined };
}

export const kit = { renderPair, renderBuilt, resetRenderer, disposeScene, perspective, addLight, standardLights, everyLight, dataTexture, textures, backdrop, threeMake, oursMake };
