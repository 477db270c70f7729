import { DirectionalLight, Mesh, PerspectiveCamera, PointLight, RectAreaLight, Scene, SphereGeometry, SpotLight, type Light } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { renderer, renderPixels } from '../../../../tools/page/gl';

// What console.warn is called with while `f` runs.
function warningsOf<T>(f: () => T): { result: T; warnings: string[] } {
  const warnings: string[] = [];
  const original = console.warn;
  console.warn = (...args: unknown[]) => warnings.push(args.map(String).join(' '));
  try {
    return { result: f(), warnings };
  } finally {
    console.warn = original;
  }
}

function sphereScene(lights: Light[]) {
  const scene = new Scene();
  const material = new PhongModelMaterial({ brdf: 'three', color: 0xffffff, specular: 0x000000 });
  scene.add(new Mesh(new SphereGeometry(1, 48, 24), material), ...lights);
  const camera = new PerspectiveCamera(40, 1, 0.1, 20);
  camera.position.set(0, 0, 4);
  return { scene, camera, material };
}

// `n` dim white point lights around the sphere, then `extra` bright red ones.
function pointLights(n: number, extra: number): Light[] {
  return Array.from({ length: n + extra }, (_, i) => {
    const a = (i / (n + extra)) * Math.PI * 2;
    const l = i < n ? new PointLight(0xffffff, 0.05, 0, 0) : Object.assign(new PointLight(0xff0000, 50, 0, 0), { name: `red ${i - n}` });
    l.position.set(3 * Math.cos(a), 1.5 * Math.sin(3 * a), 3 * Math.sin(a) + 1);
    return l;
  });
}

/** The same sphere under `kept` lights, and under those plus `extra` bright red ones; with the warnings of each render. */
export function renderLightsPastTheLimit(args: { kept: number; extra: number }) {
  const r = renderer(96, 96);
  const draw = (lights: Light[]) => {
    const { scene, camera, material } = sphereScene(lights);
    const out = warningsOf(() => [renderPixels(r, scene, camera), renderPixels(r, scene, camera)][1]);
    material.dispose();
    return out;
  };
  const all = pointLights(args.kept, args.extra);
  return { within: draw(all.slice(0, args.kept)), past: draw(all), pastAgain: draw(pointLights(args.kept, args.extra)) };
}

/**
 * kept + 1 lights of every kind, the scene listing the spot light first: a red spot,
 * `kept` − 1 dim point lights, a green directional light. The pictures with all of them,
 * without the spot, and without the directional light; with the warnings of the first.
 */
export function renderKindsPastTheLimit(args: { kept: number }) {
  const r = renderer(96, 96);
  const make = (): { spot: Light; points: Light[]; directional: Light } => {
    const spot = Object.assign(new SpotLight(0xff0000, 80, 0, 0.8, 0, 0), { name: 'red spot' });
    spot.position.set(0, 0, 4);
    const directional = new DirectionalLight(0x00ff00, 1.5);
    directional.position.set(1, 1, 2);
    return { spot, points: pointLights(args.kept - 1, 0), directional };
  };
  const draw = (lights: Light[]) => {
    const { scene, camera, material } = sphereScene(lights);
    const out = warningsOf(() => renderPixels(r, scene, camera));
    material.dispose();
    return out;
  };
  const all = make();
  const noSpot = make();
  const noDirectional = make();
  return {
    all: draw([all.spot, ...all.points, all.directional]),
    withoutSpot: draw([...noSpot.points, noSpot.directional]),
    withoutDirectional: draw([noDirectional.spot, ...noDirectional.points]),
  };
}

/** A sphere with and without a RectAreaLight (not supported): the pictures and the warnings. */
export function renderWithRectAreaLight() {
  const r = renderer(96, 96);
  const base = () => {
    const l = new PointLight(0xffffff, 2, 0, 0);
    l.position.set(1, 1, 3);
    return l;
  };
  const draw = (lights: Light[]) => {
    const { scene, camera, material } = sphereScene(lights);
    const out = warningsOf(() => renderPixels(r, scene, camera));
    material.dispose();
    return out;
  };
  const area = new RectAreaLight(0x00ff00, 5, 2, 2);
  area.position.set(0, 0, 3);
  area.name = 'panel';
  return { without: draw([base()]), with: draw([base(), area]), withAgain: draw([base(), area.clone()]) };
}
