// Scenes for test/browser/pattern*.test.ts (and, imported, bench/aa.bench.ts): a PatternMaterial
// on a PlaneGeometry, seen square-on (orthographic: uv affine in the pixel) or at a grazing angle
// (perspective), rendered to the canvas (8-bit sRGB) or to float targets (linear) for error figures.
import {
  AmbientLight,
  DirectionalLight,
  FloatType,
  Matrix4,
  Mesh,
  OrthographicCamera,
  PerspectiveCamera,
  PlaneGeometry,
  PointLight,
  RGBAFormat,
  Scene,
  SphereGeometry,
  WebGLRenderTarget,
  type Camera,
  type Material,
  type WebGLRenderer,
} from 'three';
import { PatternMaterial, type PatternOptions } from '../../../../src/materials/PatternMaterial';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { PatternGroundTruthMaterial } from '../../../../src/materials/pattern/PatternGroundTruthMaterial';
import { planeUvJacobian } from '../../../../src/reference/aa/planeUv';
import { renderer, renderPixels, type EncodedPixels } from '../gl';

/** How the plane is seen. */
export type PlaneView =
  /** Orthographic, square-on; the frame shows uv [u0, u1] × [v0, v1]. */
  | { kind: 'frontal'; u0: number; u1: number; v0: number; v1: number; rotation?: number }
  /** Perspective over a plane lying flat (uv: u along +x, v away from the camera). */
  | { kind: 'grazing'; height: number; pitchDeg: number; yawDeg?: number; fov?: number };

export interface PlaneSceneArgs {
  width: number;
  height: number;
  view: PlaneView;
  /** Sub-pixel camera shift in pixels (setViewOffset), for the flicker figure. */
  shift?: [number, number];
  material: PatternOptions;
}

const PLANE_SIZE = 200;

export interface PlaneScene {
  scene: Scene;
  camera: Camera;
  mesh: Mesh;
  planeSize: [number, number];
}

/** Builds the plane and its camera for a view; the mesh's material is set by the caller. */
export function patternBuildPlane(args: Omit<PlaneSceneArgs, 'material'>): PlaneScene {
  const { width, height, view } = args;
  const scene = new Scene();
  let camera: Camera;
  let mesh: Mesh;
  let planeSize: [number, number];
  if (view.kind === 'frontal') {
    planeSize = [1, 1];
    mesh = new Mesh(new PlaneGeometry(1, 1));
    mesh.rotation.z = view.rotation ?? 0;
    const cam = new OrthographicCamera(view.u0 - 0.5, view.u1 - 0.5, view.v1 - 0.5, view.v0 - 0.5, 0.1, 10);
    cam.position.set(0, 0, 2);
    if (args.shift) cam.setViewOffset(width, height, args.shift[0], args.shift[1], width, height);
    camera = cam;
  } else {
    planeSize = [PLANE_SIZE, PLANE_SIZE];
    // Many triangles: float32 perspective interpolation across a single huge triangle that the
    // near plane clips loses uv precision in the far distance (whole periods at high frequency).
    mesh = new Mesh(new PlaneGeometry(PLANE_SIZE, PLANE_SIZE, 64, 64));
    mesh.rotation.x = -Math.PI / 2;
    mesh.position.set(0, 0, -PLANE_SIZE / 2 + 2);
    const cam = new PerspectiveCamera(view.fov ?? 50, width / height, 0.05, 1000);
    cam.position.set(0, view.height, 0);
    cam.rotation.order = 'YXZ';
    cam.rotation.set((-view.pitchDeg * Math.PI) / 180, ((view.yawDeg ?? 0) * Math.PI) / 180, 0);
    if (args.shift) cam.setViewOffset(width, height, args.shift[0], args.shift[1], width, height);
    camera = cam;
  }
  scene.add(mesh);
  scene.updateMatrixWorld(true);
  camera.updateMatrixWorld(true);
  return { scene, camera, mesh, planeSize };
}

/** inverse(P·V·M), column-major: what planeUv (GLSL and twin) takes. */
export function patternClipToObject(s: PlaneScene): number[] {
  const m = new Matrix4().multiplyMatrices(s.camera.projectionMatrix, s.camera.matrixWorldInverse).multiply(s.mesh.matrixWorld);
  return m.invert().toArray();
}

/** Renders the PatternMaterial to the canvas; returns sRGB pixels (top row first) and the plane's projective map. */
export function patternRenderPlane(args: PlaneSceneArgs): { pixels: EncodedPixels; clipToObject: number[]; planeSize: [number, number] } {
  const r = renderer(args.width, args.height);
  const s = patternBuildPlane(args);
  const material = new PatternMaterial(args.material);
  s.mesh.material = material;
  const pixels = renderPixels(r, s.scene, s.camera);
  material.dispose();
  s.mesh.geometry.dispose();
  return { pixels, clipToObject: patternClipToObject(s), planeSize: s.planeSize };
}

let target: WebGLRenderTarget | null = null;

