// One lighting scene (test/shared/lightingScene) drawn by WebGLRenderer with PhongModelMaterial,
// and by WebGPURenderer with PhongModelNodeMaterial or three's MeshPhongNodeMaterial.
import { Fog, type Material, type Scene } from 'three';
import { MeshPhongNodeMaterial } from 'three/webgpu';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { PhongModelNodeMaterial } from '../../../../src/webgpu/PhongModelNodeMaterial';
import { buildLightingScene, makeTexture, type LightingSceneSpec } from '../../../shared/lightingScene';
import { renderer, renderPixels } from '../../../../tools/page/gl';
import { gpuRenderer, type Backend } from '../gpu';
import { renderCanvas } from '../readCanvas';

const options = (spec: LightingSceneSpec) => ({ ...spec.material, map: spec.texture ? makeTexture() : null, vertexColors: spec.vertexColors ?? false });

/** A spec may carry three's linear fog: [colour, near, far]. */
type FoggedSpec = LightingSceneSpec & { fog?: [number, number, number] };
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
  const material = args.which === 'three' ? new MeshPhongNodeMaterial(spec.material as object) : new PhongModelNodeMaterial(options(spec));
  const { scene, camera, mesh } = buildLightingScene(spec, material);
  addFog(scene, spec);
  const pixels = renderCanvas(r, scene, camera);
  dispose(material, mesh);
  return pixels;
}
