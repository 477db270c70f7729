// Scene for test/browser/exerciseFiles.test.ts: draws an exercise file's shaders (starter,
// solution, mistakes) as three.js ShaderMaterials in every view, the way the Exercises page
// grades (its geometry, camera and textures, 128² RGBA8 render target, linear values), and
// returns each view's pixels or the compile log. Takes the exercise as plain JSON.
import {
  AmbientLight,
  BoxGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  FrontSide,
  Mesh,
  PointLight,
  Scene,
  ShaderMaterial,
  SphereGeometry,
  UniformsLib,
  UniformsUtils,
  Vector3,
  WebGLRenderTarget,
  type BufferGeometry,
  type IUniform,
  type Texture,
} from 'three';
import { createCamera, createGeometry, createTextures } from '../../../../src/course/scene';
import type { ExerciseView, GeometryName, TextureName } from '../../../../src/course/format';
import { watchShaderErrors, withLineNumbers } from '../../../../src/lab/core/glslErrors';
import { renderer, toBase64, type EncodedPixels } from '../../../../tools/page/gl';

type Triple = [number, number, number];
type TextureValue = { texture: TextureName };
type Value = number | Triple | TextureValue;
type SceneLight = { type: 'ambient'; color: Triple } | { type: 'directional' | 'point'; color: Triple; position: Triple };

export interface FileView {
  label: string;
  camera: Triple;
  rotation?: Triple;
  scale?: Triple;
  uniforms: Record<string, Value>;
  sceneLights?: SceneLight[];
}
export interface FileExercise {
  id: string;
  geometry: string;
  lights?: boolean;
  doubleSided?: boolean;
  views: FileView[];
}
export interface Shaders {
  vertex: string;
  fragment: string;
}
export type DrawResult = { ok: true; views: EncodedPixels[] } | { ok: false; log: string };

const SIZE = 128;
let textures: Record<TextureName, Texture> | null = null;
const geometries = new Map<string, BufferGeometry>();

function texture(v: TextureValue): Texture {
  textures ??= createTextures();
  const t = textures[v.texture];
  if (!t) throw new Error(`unknown texture "${v.texture}"`);
  return t;
}

// 'sphere' and 'box' are new names in the file format; until the lab has them, these stand in.
function geometry(name: string): BufferGeometry {
  let g = geometries.get(name);
  if (!g) {
    if (name === 'sphere') g = new SphereGeometry(1, 48, 32);
    else if (name === 'box') g = new BoxGeometry(1.3, 1.3, 1.3);
    else g = createGeometry(name as GeometryName);
    geometries.set(name, g);
  }
  return g;
}

const uniformValue = (v: Value): unknown => (typeof v === 'number' ? v : Array.isArray(v) ? new Vector3(...v) : texture(v));

function addLights(scene: Scene, lights: SceneLight[] = []): void {
  for (const l of lights) {
    const color = new Color().setRGB(...l.color);
    if (l.type === 'ambient') scene.add(new AmbientLight(color, 1));
    else {
      // a directional light shines from its position towards its target, the origin
      const light = l.type === 'directional' ? new DirectionalLight(color, 1) : new PointLight(color, 1, 0, 0);
      light.position.set(...l.position);
      scene.add(light);
    }
  }
}

function readTarget(target: WebGLRenderTarget): EncodedPixels {
  const r = renderer(SIZE, SIZE);
  const raw = new Uint8Array(SIZE * SIZE * 4);
  r.readRenderTargetPixels(target, 0, 0, SIZE, SIZE, raw);
  const data = new Uint8Array(raw.length);
  const row = SIZE * 4;
  for (let y = 0; y < SIZE; y++) data.set(raw.subarray((SIZE - 1 - y) * row, (SIZE - y) * row), y * row);
  return { width: SIZE, height: SIZE, base64: toBase64(data) };
}

/** One pair of shaders drawn in every view of the exercise. */
function drawShaders(ex: FileExercise, code: Shaders, target: WebGLRenderTarget): DrawResult {
  const r = renderer(SIZE, SIZE);
  const own: Record<string, IUniform> = { time: { value: 0 } };
  for (const k of Object.keys(ex.views[0].uniforms)) own[k] = { value: null };
  const uniforms = ex.lights ? { ...UniformsUtils.clone(UniformsLib.lights), ...own } : own;
  // numbered as the Exercises page numbers the student's code, so the files compile as they will there
  const material = new ShaderMaterial({ vertexShader: withLineNumbers(code.vertex), fragmentShader: withLineNumbers(code.fragment), uniforms, lights: ex.lights === true, side: ex.doubleSided ? DoubleSide : FrontSide });
  let log: string | null = null;
  const stop = watchShaderErrors(r, (f) => (log ??= `${f.stage}: ${f.log}`));
  try {
    const views: EncodedPixels[] = [];
    for (const view of ex.views) {
      for (const [k, v] of Object.entries(view.uniforms)) uniforms[k].value = uniformValue(v);
      const scene = new Scene();
      const mesh = new Mesh(geometry(ex.geometry), material);
      if (view.rotation) mesh.rotation.set(...view.rotation);
      if (view.scale) mesh.scale.set(...view.scale);
      scene.add(mesh);
      addLights(scene, view.sceneLights);
      r.setRenderTarget(target);
      r.setClearColor(0x000000, 0);
      r.clear();
      r.render(scene, createCamera(view as unknown as ExerciseView));
      r.setRenderTarget(null);
      if (log) return { ok: false, log };
      views.push(readTarget(target));
    }
    return { ok: true, views };
  } finally {
    stop();
    material.dispose();
  }
}

/** Every named pair of shaders of one exercise, drawn in all its views. */
export function drawExerciseFile(args: { exercise: FileExercise; shaders: Record<string, Shaders> }): Record<string, DrawResult> {
  const target = new WebGLRenderTarget(SIZE, SIZE);
  try {
    return Object.fromEntries(Object.entries(args.shaders).map(([name, code]) => [name, drawShaders(args.exercise, code, target)]));
  } finally {
    target.dispose();
  }
}
