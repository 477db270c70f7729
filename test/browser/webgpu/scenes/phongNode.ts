// One lighting scene (tools/page/lightingScene) drawn by WebGLRenderer with PhongModelMaterial,
// and by WebGPURenderer with PhongModelNodeMaterial or three's MeshPhongNodeMaterial; and the
// lit pattern and texture (PatternMaterial / TextureMaterial and their node classes) in it.
import { Fog, LinearMipmapLinearFilter, type Material, type Scene } from 'three';
import { MeshPhongNodeMaterial } from 'three/webgpu';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { PhongModelNodeMaterial } from '../../../../src/webgpu/PhongModelNodeMaterial';
import { PatternMaterial } from '../../../../src/materials/PatternMaterial';
import { TextureMaterial } from '../../../../src/materials/TextureMaterial';
import { PatternNodeMaterial } from '../../../../src/webgpu/PatternNodeMaterial';
import { TextureNodeMaterial } from '../../../../src/webgpu/TextureNodeMaterial';
import { buildLightingScene, makeTexture, type LightingSceneSpec } from '../../../../tools/page/lightingScene';
import { renderer, renderPixels } from '../../../../tools/page/gl';
import { gpuRenderer, type Backend } from '../gpu';
import { renderCanvas } from '../readCanvas';

/**
 * A spec may carry three's linear fog: [colour, near, far], and a displacement map (the scene's
 * texture, its red channel) with [displacementScale, displacementBias].
 */
type FoggedSpec = LightingSceneSpec & { fog?: [number, number, number]; displace?: [number, number] };

const options = (spec: FoggedSpec) => ({
  ...spec.material,
  map: spec.texture ? makeTexture() : null,
  vertexColors: spec.vertexColors ?? false,
  ...(spec.displace ? { displacementMap: makeTexture(), displacementScale: spec.displace[0], displacementBias: spec.displace[1] } : {}),
});
function addFog(scene: Scene, spec: FoggedSpec): void {
  if (spec.fog) scene.fog = new Fog(...spec.fog);
}

function dispose(material: Material, mesh: { geometry: { dispose(): void } }) {
  mesh.geometry.dispose();
  material.dispose();
}

/** WebGLRenderer, PhongModelMaterial. */
export function renderWebGLPhong(spec: FoggedSpec) {
  const material = new PhongModelMaterial(options(spec));
  const { scene, camera, mesh } = buildLightingScene(spec, material);
  addFog(scene, spec);
  const pixels = renderPixels(renderer(spec.size, spec.size), scene, camera);
  dispose(material, mesh);
  return pixels;
}

/** WebGPURenderer on a backend, PhongModelNodeMaterial ('ours') or MeshPhongNodeMaterial ('three', with three's parameters of the spec). */
export async function renderNodePhong(args: { backend: Backend; spec: FoggedSpec; which?: 'ours' | 'three' }) {
  const { spec } = args;
  const r = await gpuRenderer(args.backend, spec.size, spec.size);
  const material = args.which === 'three' ? new MeshPhongNodeMaterial({ ...(spec.material as object), ...(spec.displace ? { displacementMap: makeTexture(), displacementScale: spec.displace[0], displacementBias: spec.displace[1] } : {}) }) : new PhongModelNodeMaterial(options(spec));
  const { scene, camera, mesh } = buildLightingScene(spec, material);
  addFog(scene, spec);
  const pixels = renderCanvas(r, scene, camera);
  dispose(material, mesh);
  return pixels;
}

/** A lit surface: the pattern, or the scene's texture as TextureMaterial's map. */
type LitSurfaceArgs = { surface: 'pattern' | 'texture'; spec: LightingSceneSpec; lit?: boolean };

function litOptions(args: LitSurfaceArgs) {
  const material = { ...args.spec.material, lit: args.lit ?? true };
  return args.surface === 'texture' ? { ...material, map: mipmappedTexture() } : material;
}

/** The scene's texture with mip-maps, read trilinearly: the level controls have levels to pick. */
function mipmappedTexture() {
  const map = makeTexture();
  map.generateMipmaps = true;
  map.minFilter = LinearMipmapLinearFilter;
  return map;
}

/** WebGLRenderer, PatternMaterial or TextureMaterial with `lit: true` (unless `lit` says otherwise). */
export function renderWebGLLitSurface(args: LitSurfaceArgs) {
  const material = args.surface === 'texture' ? new TextureMaterial(litOptions(args) as never) : new PatternMaterial(litOptions(args) as never);
  const { scene, camera, mesh } = buildLightingScene(args.spec, material);
  const pixels = renderPixels(renderer(args.spec.size, args.spec.size), scene, camera);
  dispose(material, mesh);
  return pixels;
}

/** WebGPURenderer on a backend, PatternNodeMaterial or TextureNodeMaterial with `lit: true` (unless `lit` says otherwise). */
export async function renderNodeLitSurface(args: LitSurfaceArgs & { backend: Backend; switchLit?: boolean }) {
  const r = await gpuRenderer(args.backend, args.spec.size, args.spec.size);
  const options = litOptions(args);
  const material = args.surface === 'texture' ? new TextureNodeMaterial(options as never) : new PatternNodeMaterial(options as never);
  const { scene, camera, mesh } = buildLightingScene(args.spec, material);
  if (args.switchLit) {
    // drawn once with the other `lit`, then switched on the live material: the shader must follow
    material.lit = !options.lit as never;
    renderCanvas(r, scene, camera);
    material.lit = options.lit as never;
  }
  const pixels = renderCanvas(r, scene, camera);
  dispose(material, mesh);
  return pixels;
}
