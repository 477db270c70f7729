// The converter (src/materials/convert) on real models: the Draco-compressed GLB models that
// ship in the npm package @pmndrs/assets (base64 data-URL modules, CC0), loaded with three's
// GLTFLoader + DRACOLoader, the decoder served from three's own package. Nothing comes from
// the network. Called from test/browser/convert.models.test.ts.
import {
  Color, CubeTexture, Group, MeshPhongMaterial, PerspectiveCamera, RepeatWrapping, Scene, TextureLoader, type Material, type Mesh, type MeshStandardMaterial, type Object3D, type Texture, type WebGLRenderer,
} from 'three';
import type { GLTF } from 'three/addons/loaders/GLTFLoader.js';
import { phongParametersOf } from '../../../../src/materials/convert/phongParameters';
import { convertToPhongModel, toPhongModel } from '../../../../src/materials/convert/toPhongModel';
import type { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';
import { cubeSky, framedModel, modelGltf } from '../../../../tools/page/models';

/** The test Vite server serves the repository root: three's Draco decoder, from node_modules. */

/**
 * The package's three models (all it ships), as glTF has them:
 * - pmndrs: a rounded cube, baseColorTexture (a JPEG), double-sided, rough 0.5, metal 0;
 * - bunny: alphaMode BLEND (transparent), double-sided, grey 0.8, rough 0.5, metal 0;
 * - suzi: an empty material, i.e. glTF's defaults (white, metal 1, rough 1), front side.
 * And one dressed copy, since no model of the package has a normal or emissive map:
 * - pmndrsDressed: pmndrs with a normal map of the same package (@pmndrs/assets/normals,
 *   tiled 2×2), emissive colour with its map (the model's own texture) and alphaTest.
 */
export const CONVERT_MODELS = ['pmndrs', 'bunny', 'suzi', 'pmndrsDressed'] as const;

/** The clear colour: no lit grey or textured-grey surface under white light can be exactly this. */
const BACKGROUND = new Color(1, 0, 1);
const BACKGROUND_RGB: [number, number, number] = [255, 0, 255];

let dressed: Promise<Map<Material, Material>> | null = null;

/** Decoded once per page (tools/page/models.ts); a name it does not know is said with this page's list. */
function gltfOf(name: string): Promise<GLTF> {
  if (!CONVERT_MODELS.includes(name as never)) throw new Error(`no model "${name}"; models: ${CONVERT_MODELS.join(', ')}`);
  return modelGltf(name);
}

function meshesOf(root: Object3D): Mesh[] {
  const meshes: Mesh[] = [];
  root.traverse((o) => void ((o as Mesh).isMesh && meshes.push(o as Mesh)));
  return meshes;
}

function materialsOf(mesh: Mesh): Material[] {
  return Array.isArray(mesh.material) ? mesh.material : [mesh.material];
}

/** pmndrs's materials, each cloned once (textures stay shared) and given the maps the package's models lack. */
function dressedMaterials(): Promise<Map<Material, Material>> {
  if (!dressed) {
    dressed = Promise.all([gltfOf('pmndrs'), import('@pmndrs/assets/normals/0001.webp.js')]).then(async ([gltf, normal]) => {
      const normalMap: Texture = await new TextureLoader().loadAsync(normal.default);
      normalMap.wrapS = normalMap.wrapT = RepeatWrapping;
      normalMap.repeat.set(2, 2);
      normalMap.name = '@pmndrs/assets/normals/0001';
      const out = new Map<Material, Material>();
      for (const mesh of meshesOf(gltf.scene)) {
        for (const source of materialsOf(mesh)) {
          if (out.has(source)) continue;
          const m = (source as MeshStandardMaterial).clone();
          m.name = `${source.name} (dressed)`;
          m.normalMap = normalMap;
          m.normalScale.set(0.8, -0.8);
          m.emissive.setRGB(0.12, 0.07, 0.03);
          m.emissiveMap = m.map;
          m.alphaTest = 0.25;
          out.set(source, m);
        }
      }
      return out;
    });
  }
  return dressed;
}

/**
 * A fresh copy of a model's tree (Object3D.clone: geometry and materials shared with the
 * loaded glTF, whose own meshes are never touched here).
 */
async function modelRoot(name: string): Promise<Object3D> {
  if (name === 'pmndrsDressed') {
    const [gltf, swap] = await Promise.all([gltfOf('pmndrs'), dressedMaterials()]);
    const root = gltf.scene.clone();
    for (const mesh of meshesOf(root)) {
      mesh.material = Array.isArray(mesh.material) ? mesh.material.map((m) => swap.get(m)!) : swap.get(mesh.material)!;
    }
    root.name = name;
    return root;
  }
  const root = (await gltfOf(name)).scene.clone();
  root.name = name;
  return root;
}

// ---- what the structure test compares

interface TextureRef {
  uuid: string;
  name: string;
}
const textureRef = (t: Texture | null | undefined): TextureRef | null => (t ? { uuid: t.uuid, name: t.name } : null);

/** The fields the conversion must carry, from any material (undefined where the type lacks one). */
function carriedFields(m: Material) {
  const f = m as unknown as Record<string, unknown>;
  const color = (c: unknown) => ((c as Color | undefined)?.isColor ? (c as Color).toArray() : null);
  return {
    map: textureRef(f.map as Texture | null),
    normalMap: textureRef(f.normalMap as Texture | null),
    emissiveMap: textureRef(f.emissiveMap as Texture | null),
    emissive: color(f.emissive),
    emissiveIntensity: f.emissiveIntensity as number,
    side: m.side,
    transparent: m.transparent,
    alphaTest: m.alphaTest,
    opacity: m.opacity,
    normalScale: (f.normalScale as { x: number; y: number } | undefined) ? [(f.normalScale as { x: number }).x, (f.normalScale as { y: number }).y] : null,
  };
}

/** A source material as the report shows it: its type and its PBR values. */
function describeSource(m: Material) {
  const s = m as MeshStandardMaterial;
  return { name: m.name, type: m.type, color: s.color?.toArray(), roughness: s.roughness, metalness: s.metalness, ...carriedFields(m) };
}

/**
 * Test 1. Every model, each twice (the two copies share their loader's materials), under one
 * root; convertToPhongModel on it. Per source material: its meshes, their converted
 * materials (one expected), object identities of the textures, and the carried fields of
 * both sides.
 */
export async function convertModelsStructure() {
  const root = new Group();
  const modelOfMesh = new Map<Mesh, string>();
  for (const name of CONVERT_MODELS) {
    for (let copy = 0; copy < 2; copy++) {
      const model = await modelRoot(name);
      for (const mesh of meshesOf(model)) modelOfMesh.set(mesh, name);
      root.add(model);
    }
  }
  const meshes = meshesOf(root);
  const sourceSlots = meshes.map((mesh) => materialsOf(mesh));
  const distinctSources = [...new Set(sourceSlots.flat())];
  const count = convertToPhongModel(root, { brdf: 'three' });
  const convertedSlots = meshes.map((mesh) => materialsOf(mesh));
  const distinctConverted = new Set(convertedSlots.flat());

  const materials = distinctSources.map((source) => {
    const converted = new Set<Material>();
    const models = new Set<string>();
    let slots = 0;
    sourceSlots.forEach((list, i) =>
      list.forEach((m, k) => {
        if (m !== source) return;
        slots++;
        models.add(modelOfMesh.get(meshes[i])!);
        converted.add(convertedSlots[i][k]);
      }),
    );
    const [c] = [...converted] as (Material & Partial<PhongModelMaterial>)[];
    const src = source as unknown as Record<string, unknown>;
    const out = c as unknown as Record<string, unknown>;
    return {
      models: [...models],
      slots,
      convertedCount: converted.size,
      convertedIsNew: c !== source,
      isPhongModelMaterial: c.isPhongModelMaterial === true,
      brdf: c.brdf,
      convertedType: c.type,
      // The same texture objects (GPU uploads shared), not copies.
      sameTexture: Object.fromEntries(['map', 'normalMap', 'emissiveMap'].map((k) => [k, out[k] === src[k]])),
      // Colours are copies: editing one material leaves the other alone.
      emissiveIsCopy: out.emissive !== src.emissive,
      source: describeSource(source),
      converted: { ...carriedFields(c), shininess: c.shininess, specular: c.specular?.toArray(), diffuse: (c.diffuse as Color | undefined)?.toArray() },
    };
  });
  for (const m of distinctConverted) m.dispose();
  return { meshes: meshes.length, slots: sourceSlots.flat().length, distinctSources: distinctSources.length, count, distinctConverted: distinctConverted.size, materials };
}

// ---- rendering

/** A fixed view framing the model's bounding box: camera, one directional and one ambient light. */
function framedScene(root: Object3D): { scene: Scene; camera: PerspectiveCamera } {
  return framedModel(root, BACKGROUND, (distance, radius) => Math.max(distance - 2 * radius, distance * 0.01));
}

/** Shader errors (renderer.debug.onShaderError), programs three marked not runnable, and gl.getError, around some renders. */
function watchErrors(r: WebGLRenderer) {
  const errors: string[] = [];
  const gl = r.getContext();
  r.debug.checkShaderErrors = true;
  r.debug.onShaderError = (context, program, vs, fs) => {
    errors.push(`shader error: program "${context.getProgramInfoLog(program)}" vertex "${context.getShaderInfoLog(vs)}" fragment "${context.getShaderInfoLog(fs)}"`);
  };
  gl.getError(); // start clean
  return () => {
    r.debug.onShaderError = null;
    for (let e = gl.getError(), n = 0; e !== gl.NO_ERROR && n < 8; e = gl.getError(), n++) errors.push(`gl.getError() = 0x${e.toString(16)}`);
    for (const p of r.info.programs ?? []) {
      const d = (p as unknown as { diagnostics?: { runnable: boolean; programLog: string } }).diagnostics;
      if (d && !d.runnable) errors.push(`program ${p.name} not runnable: ${d.programLog}`);
    }
    return errors;
  };
}

/** Renders `root` with each mesh's material replaced by make(source) (one per distinct source), then puts the sources back. */
function renderWith(r: WebGLRenderer, root: Object3D, scene: Scene, camera: PerspectiveCamera, make: ((source: Material) => Material) | null): { pixels: EncodedPixels; drawnWith: string[] } {
  if (!make) return { pixels: renderPixels(r, scene, camera), drawnWith: [...new Set(meshesOf(root).flatMap(materialsOf).map((m) => m.type))] };
  const meshes = meshesOf(root);
  const saved = meshes.map((mesh) => mesh.material);
  const made = new Map<Material, Material>();
  const swap = (m: Material) => {
    if (!made.has(m)) made.set(m, make(m));
    return made.get(m)!;
  };
  for (const mesh of meshes) mesh.material = Array.isArray(mesh.material) ? mesh.material.map(swap) : swap(mesh.material);
  const pixels = renderPixels(r, scene, camera);
  const drawnWith = [...new Set([...made.values()].map((m) => m.type))];
  meshes.forEach((mesh, i) => (mesh.material = saved[i]));
  for (const m of made.values()) m.dispose();
  return { pixels, drawnWith };
}

/** The pictures' size: 256×256, no MSAA (the harness renderer has antialias off). */
const SIZE = 256;

/**
 * Test 2. One model drawn twice from the same view: every material replaced by
 * `new MeshPhongMaterial(phongParametersOf(source))` (three), then by
 * `toPhongModel(source, { brdf: 'three' })` (ours). Plus the sources and the parameters used.
 */
export async function convertModelsPixelPair(args: { model: string }) {
  const root = await modelRoot(args.model);
  const r = renderer(SIZE, SIZE);
  const { scene, camera } = framedScene(root);
  const done = watchErrors(r);
  const three = renderWith(r, root, scene, camera, (source) => new MeshPhongMaterial(phongParametersOf(source)));
  const ours = renderWith(r, root, scene, camera, (source) => toPhongModel(source, { brdf: 'three' }));
  const errors = done();
  const sources = [...new Set(meshesOf(root).flatMap(materialsOf))];
  const parameters = sources.map((s) => {
    const p = phongParametersOf(s) as Record<string, { toArray?: () => number[] } | unknown>;
    const color = (c: unknown) => (c as Color | undefined)?.toArray?.();
    return { color: color(p.color), specular: color(p.specular), shininess: p.shininess, emissive: color(p.emissive) };
  });
  return { three: three.pixels, ours: ours.pixels, drawnWith: { three: three.drawnWith, ours: ours.drawnWith }, errors, background: BACKGROUND_RGB, sources: sources.map(describeSource), parameters };
}

/**
 * Test 3. One model as loaded (three's MeshStandardMaterial), then converted in place by
 * convertToPhongModel: both pictures, the converted materials' types, and any WebGL error.
 */
export async function convertModelsRender(args: { model: string }) {
  const root = await modelRoot(args.model);
  const r = renderer(SIZE, SIZE);
  const { scene, camera } = framedScene(root);
  const done = watchErrors(r);
  const original = renderWith(r, root, scene, camera, null);
  const count = convertToPhongModel(root, { brdf: 'three' });
  const converted = renderWith(r, root, scene, camera, null);
  const errors = done();
  const materials = [...new Set(meshesOf(root).flatMap(materialsOf))];
  const types = materials.map((m) => m.type);
  const programs = r.info.programs?.length ?? 0;
  for (const m of materials) m.dispose(); // the conversions, made here; the sources stay the loader's
  return { original: original.pixels, converted: converted.pixels, drawnWith: { original: original.drawnWith, converted: converted.drawnWith }, count, types, errors, programs, background: BACKGROUND_RGB };
}

// ---- under an environment

/** The sky's colour (sRGB 0..255) in direction d: dark ground, blue above, a bright warm glow low in one direction. */
function skyColour(x: number, y: number, z: number): [number, number, number] {
  const length = Math.hypot(x, y, z);
  const elevation = Math.asin(y / length);
  if (elevation <= 0) return [40, 34, 28];
  const up = 1 - elevation / (Math.PI / 2);
  const glow = elevation < 0.5 ? Math.max(0, x / length) ** 8 * 255 : 0;
  return [Math.min(255, 90 + 120 * up + glow), Math.min(255, 140 + 80 * up + glow), Math.min(255, 235 + glow * 0.8)];
}

/**
 * A cube-map sky made here (no file), 32² texels a face, sRGB: a cube texture because
 * that is what both three's MeshPhongMaterial and ours reflect as they are (an equirect
 * envMap three's renderer turns into a cube for its own materials only).
 */
function skyTexture(): CubeTexture {
  return cubeSky(32, skyColour);
}

/**
 * Test 4. One model under the same lights plus scene.environment (skyTexture, intensity 0.8):
 * as loaded; converted in place by convertToPhongModel(scene) (the Scene root hands its
 * environment to the converter); and the pair three MeshPhongMaterial(phongParametersOf(m,
 * environment)) against toPhongModel(m, { environment }). Plus each conversion's envMap and
 * reflectivity.
 */
export async function convertModelsEnvironment(args: { model: string }) {
  const root = await modelRoot(args.model);
  const r = renderer(SIZE, SIZE);
  const { scene, camera } = framedScene(root);
  const sky = skyTexture();
  scene.environment = sky;
  scene.environmentIntensity = 0.8;
  const environment = { texture: sky, intensity: scene.environmentIntensity, rotation: scene.environmentRotation };
  const done = watchErrors(r);
  const three = renderWith(r, root, scene, camera, (source) => new MeshPhongMaterial(phongParametersOf(source, environment)));
  const ours = renderWith(r, root, scene, camera, (source) => toPhongModel(source, { brdf: 'three', environment }));
  const original = renderWith(r, root, scene, camera, null);
  const count = convertToPhongModel(scene, { brdf: 'three' });
  const converted = renderWith(r, root, scene, camera, null);
  const errors = done();
  const materials = [...new Set(meshesOf(root).flatMap(materialsOf))] as PhongModelMaterial[];
  const reflections = materials.map((m) => ({ envMap: m.envMap === sky, reflectivity: (m as unknown as { reflectivity: number }).reflectivity }));
  for (const m of materials) m.dispose();
  sky.dispose();
  return { three: three.pixels, ours: ours.pixels, original: original.pixels, converted: converted.pixels, count, reflections, errors, background: BACKGROUND_RGB };
}
