import {
  AdditiveBlending,
  AmbientLight,
  Color,
  FloatType,
  Mesh,
  MeshPhongMaterial,
  NoBlending,
  PerspectiveCamera,
  PointLight,
  Scene,
  SphereGeometry,
  SpotLight,
  WebGLRenderTarget,
  type Light,
  type Material,
  type WebGLRenderer,
} from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { lightPackCount } from '../../../../src/materials/lighting/packPool';
import { renderer, toBase64, type EncodedPixels } from '../../../../tools/page/gl';
import { mulberry32 } from '../../../shared/random';
import { floorAndBall } from '../../../../tools/page/floorAndBall';

/** A scene of many small lights over a floor, drawn by our material and by three's. */
export interface ManyLightsArgs {
  lights: number;
  kind?: 'point' | 'spot' | 'mixed';
  /** Range of each light (PointLight.distance); 0 for unlimited. */
  range?: number;
  options?: Record<string, unknown>;
  /** three's picture in additive passes of at most this many lights (a float target adds them exactly). */
  threePass?: number;
  /** Move every light by this much between the frames of ours (the picture compared is the last). */
  move?: number;
  /** A light just in front of the camera, its range crossing the near plane. */
  nearLight?: boolean;
  size?: number;
  seed?: number;
}

function makeLights(a: ManyLightsArgs): Light[] {
  const rnd = mulberry32(a.seed ?? 7);
  const range = a.range ?? 2;
  const lights: Light[] = [];
  for (let i = 0; i < a.lights; i++) {
    const spot = a.kind === 'spot' || (a.kind === 'mixed' && i % 3 === 0);
    const color = new Color().setHSL(rnd(), 0.8, 0.55);
    const intensity = (range > 0 ? 3 : 0.2) * (0.5 + rnd()) * Math.min(1, 150 / a.lights); // dense scenes dimmer, so that nothing saturates
    const l = spot ? new SpotLight(color, intensity * 2, range, 0.5 + rnd() * 0.4, rnd(), 2) : new PointLight(color, intensity, range, 2);
    l.position.set((rnd() - 0.5) * 12, 0.3 + rnd() * 1.2, (rnd() - 0.5) * 12);
    if (spot) {
      (l as SpotLight).target.position.set(l.position.x + (rnd() - 0.5) * 2, 0, l.position.z + (rnd() - 0.5) * 2);
      (l as SpotLight).target.updateMatrixWorld();
    }
    lights.push(l);
  }
  return lights;
}

function stage(a: ManyLightsArgs, material: Material, lights: Light[]) {
  const { scene, camera, geometries } = floorAndBall(material, lights);
  if (a.nearLight) {
    const near = new PointLight(0xffffff, 2, 3, 2);
    near.position.set(0, 5.4, 7.2); // 0.09 in front of the near plane
    lights.push(near);
    scene.add(near);
  }
  return { scene, camera, geometries };
}

// linear float pixels → sRGB bytes, top row first (both pictures go through this one function)
function encode(r: WebGLRenderer, target: WebGLRenderTarget, size: number): EncodedPixels {
  const f = new Float32Array(size * size * 4);
  r.readRenderTargetPixels(target, 0, 0, size, size, f);
  const out = new Uint8Array(f.length);
  const srgb = (x: number) => (x <= 0.0031308 ? 12.92 * x : 1.055 * Math.pow(x, 1 / 2.4) - 0.055);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size * 4; x++) {
      const v = f[(size - 1 - y) * size * 4 + x];
      out[y * size * 4 + x] = x % 4 === 3 ? 255 : Math.round(Math.min(Math.max(srgb(v), 0), 1) * 255);
    }
  }
  return { width: size, height: size, base64: toBase64(out) };
}

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

/**
 * Ours: drawn until its specialised program is compiled (or 30 s), then once more; every
 * program created inside a render() after the first is a frame that waited for a compile.
 */
