// The Node side's lighting scenes for the WebGPU tests.
import type { LightingSceneSpec, LightSpec } from './lightingScene';

/** One light of each of three's five kinds that both renderers' classic model reads. */
export const FIVE_LIGHTS: LightSpec[] = [
  { kind: 'ambient', color: 0x404040, intensity: 0.6 },
  { kind: 'hemisphere', color: 0x88aaff, groundColor: 0x332211, intensity: 0.5, position: [0, 1, 0] },
  { kind: 'directional', color: 0xffffff, intensity: 0.8, position: [3, 4, 5], target: [0, 0, 0] },
  { kind: 'point', color: 0xff8844, intensity: 6, position: [-2, 1, 2], distance: 8, decay: 2 },
  { kind: 'spot', color: 0x44ff88, intensity: 10, position: [1.5, -1, 2.5], target: [0, 0, 0], angle: 0.35, penumbra: 0.3, decay: 1.5 },
];

export const fiveLightScene = (material: Record<string, unknown>, size = 192): LightingSceneSpec => ({
  size,
  geometry: { kind: 'sphere', widthSegments: 96, heightSegments: 64 },
  camera: { position: [0.3, 0.4, 3.2], target: [0, 0, 0], fov: 45 },
  lights: FIVE_LIGHTS,
  material,
});
