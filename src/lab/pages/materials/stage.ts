import { AmbientLight, Color, DirectionalLight, Mesh, Scene, SphereGeometry, type Camera, type Material } from 'three';

const BACKGROUND = 0x07080b;
// One white key light from the upper right, fixed to the camera (the lecture's light in view
// space, so the highlight stays put while the sphere is orbited), and a little ambient l_a.
const KEY_INTENSITY = 1;
const AMBIENT_INTENSITY = 0.12;

/** The page's scene: one sphere (its material swapped per column), a key light and ambient light. */
export function createMaterialsStage(camera: Camera) {
  const scene = new Scene();
  scene.background = new Color(BACKGROUND);
  const key = new DirectionalLight(0xffffff, KEY_INTENSITY);
  key.position.set(0.6, 0.8, 0.5);
  key.target.position.set(0, 0, 0);
  camera.add(key, key.target);
  const ambient = new AmbientLight(0xffffff, AMBIENT_INTENSITY);
  const mesh = new Mesh<SphereGeometry, Material>(new SphereGeometry(1, 96, 48));
  scene.add(mesh, ambient, camera);
  return {
    scene,
    mesh,
    /** three's lights × π (or not) for materials that divide by π, so that every column is lit alike. */
    scaleLights(timesPi: boolean) {
      key.intensity = KEY_INTENSITY * (timesPi ? Math.PI : 1);
      ambient.intensity = AMBIENT_INTENSITY * (timesPi ? Math.PI : 1);
    },
    dispose: () => mesh.geometry.dispose(),
  };
}
