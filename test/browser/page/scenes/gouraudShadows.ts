import { AmbientLight, DirectionalLight, Mesh, PCFShadowMap, PerspectiveCamera, PlaneGeometry, Scene, SphereGeometry } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { renderer, renderPixels } from '../../../../tools/page/gl';

/**
 * A sphere's shadow on a plane tessellated to about a vertex per pixel, lit per fragment or
 * per vertex (Gouraud, where the shadow is evaluated at the vertices): with `cast` false,
 * the same scene without the shadow.
 */
export function renderGouraudShadow(args: { shading: 'fragment' | 'vertex'; cast: boolean }) {
  const size = 160;
  const r = renderer(size, size);
  r.shadowMap.enabled = true;
  r.shadowMap.type = PCFShadowMap;
  const material = new PhongModelMaterial({ brdf: 'three', color: 0xd0b090, specular: 0x000000, shading: args.shading });
  const plane = new Mesh(new PlaneGeometry(4, 4, size, size), material);
  plane.rotation.x = -Math.PI / 2;
  plane.receiveShadow = true;
  const ball = new Mesh(new SphereGeometry(0.5, 32, 16), new PhongModelMaterial({ brdf: 'three', color: 0x4060a0 }));
  ball.position.set(0, 0.9, 0);
  ball.castShadow = args.cast;
  const sun = new DirectionalLight(0xffffff, 3);
  sun.position.set(0.3, 4, 0.2);
  sun.castShadow = true;
  sun.shadow.mapSize.set(512, 512);
  const scene = new Scene();
  scene.add(plane, ball, sun, new AmbientLight(0xffffff, 0.3));
  const camera = new PerspectiveCamera(35, 1, 0.1, 50);
  camera.position.set(0, 5, 3.2);
  camera.lookAt(0, 0, 0);
  const pixels = renderPixels(r, scene, camera);
  r.shadowMap.enabled = false;
  for (const m of [plane, ball]) {
    m.geometry.dispose();
    (m.material as PhongModelMaterial).dispose();
  }
  return pixels;
}
