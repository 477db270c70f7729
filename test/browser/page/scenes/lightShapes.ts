import { MeshPhongMaterial } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { buildLightingScene, type LightingSceneSpec } from '../../../../tools/page/lightingScene';
import { renderer, renderPixels, type EncodedPixels } from '../../../../tools/page/gl';

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

/**
 * The scene drawn by PhongModelMaterial with the program made for its lights (lightLoop
 * 'auto', waited for), by its general program, and by MeshPhongMaterial; the key of the
 * specialised program, and the renderer's program count once it draws.
 */
export async function shapedLightsCompare(spec: LightingSceneSpec): Promise<{ specialised: EncodedPixels; general: EncodedPixels; three: EncodedPixels; program: string }> {
  const r = renderer(spec.size, spec.size);
  const ours = new PhongModelMaterial({ ...spec.material });
  const built = buildLightingScene(spec, ours);
  const general = renderPixels(r, built.scene, built.camera);
  for (let waited = 0; ours.lightProgram.startsWith('general') && waited < 60_000; waited += 20) {
    await sleep(20);
    r.render(built.scene, built.camera);
  }
  const specialised = renderPixels(r, built.scene, built.camera);
  const program = ours.lightProgram;
  built.mesh.geometry.dispose();
  ours.dispose();
  const phong = new MeshPhongMaterial({ color: spec.material.diffuse as number, specular: spec.material.specular as number, shininess: spec.material.shininess as number });
  const theirs = buildLightingScene(spec, phong);
  const three = renderPixels(r, theirs.scene, theirs.camera);
  theirs.mesh.geometry.dispose();
  phong.dispose();
  return { specialised, general, three, program };
}
