// WebGPURenderer on its native WebGPU backend: the light sequence of the PackedLighting test
// (builds and frame time per step) under three's lighting, three's DynamicLighting addon and
// PackedLighting; and the frame cost of PhongModelNodeMaterial (brdf 'three') under PackedLighting
// against MeshPhongNodeMaterial under three's lighting. A frame is render() and a 1-pixel read of
// the canvas in the same task, which waits for the GPU.
import { Color, Mesh, PerspectiveCamera, PointLight, Scene, SphereGeometry, type Camera, type Object3D } from 'three';
import { DynamicLighting } from 'three/addons/lighting/DynamicLighting.js';
import { Lighting, MeshPhongNodeMaterial, WebGPURenderer } from 'three/webgpu';
import { PackedLighting } from '../../../src/webgpu/PackedLighting';
import { PhongModelNodeMaterial } from '../../../src/webgpu/PhongModelNodeMaterial';
import type { LightingSceneSpec } from '../../../tools/page/lightingScene';
import { countBuilds, lightSequenceScene, lightSequenceSteps, totalBuilds } from '../../../tools/page/webgpuLightSequence';

export type WebGPULighting = 'three' | 'dynamic' | 'packed';

const LIGHTINGS: Record<WebGPULighting, () => Lighting> = {
  three: () => new Lighting(),
  dynamic: () => new DynamicLighting(),
  packed: () => new PackedLighting(),
};

const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
const isWebGPU = (r: WebGPURenderer) => (r.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;

/** A fresh renderer per call, so no lighting inherits another's programs; native WebGPU or an error. */
async function webgpuRenderer(size: number, lighting: WebGPULighting): Promise<WebGPURenderer> {
  const make = LIGHTINGS[lighting];
  if (!make) throw new Error(`webgpuBench: lighting "${String(lighting)}" is not one of ${Object.keys(LIGHTINGS).join(', ')}`);
  const r = new WebGPURenderer({ antialias: false, alpha: false });
  r.lighting = make();
  await r.init();
  if (!isWebGPU(r)) {
    r.dispose();
    throw new Error('webgpuBench: three fell back to its WebGL2 backend; the bench needs native WebGPU (the flags in scripts/chromium.mjs, an http://127.0.0.1 page)');
  }
  r.setPixelRatio(1);
  r.setSize(size, size, false);
  r.setClearColor(0x000000, 1);
  document.body.appendChild(r.domElement);
  return r;
}

/** ms of render() + a 1-pixel read of the canvas; read in the render's task (a presented WebGPU canvas reads as zeros later). */
function frameTimer(r: WebGPURenderer, scene: Object3D, camera: Camera): () => Promise<number> {
  const pixel = document.createElement('canvas');
  pixel.width = pixel.height = 1;
  const ctx = pixel.getContext('2d', { willReadFrequently: true })!;
  return async () => {
    await nextFrame(); // three's light nodes refresh on the renderer's animation frame
    const t0 = performance.now();
    r.render(scene, camera);
    ctx.drawImage(r.domElement, 0, 0, 1, 1, 0, 0, 1, 1);
    ctx.getImageData(0, 0, 1, 1);
    return performance.now() - t0;
  };
}

export interface SequenceStep {
  name: string;
  /** Node-material builds the change caused. */
  builds: number;
  /** The frame right after the change (it does the rebuilding), then `frames` more. */
  changeMs: number;
  steadyMs: number[];
}

/** The light sequence under one lighting: the first frame, then each step's builds and frame times. */
export async function webgpuLightSequence(a: { lighting: WebGPULighting; spec: LightingSceneSpec; frames: number }) {
  countBuilds();
  const r = await webgpuRenderer(a.spec.size, a.lighting);
  const { scene, camera, lights, dispose } = lightSequenceScene(a.spec);
  const frame = frameTimer(r, scene, camera);
  const measure = async (name: string, change: () => void): Promise<SequenceStep> => {
    const start = totalBuilds();
    change();
    const changeMs = await frame();
    const builds = totalBuilds() - start;
    const steadyMs: number[] = [];
    for (let i = 0; i < a.frames; i++) steadyMs.push(await frame());
    return { name, builds, changeMs, steadyMs };
  };
  const steps = [await measure('first frame', () => undefined)];
  for (const [name, change] of lightSequenceSteps(scene as Scene, lights)) steps.push(await measure(name, change));
  dispose();
  r.dispose();
  r.domElement.remove();
  return { steps, webgpu: isWebGPU(r) };
}

/**
 * What the frame cost compares: PhongModelNodeMaterial (brdf 'three') under PackedLighting, MeshPhongNodeMaterial
 * under three's lighting, and MeshPhongNodeMaterial under PackedLighting (which splits the lighting's cost from the material's).
 */
export const PHONG_COST_CASES = {
  ours: { material: 'ours', lighting: 'packed' },
  three: { material: 'three', lighting: 'three' },
  'three, packed': { material: 'three', lighting: 'packed' },
} as const satisfies Record<string, { material: 'ours' | 'three'; lighting: WebGPULighting }>;
export type PhongCostCase = keyof typeof PHONG_COST_CASES;

/** ms per frame for a sphere filling most of the canvas under `lights` point lights, for one of PHONG_COST_CASES. */
export async function webgpuPhongFrameTimes(a: { which: PhongCostCase; lights: number; frames: number; size: number }) {
  const c = PHONG_COST_CASES[a.which];
  if (!c) throw new Error(`webgpuPhongFrameTimes: which "${String(a.which)}" is not one of ${Object.keys(PHONG_COST_CASES).join(', ')}`);
  const r = await webgpuRenderer(a.size, c.lighting);
  const scene = new Scene();
  for (let i = 0; i < a.lights; i++) {
    const l = new PointLight(new Color().setHSL(i / a.lights, 0.7, 0.6), 2, 0, 1);
    const t = (i / a.lights) * Math.PI * 2;
    l.position.set(Math.cos(t) * 3, Math.sin(t * 3) * 1.5, Math.sin(t) * 3 + 1);
    scene.add(l);
  }
  const colours = { specular: 0xffffff, shininess: 40 };
  const material = c.material === 'ours' ? new PhongModelNodeMaterial({ diffuse: 0xc8743a, brdf: 'three', ...colours }) : new MeshPhongNodeMaterial({ color: 0xc8743a, ...colours });
  const geometry = new SphereGeometry(1, 64, 32);
  scene.add(new Mesh(geometry, material));
  const camera = new PerspectiveCamera(45, 1, 0.1, 20);
  camera.position.set(0, 0, 2.7); // the sphere spans about 85% of the height
  const frame = frameTimer(r, scene, camera);
  for (let i = 0; i < 3; i++) await frame(); // builds, then warm-up
  const times: number[] = [];
  for (let i = 0; i < a.frames; i++) times.push(await frame());
  geometry.dispose();
  material.dispose();
  r.dispose();
  r.domElement.remove();
  return { times, webgpu: isWebGPU(r) };
}

/** The WebGPU adapter the page gets, for the results' provenance. */
export async function webgpuAdapterInfo() {
  const gpu = (navigator as unknown as { gpu?: { requestAdapter(): Promise<{ info?: Record<string, string> } | null> } }).gpu;
  const adapter = gpu ? await gpu.requestAdapter() : null;
  if (!adapter) return null;
  const info = adapter.info ?? {};
  return { vendor: info.vendor ?? '', architecture: info.architecture ?? '', device: info.device ?? '', description: info.description ?? '' };
}