async function drawOurs(r: WebGLRenderer, a: ManyLightsArgs, target: WebGLRenderTarget) {
  const material = new PhongModelMaterial({ brdf: 'three', color: 0xffffff, specular: 0x444444, shininess: 40, ...a.options });
  const lights = makeLights(a);
  const { scene, camera, geometries } = stage(a, material, lights);
  r.setRenderTarget(target);
  const warnings: string[] = [];
  const warn = console.warn;
  console.warn = (...args: unknown[]) => warnings.push(args.map(String).join(' '));
  let compiledInRender = 0;
  const frameTimes: number[] = [];
  const frame = () => {
    const before = r.info.programs?.length ?? 0;
    const t0 = performance.now();
    r.render(scene, camera);
    r.getContext().finish();
    frameTimes.push(performance.now() - t0);
    return (r.info.programs?.length ?? 0) - before;
  };
  try {
    frame(); // the first frame compiles the general program, as any new material does
    const start = performance.now();
    let frames = 0;
    do {
      await sleep(20);
      if (a.move) for (const l of lights) l.position.x += a.move;
      compiledInRender += frame();
      frames++;
    } while (material.lightProgram.startsWith('general') && performance.now() - start < 30_000 && (a.options?.lightLoop ?? 'auto') === 'auto');
    compiledInRender += frame();
    return { pixels: encode(r, target, a.size ?? 128), warnings, compiledInRender, drawnWith: material.lightProgram, frames, frameTimes, lights: lights.map((l) => l.position.clone()) };
  } finally {
    console.warn = warn;
    r.setRenderTarget(null);
    material.dispose();
    geometries.forEach((g) => g.dispose());
  }
}

/** three's picture, with `pass` lights at a time added into the float target. */
function drawThree(r: WebGLRenderer, a: ManyLightsArgs, target: WebGLRenderTarget, positions: { x: number; y: number; z: number }[]) {
  const all = makeLights(a);
  const material = new MeshPhongMaterial({ color: 0xffffff, specular: 0x444444, shininess: 40 });
  const { scene, camera, geometries } = stage(a, material, all); // the near light, if any, joins `all`
  scene.remove(...all);
  all.forEach((l, i) => l.position.copy(positions[i]));
  const pass = a.threePass ?? all.length;
  const ambient = scene.children.find((c) => (c as AmbientLight).isAmbientLight)!;
  r.setRenderTarget(target);
  r.autoClear = true;
  for (let first = 0; first < Math.max(all.length, 1); first += pass) {
    const batch = all.slice(first, first + pass);
    scene.add(...batch);
    ambient.visible = first === 0;
    material.blending = first === 0 ? NoBlending : AdditiveBlending;
    scene.background = first === 0 ? new Color(0) : null; // a background colour would clear the target every pass
    r.render(scene, camera);
    r.autoClear = false;
    scene.remove(...batch);
  }
  r.autoClear = true;
  r.setRenderTarget(null);
  const pixels = encode(r, target, a.size ?? 128);
  material.dispose();
  geometries.forEach((g) => g.dispose());
  return pixels;
}

/** Our picture and three's of the same many-light scene, with what ours compiled and warned. */
export async function manyLightsCompare(a: ManyLightsArgs) {
  const size = a.size ?? 128;
  const r = renderer(size, size);
  const target = new WebGLRenderTarget(size, size, { type: FloatType, depthBuffer: true });
  try {
    const ours = await drawOurs(r, a, target);
    const three = drawThree(r, a, target, ours.lights);
    return { ours: ours.pixels, three, warnings: ours.warnings, compiledInRender: ours.compiledInRender, drawnWith: ours.drawnWith, frames: ours.frames, frameTimes: ours.frameTimes };
  } finally {
    target.dispose();
  }
}

/** What the renderer holds after drawing one lit scene with `cameras` fresh cameras and `scenes` fresh scenes, one a frame. */
export function lightPackMemory(args: { cameras: number; scenes: number }) {
  const r = renderer(32, 32);
  const gl = r.getContext();
  let buffers = 0;
  const create = gl.createBuffer.bind(gl);
  const remove = gl.deleteBuffer.bind(gl);
  gl.createBuffer = () => (buffers++, create());
  gl.deleteBuffer = (b) => (b && buffers--, remove(b));
  const material = new PhongModelMaterial({ color: 0xffffff });
  const geometry = new SphereGeometry(1, 8, 4);
  const makeScene = () => {
    const scene = new Scene();
    const light = new PointLight(0xffffff, 1, 5);
    light.position.set(1, 1, 2);
    scene.add(new Mesh(geometry, material), light);
    return scene;
  };
  const base = new PerspectiveCamera(45, 1, 0.1, 10);
  base.position.set(0, 0, 4);
  const scene = makeScene();
  r.render(scene, base);
  const start = { textures: r.info.memory.textures, buffers, packs: lightPackCount(r) };
  for (let i = 0; i < args.cameras; i++) r.render(scene, base.clone());
  for (let i = 0; i < args.scenes; i++) r.render(makeScene(), base);
  r.render(scene, base);
  const end = { textures: r.info.memory.textures, buffers, packs: lightPackCount(r) };
  gl.createBuffer = create;
  gl.deleteBuffer = remove;
  material.dispose();
  geometry.dispose();
  return { start, end };
}
