import { MeshPhongMaterial, PointLight, SpotLight, HemisphereLight, AmbientLight, type Material } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { buildLightingScene, makeTexture, type LightingSceneSpec } from '../../../shared/lightingScene';
import { renderer, renderPixels } from '../gl';

function materialFor(spec: LightingSceneSpec): PhongModelMaterial {
  return new PhongModelMaterial({ ...spec.material, map: spec.texture ? makeTexture() : null, vertexColors: spec.vertexColors ?? false });
}

/** Renders a lighting scene with PhongModelMaterial; returns the pixels and the program count. */
export function renderLighting(spec: LightingSceneSpec) {
  const r = renderer(spec.size, spec.size);
  const material = materialFor(spec);
  const { scene, camera, mesh } = buildLightingScene(spec, material);
  const pixels = renderPixels(r, scene, camera);
  mesh.geometry.dispose();
  material.dispose();
  return { pixels, programs: r.info.programs?.length ?? 0 };
}

/**
 * Renders the same scene while lights are added, hidden, shown and removed, and reports
 * the renderer's program count after each step, for ours or for three's MeshPhongMaterial.
 */
export function programCountsUnderLightChanges(args: { spec: LightingSceneSpec; which: 'ours' | 'three' }) {
  const r = renderer(args.spec.size, args.spec.size);
  const material: Material = args.which === 'ours' ? materialFor(args.spec) : new MeshPhongMaterial({ color: 0xcc8844 });
  const { scene, camera, lights } = buildLightingScene(args.spec, material);
  const counts: Record<string, number> = {};
  const step = (name: string) => {
    r.render(scene, camera);
    counts[name] = r.info.programs?.length ?? 0;
  };
  step('start');
  lights[0].visible = false;
  step('hide first light');
  lights[0].visible = true;
  step('show it again');
  const point = new PointLight(0xff0000, 2);
  point.position.set(2, 0, 2);
  scene.add(point);
  step('add a point light');
  const spot = new SpotLight(0x00ff00, 3);
  spot.position.set(0, 3, 2);
  scene.add(spot, new HemisphereLight(0x8888ff, 0x442200, 0.5), new AmbientLight(0x202020));
  step('add spot, hemisphere, ambient');
  for (let i = 0; i < 5; i++) {
    const p = new PointLight(0xffffff, 0.3);
    p.position.set(Math.cos(i), 1, Math.sin(i));
    scene.add(p);
  }
  step('add five more point lights');
  scene.remove(point, spot);
  step('remove two lights');
  material.dispose();
  return counts;
}

/** The program count before and after a change that does need another program. */
export function programCountAfterModelChange(spec: LightingSceneSpec) {
  const r = renderer(spec.size, spec.size);
  const material = materialFor(spec);
  const { scene, camera } = buildLightingScene(spec, material);
  r.render(scene, camera);
  const before = r.info.programs?.length ?? 0;
  material.specularModel = material.specularModel === 'phong' ? 'blinn' : 'phong';
  material.shading = 'vertex';
  r.render(scene, camera);
  const after = r.info.programs?.length ?? 0;
  material.dispose();
  return { before, after };
}
