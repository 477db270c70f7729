// The TSL example of docs/webgpu.md ("Your own node material with them"), as it is written there but
// for where the values come from, drawn on a lighting scene.
import { Color, Vector3 } from 'three';
import { MeshBasicNodeMaterial } from 'three/webgpu';
import { cameraPosition, normalWorld, positionWorld, uniform, vec4 } from 'three/tsl';
import { slBlinnSpecular, slLambert } from '../../../../src/tsl';
import { buildLightingScene, type LightingSceneSpec } from '../../../../tools/page/lightingScene';
import { gpuRenderer, type Backend } from '../gpu';
import { renderCanvas } from '../readCanvas';

export function docsMaterial(u: { towardsLight: Vector3; color: Color; diffuse: Color; shininess: number }): MeshBasicNodeMaterial {
  const l = uniform(u.towardsLight); // towards the light, world space
  const lightColor = uniform(u.color);
  const diffuse = uniform(u.diffuse);
  const n = normalWorld;
  const e = cameraPosition.sub(positionWorld).normalize();
  const material = new MeshBasicNodeMaterial();
  material.colorNode = vec4(diffuse.mul(slLambert(n, l)).add(slBlinnSpecular(n, l, e, u.shininess)).mul(lightColor), 1);
  return material;
}

/** The spec's one directional light and its material's diffuse colour and shininess, through docsMaterial. */
export async function renderDocsTslExample(args: { backend: Backend; spec: LightingSceneSpec }) {
  const { spec } = args;
  const sun = spec.lights.find((s) => s.kind === 'directional');
  if (!sun || spec.lights.length !== 1) throw new Error('renderDocsTslExample: one directional light only');
  const m = spec.material as { diffuse: number; shininess: number };
  const towardsLight = new Vector3(...sun.position!).sub(new Vector3(...(sun.target ?? [0, 0, 0]))).normalize();
  const material = docsMaterial({ towardsLight, color: new Color(sun.color ?? 0xffffff).multiplyScalar(sun.intensity ?? 1), diffuse: new Color(m.diffuse), shininess: m.shininess });
  const r = await gpuRenderer(args.backend, spec.size, spec.size);
  const { scene, camera, mesh } = buildLightingScene(spec, material);
  const pixels = renderCanvas(r, scene, camera);
  mesh.geometry.dispose();
  material.dispose();
  return pixels;
}
