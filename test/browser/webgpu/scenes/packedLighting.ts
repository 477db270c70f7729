// PackedLighting against three's own lighting on WebGPURenderer: how many node-material builds a
// sequence of light changes costs (ours, three's lit, three's unlit material in one scene), and
// the pixels of each step.
import { DirectionalLight, Mesh, PointLight, SpotLight, SphereGeometry } from 'three';
import { Lighting } from 'three/webgpu';
import { PackedLighting } from '../../../../src/webgpu/PackedLighting';
import { PhongModelNodeMaterial } from '../../../../src/webgpu/PhongModelNodeMaterial';
import type { LightingSceneSpec } from '../../../../tools/page/lightingScene';
import type { EncodedPixels } from '../../../../tools/page/gl';
import { freshLitRenderer, type Backend } from '../gpu';
import { countBuilds, lightSequenceScene, lightSequenceSteps, totalBuilds } from '../../../../tools/page/webgpuLightSequence';
import { renderCanvas } from '../readCanvas';

const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

const freshRenderer = (backend: Backend, size: number, lighting: 'packed' | 'three') => freshLitRenderer(backend, size, lighting === 'packed' ? new PackedLighting() : new Lighting());

/**
 * Runs the light sequence on a scene of four spheres (PhongModelNodeMaterial, MeshPhongNodeMaterial,
 * MeshStandardNodeMaterial, MeshBasicNodeMaterial); returns the builds after the first frame and those each step added,
 * and each step's picture.
 */
export async function lightSequence(args: { backend: Backend; lighting: 'packed' | 'three'; spec: LightingSceneSpec }) {
  countBuilds();
  const r = await freshRenderer(args.backend, args.spec.size, args.lighting);
  const { scene, camera, lights, dispose } = lightSequenceScene(args.spec);
  const before = totalBuilds();
  const pictures: EncodedPixels[] = [];
  const frame = async () => {
    await nextFrame(); // three's own light nodes refresh on the renderer's animation frame
    pictures.push(renderCanvas(r, scene, camera));
  };
  await frame();
  const first = totalBuilds() - before;
  const perStep: Record<string, number> = {};
  for (const [name, change] of lightSequenceSteps(scene, lights)) {
    const start = totalBuilds();
    change();
    await frame();
    perStep[name] = totalBuilds() - start;
  }
  dispose();
  r.dispose();
  r.domElement.remove();
  return { first, perStep, pictures, webgpu: (r.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend === true };
}

/**
 * A shadow-casting directional light (three's path) beside packed lights (a point and a spot
 * light, a hemisphere light): a sphere over a plane, both PhongModelNodeMaterial. With `shadow`
 * false the sun casts none (and is packed like the others under PackedLighting).
 */
export async function shadowedPicture(args: { backend: Backend; lighting: 'packed' | 'three'; shadow: boolean }) {
  const size = 160;
  const r = await freshRenderer(args.backend, size, args.lighting);
  r.shadowMap.enabled = true;
  const { Scene, PlaneGeometry, PerspectiveCamera, HemisphereLight } = await import('three');
  const scene = new Scene();
  const material = new PhongModelNodeMaterial({ diffuse: 0xd0c0a0, specular: 0x333333, shininess: 20 });
  const ball = new Mesh(new SphereGeometry(0.6, 48, 32), material);
  ball.position.set(0, 0.7, 0);
  ball.castShadow = true;
  const ground = new Mesh(new PlaneGeometry(6, 6), material);
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = true;
  const sun = new DirectionalLight(0xffffff, 1.2);
  sun.position.set(1, 4, 1);
  sun.castShadow = args.shadow;
  const point = new PointLight(0xff6633, 3, 8, 2);
  point.position.set(-2, 1.5, 1.5);
  const spot = new SpotLight(0x3366ff, 8, 0, 0.5, 0.3, 1.5);
  spot.position.set(2, 2.5, 2);
  scene.add(ball, ground, sun, sun.target, point, spot, spot.target, new HemisphereLight(0x8899bb, 0x221100, 0.4));
  const camera = new PerspectiveCamera(45, 1, 0.1, 50);
  camera.position.set(0, 3, 4.5);
  camera.lookAt(0, 0.3, 0);
  scene.updateMatrixWorld(true);
  await nextFrame();
  renderCanvas(r, scene, camera); // the first frame renders the shadow map
  await nextFrame();
  const picture = renderCanvas(r, scene, camera);
  r.dispose();
  r.domElement.remove();
  return picture;
}