/** Renders into a float target and reads the linear RGBA values back (bottom row first). */
export function patternRenderLinear(r: WebGLRenderer, s: PlaneScene, material: Material, width: number, height: number): Float32Array {
  if (!target || target.width !== width || target.height !== height) {
    target?.dispose();
    target = new WebGLRenderTarget(width, height, { type: FloatType, format: RGBAFormat, depthBuffer: true });
  }
  s.mesh.material = material;
  r.setRenderTarget(target);
  r.setClearColor(0x000000, 0);
  r.clear();
  r.render(s.scene, s.camera);
  const out = new Float32Array(width * height * 4);
  r.readRenderTargetPixels(target, 0, 0, width, height, out);
  r.setRenderTarget(null);
  r.setClearColor(0x000000, 1);
  return out;
}

/**
 * Periods per pixel at each pixel (bottom row first): the longer side of the pixel's exact
 * footprint in uv, times the frequency; 0 where the plane does not cover the pixel.
 */
export function patternFootprints(s: PlaneScene, width: number, height: number, frequency: number, covered: Float32Array): Float32Array {
  const m = patternClipToObject(s);
  const out = new Float32Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      if (covered[i * 4 + 3] < 0.5) continue;
      const [jx, jy] = planeUvJacobian([x + 0.5, y + 0.5], [width, height], m, s.planeSize);
      out[i] = frequency * Math.max(Math.hypot(jx[0], jx[1]), Math.hypot(jy[0], jy[1]));
    }
  }
  return out;
}

export interface ErrorArgs {
  width: number;
  height: number;
  view: PlaneView;
  /** Pattern options shared by every mode (antialias is set per mode). */
  material: PatternOptions;
  modes: { label: string; options: PatternOptions }[];
  truthSamples?: number;
  /** Footprint range counted, in periods per pixel. */
  range?: [number, number];
}

/** RMSE in linear RGB of each mode against the ground truth, split at one period per pixel. */
export function patternErrors(args: ErrorArgs) {
  const { width, height } = args;
  const r = renderer(width, height);
  const s = patternBuildPlane(args);
  const m = args.material;
  const truthMat = new PatternGroundTruthMaterial({
    pattern: m.pattern,
    color1: m.color1,
    color2: m.color2,
    frequency: m.frequency,
    width: m.width,
    samples: args.truthSamples ?? 16,
  });
  const truth = patternRenderLinear(r, s, truthMat, width, height);
  truthMat.dispose();
  const foot = patternFootprints(s, width, height, m.frequency ?? 10, truth);
  const [lo, hi] = args.range ?? [0, Infinity];
  const result: Record<string, { magnified: number; minified: number; all: number }> = {};
  let counts = { magnified: 0, minified: 0 };
  for (const mode of args.modes) {
    const mat = new PatternMaterial({ ...m, ...mode.options });
    const img = patternRenderLinear(r, s, mat, width, height);
    mat.dispose();
    const sums = { magnified: 0, minified: 0 };
    counts = { magnified: 0, minified: 0 };
    for (let i = 0; i < width * height; i++) {
      const fp = foot[i];
      if (fp <= 0 || fp < lo || fp > hi) continue;
      const o = i * 4;
      const d0 = img[o] - truth[o], d1 = img[o + 1] - truth[o + 1], d2 = img[o + 2] - truth[o + 2];
      const e = (d0 * d0 + d1 * d1 + d2 * d2) / 3;
      const region = fp < 1 ? 'magnified' : 'minified';
      sums[region] += e;
      counts[region]++;
    }
    result[mode.label] = {
      magnified: Math.sqrt(sums.magnified / Math.max(counts.magnified, 1)),
      minified: Math.sqrt(sums.minified / Math.max(counts.minified, 1)),
      all: Math.sqrt((sums.magnified + sums.minified) / Math.max(counts.magnified + counts.minified, 1)),
    };
  }
  s.mesh.geometry.dispose();
  return { errors: result, counts };
}

/**
 * A lit sphere drawn twice: PatternMaterial (lit) and PhongModelMaterial with the given options,
 * under one directional, one point and one ambient light. Returns both images (top row first).
 */
export function patternLitSphere(args: { size: number; pattern: PatternOptions; phong: Record<string, unknown> }) {
  const r = renderer(args.size, args.size);
  const scene = new Scene();
  const sun = new DirectionalLight(0xffffff, 1.3);
  sun.position.set(2, 3, 4);
  const bulb = new PointLight(0xffaa66, 4, 0, 2);
  bulb.position.set(-1.5, 0.5, 1.8);
  scene.add(sun, bulb, new AmbientLight(0x404060, 1));
  const mesh = new Mesh(new SphereGeometry(1, 128, 96));
  scene.add(mesh);
  const camera = new PerspectiveCamera(40, 1, 0.1, 20);
  camera.position.set(0, 0.3, 3.3);
  camera.lookAt(0, 0, 0);
  const out: EncodedPixels[] = [];
  for (const material of [new PatternMaterial(args.pattern), new PhongModelMaterial(args.phong)] as Material[]) {
    mesh.material = material;
    out.push(renderPixels(r, scene, camera));
    material.dispose();
  }
  mesh.geometry.dispose();
  return { pattern: out[0], phong: out[1] };
}
