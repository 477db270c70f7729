// The many-lights tests' stage, for WebGLRenderer and WebGPURenderer alike: a 14 × 14 floor and
// a ball of radius 1.2 on it, a faint ambient light, the given lights, seen from above at an angle.
import { AmbientLight, Color, Mesh, PerspectiveCamera, PlaneGeometry, Scene, SphereGeometry, type BufferGeometry, type Light, type Material } from 'three';

export function floorAndBall(material: Material, lights: Light[]): { scene: Scene; camera: PerspectiveCamera; geometries: BufferGeometry[] } {
  const scene = new Scene();
  scene.background = new Color(0x000000);
  const floor = new Mesh(new PlaneGeometry(14, 14, 48, 48), material);
  floor.rotation.x = -Math.PI / 2;
  const ball = new Mesh(new SphereGeometry(1.2, 48, 24), material);
  ball.position.set(0, 1.2, 0);
  scene.add(floor, ball, new AmbientLight(0xffffff, 0.02), ...lights);
  const camera = new PerspectiveCamera(50, 1, 0.1, 40);
  camera.position.set(0, 6, 8);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return { scene, camera, geometries: [floor.geometry, ball.geometry] };
}
