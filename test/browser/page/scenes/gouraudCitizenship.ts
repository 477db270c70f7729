import { DirectionalLight, Fog, FogExp2, Mesh, MeshPhongMaterial, PerspectiveCamera, Plane, PlaneGeometry, Scene, SphereGeometry, Vector3, type Material } from 'three';
import { PhongModelMaterial } from '../../../../src/materials/PhongModelMaterial';
import { renderer, renderPixels } from '../../../../tools/page/gl';

/**
 * Fog and clipping under Gouraud shading (shading: 'vertex'): with emissive-only materials the
 * lighting adds nothing, so per-vertex and per-fragment pictures are the same and three's
 * MeshPhongMaterial is the oracle for what fog and clipping do to them.
 */
export function renderGouraudFogClip(args: { which: 'three' | 'ours'; fog: 'none' | 'linear' | 'exp2'; clip: 'none' | 'global' | 'local' }) {
  const r = renderer(160, 160);
  r.localClippingEnabled = true;
  const plane = new Plane(new Vector3(1, -0.4, 0).normalize(), 0.2);
  r.clippingPlanes = args.clip === 'global' ? [plane] : [];
  const p = { color: 0x000000, specular: 0x000000, emissive: 0xd08040, clippingPlanes: args.clip === 'local' ? [plane] : null };
  const make = (): Material => (args.which === 'three' ? new MeshPhongMaterial(p) : new PhongModelMaterial({ brdf: 'three', shading: 'vertex', ...p }));
  const scene = new Scene();
  if (args.fog === 'linear') scene.fog = new Fog(0x203040, 2, 7);
  if (args.fog === 'exp2') scene.fog = new FogExp2(0x203040, 0.25);
  const ground = new Mesh(new PlaneGeometry(8, 8, 8, 8), make());
  ground.rotation.x = -Math.PI / 2;
  ground.position.y = -1;
  const sun = new DirectionalLight(0xffffff, 2);
  sun.position.set(1, 3, 2);
  scene.add(ground, new Mesh(new SphereGeometry(0.9, 48, 24), make()), sun);
  const camera = new PerspectiveCamera(45, 1, 0.1, 30);
  camera.position.set(0, 1.2, 4);
  camera.lookAt(0, -0.3, 0);
  const pixels = renderPixels(r, scene, camera);
  r.clippingPlanes = [];
  scene.traverse((o) => {
    const m = o as Mesh;
    if (m.isMesh) {
      m.geometry.dispose();
      (m.material as Material).dispose();
    }
  });
  return pixels;
}
