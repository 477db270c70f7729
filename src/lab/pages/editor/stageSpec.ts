import type { Shape } from './state';

// The editor's scene as data, declared once: the page builds it from here and the exported
// module writes the same constructor calls, so the export draws what the page draws.

/** three geometry class and constructor arguments for each shape. */
export const SHAPE_GEOMETRY: Record<Shape, { type: 'SphereGeometry' | 'PlaneGeometry' | 'TorusKnotGeometry'; args: number[] }> = {
  sphere: { type: 'SphereGeometry', args: [1, 96, 48] },
  plane: { type: 'PlaneGeometry', args: [2.6, 2.6] },
  torusKnot: { type: 'TorusKnotGeometry', args: [0.55, 0.2, 220, 32] },
};

export interface LightSpec {
  type: 'DirectionalLight' | 'PointLight' | 'AmbientLight';
  /** three's constructor arguments (colour as a hex number first). */
  args: number[];
  position?: [number, number, number];
}

/** A warm point light at the left, a white sun at the upper right, a dim blue ambient. */
export const SCENE_LIGHTS: LightSpec[] = [
  { type: 'DirectionalLight', args: [0xffffff, 1], position: [3, 4, 5] },
  { type: 'PointLight', args: [0xffaa66, 2, 0, 1], position: [-2.5, 1.5, 2.5] },
  { type: 'AmbientLight', args: [0x202030, 1] },
];

export const BACKGROUND = 0x07080b;
export const CAMERA = { fov: 40, near: 0.1, far: 100, position: [0, 0, 4] as [number, number, number] };
