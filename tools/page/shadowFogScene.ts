// A ball over a ground plane under three's linear fog, lit by a directional and a spot light that
// both cast three's shadow maps (PCF, one bias, normal bias and radius for both renderers), with a
// hemisphere light for fill. Built the same for WebGLRenderer and WebGPURenderer; the caller gives
// the material (one instance for both meshes) and turns the renderer's shadow map on.
import { DirectionalLight, Fog, HemisphereLight, Mesh, PerspectiveCamera, PlaneGeometry, Scene, SphereGeometry, SpotLight, type Material } from 'three';

export interface ShadowFogSpec {
  size: number;
  /** [colour, near, far] of three's Fog, or null for none. */
  fog: [number, number, number] | null;
  /** Whether the lights cast shadows (false: the control picture). */
  shadows: boolean;
  /** The PCF filter's radius in shadow-map texels (three's default 1). */
  radius?: number;
}

export const SHADOW_FOG: ShadowFogSpec = { size: 192, fog: [0x8899aa, 4, 9], shadows: true };

/** The lights' shadow settings: the same numbers reach three's WebGL chunks and its shadow nodes. */
function castShadow(light: DirectionalLight | SpotLight, spec: ShadowFogSpec): void {
  light.castShadow = spec.shadows;
  light.shadow.mapSize.set(512, 512);
  light.shadow.bias = -0.0015;
  light.shadow.normalBias = 0.01;
  light.shadow.radius = spec.radius ?? 1;
}

export function buildShadowFogScene(spec: ShadowFogSpec, material: Material) {
  const scene = new Scene();
  const ball = new Mesh(new SphereGeometry(0.6, 64, 40), material);
  ball.position.set(0, 0.7, 0);
  ball.castShadow = true;
  ball.receiveShadow = true;
  const ground = new Mesh(new PlaneGeometry(8, 8), material);
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = true;
  const sun = new DirectionalLight(0xfff2e0, 1.4);
  sun.position.set(1.5, 4, 1);
  castShadow(sun, spec);
  Object.assign(sun.shadow.camera, { left: -3, right: 3, top: 3, bottom: -3, near: 0.5, far: 12 });
  sun.shadow.camera.updateProjectionMatrix();
  const spot = new SpotLight(0x88aaff, 14, 0, 0.55, 0.35, 1.5);
  spot.position.set(-2, 3, 1.5);
  castShadow(spot, spec);
  const hemi = new HemisphereLight(0x8899bb, 0x221100, 0.35);
  scene.add(ball, ground, sun, sun.target, spot, spot.target, hemi);
  if (spec.fog) scene.fog = new Fog(...spec.fog);
  const camera = new PerspectiveCamera(45, 1, 0.1, 50);
  camera.position.set(0.4, 2.6, 4.6);
  camera.lookAt(0, 0.4, 0);
  scene.updateMatrixWorld(true);
  const dispose = () => {
    ball.geometry.dispose();
    ground.geometry.dispose();
    material.dispose();
    sun.shadow.dispose();
    spot.shadow.dispose();
  };
  return { scene, camera, casters: [sun, spot], dispose };
}
