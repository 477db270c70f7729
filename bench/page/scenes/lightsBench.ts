import { Color, Mesh, MeshPhongMaterial, PerspectiveCamera, PlaneGeometry, PointLight, Scene, type Material } from 'three';
import { PhongModelMaterial } from '../../../src/materials/PhongModelMaterial';
import { binLights, type ClusterLists } from '../../../src/materials/lighting/clusterBins';
import { CLUSTER_GRID } from '../../../src/materials/lighting/clusterData';
import { renderer } from '../../../tools/page/gl';

export interface LightsBenchArgs {
  material: 'clustered' | 'off' | 'MeshPhongMaterial';
  lights: number;
  /** Each light's range (distance); the lights spread over the same floor whatever their count. */
  range: number;
  frames: number;
  size: number;
}

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

// The same floor, seen from above at an angle, under `lights` lights on a jittered grid.
export function floorScene(lights: number, range: number, material: Material) {
  const scene = new Scene();
  scene.background = new Color(0);
  const floor = new Mesh(new PlaneGeometry(16, 16, 8, 8), material);
  floor.rotation.x = -Math.PI / 2;
  scene.add(floor);
  const side = Math.ceil(Math.sqrt(lights));
  for (let i = 0; i < lights; i++) {
    const l = new PointLight(new Color().setHSL((i * 0.618) % 1, 0.8, 0.55), 4, range, 2);
    l.position.set(((i % side) + 0.5) / side * 16 - 8, 0.4, (Math.floor(i / side) + 0.5) / side * 16 - 8);
    scene.add(l);
  }
  const camera = new PerspectiveCamera(50, 1, 0.1, 60);
  camera.position.set(0, 12, 10);
  camera.lookAt(0, 0, 0);
  return { scene, camera, dispose: () => floor.geometry.dispose() };
}

/** ms per frame (render + 1-pixel readPixels) of the floor under many lights, once our program for them is compiled. */
export async function lightsFrameTimes(a: LightsBenchArgs): Promise<{ times: number[]; program: string }> {
  const r = renderer(a.size, a.size);
  const gl = r.getContext();
  const material = a.material === 'MeshPhongMaterial' ? new MeshPhongMaterial({ color: 0xffffff, specular: 0x222222 }) : new PhongModelMaterial({ brdf: 'three', color: 0xffffff, specular: 0x222222, lightCulling: a.material });
  const { scene, camera, dispose } = floorScene(a.lights, a.range, material);
  const pixel = new Uint8Array(4);
  const frame = () => {
    r.render(scene, camera);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  };
  frame();
  const ours = material as PhongModelMaterial;
  for (let waited = 0; a.material !== 'MeshPhongMaterial' && ours.lightProgram.startsWith('general') && waited < 120_000; waited += 20) {
    await sleep(20);
    frame();
  }
  frame();
  const times: number[] = [];
  for (let i = 0; i < a.frames; i++) {
    const t0 = performance.now();
    frame();
    times.push(performance.now() - t0);
  }
  const program = a.material === 'MeshPhongMaterial' ? 'three' : ours.lightProgram;
  material.dispose();
  dispose();
  return { times, program };
}

/** ms of JavaScript to bin `lights` lights of the floor into clusters (binLights), per call, `calls` calls. */
export function clusterBinningTimes(args: { lights: number; range: number; calls: number }): number[] {
  const { scene, camera, dispose } = floorScene(args.lights, args.range, new MeshPhongMaterial());
  camera.updateMatrixWorld();
  const spheres = new Float32Array(args.lights * 4);
  let i = 0;
  scene.traverse((o) => {
    if (!(o as PointLight).isPointLight) return;
    const p = o.position.clone().applyMatrix4(camera.matrixWorldInverse);
    spheres.set([p.x, p.y, p.z, args.range], i++ * 4);
  });
  const view = { projection: camera.projectionMatrix.elements, near: camera.near, far: camera.far, orthographic: false };
  let out: ClusterLists | undefined;
  const times: number[] = [];
  for (let c = 0; c < args.calls; c++) {
    const t0 = performance.now();
    out = binLights(spheres, args.lights, CLUSTER_GRID, view, out);
    times.push(performance.now() - t0);
  }
  dispose();
  return times;
}
