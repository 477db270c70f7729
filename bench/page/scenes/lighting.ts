import { Color, Mesh, MeshPhongMaterial, PerspectiveCamera, PointLight, Scene, SphereGeometry, type Material } from 'three';
import { PhongModelMaterial } from '../../../src/materials/PhongModelMaterial';
import { renderer } from '../../../tools/page/gl';
import { LIGHTING_VARIANTS } from '../../lib/lightingVariants';

export interface LightingBenchArgs {
  material: keyof typeof LIGHTING_VARIANTS;
  lights: number;
  frames: number;
  size: number;
}

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

/**
 * ms per frame for a sphere filling most of the viewport under `lights` point lights.
 * Each frame ends with a 1-pixel readPixels, so the time includes the GPU's work. Ours is
 * timed once its program for the scene (lightLoop 'auto') has compiled in the background.
 */
export async function lightingFrameTimes(a: LightingBenchArgs): Promise<{ times: number[]; program: string }> {
  const r = renderer(a.size, a.size);
  const gl = r.getContext();
  const scene = new Scene();
  scene.background = new Color(0x000000);
  for (let i = 0; i < a.lights; i++) {
    const l = new PointLight(new Color().setHSL(i / a.lights, 0.7, 0.6), 2, 0, 1);
    const t = (i / a.lights) * Math.PI * 2;
    l.position.set(Math.cos(t) * 3, Math.sin(t * 3) * 1.5, Math.sin(t) * 3 + 1);
    scene.add(l);
  }
  const options = LIGHTING_VARIANTS[a.material];
  const material: Material = options === null ? new MeshPhongMaterial({ color: 0xc8743a, specular: 0xffffff, shininess: 40 }) : new PhongModelMaterial({ diffuse: 0xc8743a, specular: 0xffffff, shininess: 40, ...options });
  const geometry = new SphereGeometry(1, 64, 32);
  scene.add(new Mesh(geometry, material));
  const camera = new PerspectiveCamera(45, 1, 0.1, 20);
  camera.position.set(0, 0, 2.7); // the sphere spans about 85% of the height
  const pixel = new Uint8Array(4);
  const frame = () => {
    r.render(scene, camera);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  };
  const ours = material as PhongModelMaterial;
  const specialises = options !== null && !('lightLoop' in options);
  frame();
  for (let waited = 0; specialises && ours.lightProgram.startsWith('general') && waited < 60_000; waited += 20) {
    await sleep(20);
    frame();
  }
  for (let i = 0; i < 2; i++) frame(); // warm up
  const times: number[] = [];
  for (let i = 0; i < a.frames; i++) {
    const t0 = performance.now();
    frame();
    times.push(performance.now() - t0);
  }
  const program = options === null ? 'three' : ours.lightProgram;
  geometry.dispose();
  material.dispose();
  return { times, program };
}
