// The light sequence the PackedLighting test and the WebGPU bench both run, and how node-material
// builds are counted over it: shared so both measure the same changes. Page side only.
import { Color, DirectionalLight, Mesh, PointLight, SpotLight, SphereGeometry, type Light, type Scene } from 'three';
import { MeshBasicNodeMaterial, MeshPhongNodeMaterial, MeshStandardNodeMaterial, NodeMaterial } from 'three/webgpu';
import { PhongModelNodeMaterial } from '../../src/webgpu/PhongModelNodeMaterial';
import { buildLightingScene, type LightingSceneSpec } from './lightingScene';

// Every node material build, by material type: NodeMaterial.build runs once per render object built.
const builds = new Map<string, number>();
let counting = false;

/** Starts counting NodeMaterial builds on this page (once; later calls do nothing). */
export function countBuilds(): void {
  if (counting) return;
  counting = true;
  const build = NodeMaterial.prototype.build;
  NodeMaterial.prototype.build = function (this: NodeMaterial, builder) {
    builds.set(this.type, (builds.get(this.type) ?? 0) + 1);
    return build.call(this, builder);
  };
}

/** Node-material builds on this page since countBuilds(). */
export const totalBuilds = (): number => [...builds.values()].reduce((a, b) => a + b, 0);

/**
 * The light changes, in order: each a name and what it does to the scene's lights. `lights` are
 * the scene's own; the first directional one is hidden and shown again.
 */
export function lightSequenceSteps(scene: Scene, lights: Light[]): [string, () => void][] {
  const point = new PointLight(0xff2200, 4, 10, 2);
  point.position.set(-1.5, 1.5, 2);
  const spot = new SpotLight(0x2266ff, 12, 0, 0.4, 0.3, 1.5);
  spot.position.set(1.5, 1.5, 2.5);
  const sun = new DirectionalLight(0xffeecc, 0.7);
  sun.position.set(-3, 2, 4);
  const first = lights.find((l) => (l as DirectionalLight).isDirectionalLight);
  if (!first) throw new Error('lightSequenceSteps: the scene needs a directional light (the sequence hides and shows it)');
  return [
    ['add a point light', () => scene.add(point)],
    ['add a spot light', () => scene.add(spot, spot.target)],
    ['hide the directional light', () => void (first.visible = false)],
    ['show it again', () => void (first.visible = true)],
    ['recolour the point light', () => void point.color.set(0x22ff44)],
    ['dim the spot light', () => void (spot.intensity = 3)],
    ['remove the point light', () => void scene.remove(point)],
    ['add a second directional light', () => scene.add(sun)],
    ['remove every light', () => scene.remove(...scene.children.filter((o) => (o as Light).isLight))],
  ];
}

/**
 * The sequence's scene: the spec's lights and a PhongModelNodeMaterial sphere with three smaller
 * ones beside it (MeshPhongNodeMaterial, MeshStandardNodeMaterial, MeshBasicNodeMaterial), so the
 * builds counted are ours, three's lit and three's unlit material's.
 */
export function lightSequenceScene(spec: LightingSceneSpec) {
  const ours = new PhongModelNodeMaterial({ ...spec.material, diffuse: 0xc8743a });
  const { scene, camera, lights, mesh } = buildLightingScene(spec, ours);
  const geometry = new SphereGeometry(0.45, 48, 32);
  const phong = new Mesh(geometry, new MeshPhongNodeMaterial({ color: 0x88aacc, specular: 0x444444, shininess: 30 }));
  phong.position.set(-0.9, -0.9, 0.5);
  const unlit = new Mesh(geometry, new MeshBasicNodeMaterial({ color: new Color(0x996633) }));
  unlit.position.set(0.9, -0.9, 0.5);
  const standard = new Mesh(geometry, new MeshStandardNodeMaterial({ color: 0xaaccaa, roughness: 0.4, metalness: 0.2 }));
  standard.position.set(0.9, 0.9, 0.5);
  scene.add(phong, unlit, standard);
  const dispose = () => {
    mesh.geometry.dispose();
    geometry.dispose();
  };
  return { scene, camera, lights, dispose };
}
