import { AmbientLight, BoxGeometry, BufferAttribute, Color, DirectionalLight, PerspectiveCamera, PlaneGeometry, PointLight, SphereGeometry, TorusKnotGeometry, type BufferGeometry, type Light, type Texture } from 'three';
import { checkerboardTexture, uvGridTexture } from '../index';
import type { ExerciseView, GeometryName, SceneLight, TextureName } from './format';

// The exercises' probes. The knot and the bowl have few segments on purpose: a normal that
// is not renormalised after interpolation shows between them.

function colouredKnot(): BufferGeometry {
  const g = new TorusKnotGeometry(0.8, 0.28, 128, 12);
  const p = g.getAttribute('position');
  const colours = new Float32Array(p.count * 3);
  const c = new Color();
  for (let i = 0; i < p.count; i++) {
    // hue by the angle around the knot's axis (linear RGB, as the shaders read it)
    c.setHSL((Math.atan2(p.getY(i), p.getX(i)) / (2 * Math.PI) + 1) % 1, 0.75, 0.5);
    colours.set([c.r, c.g, c.b], 3 * i);
  }
  g.setAttribute('color', new BufferAttribute(colours, 3));
  return g;
}

export function createGeometry(name: GeometryName): BufferGeometry {
  switch (name) {
    case 'knot':
      return new TorusKnotGeometry(0.8, 0.28, 128, 12);
    case 'colouredKnot':
      return colouredKnot();
    case 'bowl':
      // an open cap, its opening turned towards the front camera: both faces show
      return new SphereGeometry(1.1, 12, 6, 0, 2 * Math.PI, 0, 0.62 * Math.PI).rotateX(-1.2);
    case 'coarseSphere':
      return new SphereGeometry(1, 14, 9);
    case 'plane':
      return new PlaneGeometry(2, 2);
    case 'sphere':
      // smooth: for per-fragment lighting, where the coarse sphere is for Gouraud's facets
      return new SphereGeometry(1, 48, 32);
    case 'box':
      return new BoxGeometry(1.3, 1.3, 1.3);
  }
}

export function createCamera(view: ExerciseView): PerspectiveCamera {
  const camera = new PerspectiveCamera(40, 1, 0.1, 50);
  camera.position.set(...view.camera);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return camera;
}

/** A view's `sceneLights` as three's lights (a directional light's target is the origin, three's default). */
export function createLights(lights: readonly SceneLight[] = []): Light[] {
  return lights.map((l) => {
    const color = new Color().setRGB(...l.color);
    const intensity = l.intensity ?? 1;
    if (l.type === 'ambient') return new AmbientLight(color, intensity);
    const light = l.type === 'directional' ? new DirectionalLight(color, intensity) : new PointLight(color, intensity, l.distance ?? 0, l.decay ?? 2);
    light.position.set(...l.position);
    light.updateMatrixWorld();
    return light;
  });
}

/** The textures exercises name, made once per page. */
export function createTextures(): Record<TextureName, Texture> {
  return { uvGrid: uvGridTexture(256), checker: checkerboardTexture({ size: 256, checks: 8 }) };
}
