import { Color, DirectionalLight, Mesh, MeshPhongMaterial, PerspectiveCamera, PointLight, Scene, SphereGeometry, SpotLight, type Light } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { readCanvas, renderer, type EncodedPixels } from '../../../../tools/page/gl';

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

interface Step {
  name: string;
  /** The first frame after the change: its time, and the median of the frames right after it. */
  firstMs: number;
  nextMs: number;
  /** Programs created inside the first frame's render() (a compile the frame waited for). */
  compiled: number;
  /** The program it drew with, and ours against MeshPhongMaterial for the same lights. */
  drawnWith: string;
  ours: EncodedPixels;
  three: EncodedPixels;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

function makeScene(material: PhongModelMaterial | MeshPhongMaterial, lights: Light[]) {
  const scene = new Scene();
  scene.background = new Color(0);
  scene.add(new Mesh(new SphereGeometry(1, 64, 32), material), ...lights);
  return scene;
}

const placed = <L extends Light>(light: L, x: number, y: number, z: number): L => {
  light.position.set(x, y, z);
  return light;
};
const points = (s: Scene) => s.children.filter((c): c is PointLight => (c as PointLight).isPointLight);

// The changes, applied to a scene's lights (the same ones for ours and three's).
const CHANGES: { name: string; apply: (scene: Scene) => void }[] = [
  { name: 'a spot light added (a new kind)', apply: (s) => s.add(placed(new SpotLight(0xff4040, 30, 0, 0.5, 0.3), 0, 0, 4)) },
  { name: 'a point light hidden', apply: (s) => (points(s)[0].visible = false) },
  { name: 'a light recoloured', apply: (s) => points(s)[1].color.set(0x40ff40) },
  { name: 'a directional light added', apply: (s) => s.add(placed(new DirectionalLight(0x4080ff, 1.5), 2, 1, 1)) },
];

function baseLights(): Light[] {
  return [0, 1, 2, 3].map((i) => {
    const l = new PointLight(new Color().setHSL(i / 4, 0.7, 0.6), 6, 0, 2);
    l.position.set(Math.cos(i * 1.6) * 3, Math.sin(i * 2.1) * 2, 3);
    return l;
  });
}

/**
 * A sphere under 4 point lights, drawn with ours until its program for them draws, then each
 * change: the first frame after it (what it drew and how long it took) against the frames right
 * after, and three's picture of the same lights.
 */
export async function lightChangeFrames(args: { size?: number }): Promise<Step[]> {
  const size = args.size ?? 256;
  const r = renderer(size, size);
  const gl = r.getContext();
  const camera = new PerspectiveCamera(40, 1, 0.1, 20);
  camera.position.set(0, 0, 4);
  const material = new PhongModelMaterial({ brdf: 'three', color: 0xffffff, specular: 0x666666, shininess: 50 });
  const three = new MeshPhongMaterial({ color: 0xffffff, specular: 0x666666, shininess: 50 });
  const ours = makeScene(material, baseLights());
  const theirs = makeScene(three, baseLights());
  const timed = () => {
    const before = r.info.programs?.length ?? 0;
    const t0 = performance.now();
    r.render(ours, camera);
    gl.finish();
    return { ms: performance.now() - t0, compiled: (r.info.programs?.length ?? 0) - before };
  };
  const settle = async () => {
    timed();
    for (let i = 0; i < 3000 && material.lightProgram.startsWith('general'); i++) {
      await sleep(20);
      timed();
    }
  };
  await settle();
  const steps: Step[] = [];
  for (const change of CHANGES) {
    change.apply(ours);
    change.apply(theirs);
    const first = timed();
    const drawnWith = material.lightProgram;
    const picture = readCanvas(r);
    const next: number[] = [];
    for (let i = 0; i < 4; i++) next.push(timed().ms); // still before the new program's settle time: the same program
    r.render(theirs, camera);
    steps.push({ name: change.name, firstMs: first.ms, nextMs: median(next), compiled: first.compiled, drawnWith, ours: picture, three: readCanvas(r) });
    await settle();
  }
  material.dispose();
  three.dispose();
  return steps;
}
