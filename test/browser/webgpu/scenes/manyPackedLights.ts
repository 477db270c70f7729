// Many short-range lights over a floor and a ball (issue 19 §3 with issue 16's clustered culling):
// drawn by WebGLRenderer with PhongModelMaterial, and by WebGPURenderer under PackedLighting with
// PhongModelNodeMaterial, culled or not; and a light-count sequence that counts node-material builds.
import { Color, PointLight, Scene, SpotLight, type Light, type Material } from 'three';
import { WebGPURenderer } from 'three/webgpu';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { PhongModelNodeMaterial } from '../../../../src/webgpu/PhongModelNodeMaterial';
import { PackedLighting } from '../../../../src/webgpu/PackedLighting';
import type { PackedLightsNode } from '../../../../src/webgpu/PackedLightsNode';
import type { LightCulling } from '../../../../src/webgpu/PackedClusters';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';
import { countBuilds, totalBuilds } from '../../../../tools/page/webgpuLightSequence';
import { mulberry32 } from '../../../shared/random';
import { freshLitRenderer, type Backend } from '../gpu';
import { renderCanvas } from '../readCanvas';
import { floorAndBall } from '../../../../tools/page/floorAndBall';

export interface ManyArgs {
  lights: number;
  /** every third light a spot light */
  mixed?: boolean;
  range?: number;
  size?: number;
  seed?: number;
  material?: Record<string, unknown>;
}

/** `count` lights of range `range`, seeded: short-range, coloured, dimmer the more there are. */
function makeLights(a: ManyArgs): Light[] {
  const rnd = mulberry32(a.seed ?? 11);
  const range = a.range ?? 1.5;
  return Array.from({ length: a.lights }, (_, i) => {
    const color = new Color().setHSL(rnd(), 0.8, 0.55);
    const intensity = 3 * (0.5 + rnd()) * Math.min(1, 150 / a.lights);
    const spot = a.mixed === true && i % 3 === 0;
    const l = spot ? new SpotLight(color, intensity * 2, range, 0.5 + rnd() * 0.4, rnd(), 2) : new PointLight(color, intensity, range, 2);
    l.position.set((rnd() - 0.5) * 12, 0.3 + rnd() * 1.2, (rnd() - 0.5) * 12);
    if (spot) {
      (l as SpotLight).target.position.set(l.position.x + (rnd() - 0.5) * 2, 0, l.position.z + (rnd() - 0.5) * 2);
      (l as SpotLight).target.updateMatrixWorld();
    }
    return l;
  });
}

function stage(material: Material, lights: Light[]) {
  const { scene, camera, geometries } = floorAndBall(material, lights);
  const dispose = () => [...geometries, material].forEach((d) => d.dispose());
  return { scene, camera, dispose };
}

const MATERIAL = { diffuse: 0xd8d0c0, specular: 0x666666, shininess: 30 };

/** WebGLRenderer, PhongModelMaterial (its own culling, lightCulling 'auto'). */
export function renderManyWebGL(a: ManyArgs): EncodedPixels {
  const { scene, camera, dispose } = stage(new PhongModelMaterial({ ...MATERIAL, ...a.material }), makeLights(a));
  const size = a.size ?? 192;
  const pixels = renderPixels(renderer(size, size), scene, camera);
  dispose();
  return pixels;
}

const packedRenderer = (backend: Backend, size: number, culling: LightCulling) => freshLitRenderer(backend, size, new PackedLighting({ lightCulling: culling }));

const modeOf = (r: WebGPURenderer, scene: Scene) => (r.lighting.getNode(scene) as unknown as PackedLightsNode).cullingMode;

/**
 * WebGPURenderer under PackedLighting, PhongModelNodeMaterial; then, for each count of `sequence`,
 * the scene's lights replaced by that many (of the same seed) and drawn again. Returns each
 * picture, how PackedClusters drew it, and the builds each step added.
 */
export async function renderManyPacked(a: ManyArgs & { backend: Backend; culling: LightCulling; sequence?: number[] }) {
  countBuilds();
  const size = a.size ?? 192;
  const r = await packedRenderer(a.backend, size, a.culling);
  let lights = makeLights(a);
  const { scene, camera, dispose } = stage(new PhongModelNodeMaterial({ ...MATERIAL, ...a.material }), lights);
  const start = totalBuilds();
  const steps = [{ lights: a.lights, picture: renderCanvas(r, scene, camera), mode: modeOf(r, scene), builds: totalBuilds() - start }];
  for (const count of a.sequence ?? []) {
    scene.remove(...lights);
    lights = makeLights({ ...a, lights: count });
    scene.add(...lights);
    const before = totalBuilds();
    const picture = renderCanvas(r, scene, camera);
    steps.push({ lights: count, picture, mode: modeOf(r, scene), builds: totalBuilds() - before });
  }
  dispose();
  r.dispose();
  r.domElement.remove();
  return { steps, webgpu: (r.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend === true };
}
