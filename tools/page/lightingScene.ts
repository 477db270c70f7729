// One description of a lighting test scene, built into three.js objects identically in the
// browser (to render) and in Node (for the reference to read cameras and lights from).
import {
  AmbientLight,
  BufferAttribute,
  ClampToEdgeWrapping,
  DataTexture,
  DirectionalLight,
  HemisphereLight,
  LinearFilter,
  Mesh,
  OrthographicCamera,
  PerspectiveCamera,
  PlaneGeometry,
  PointLight,
  RepeatWrapping,
  RGBAFormat,
  Scene,
  SphereGeometry,
  SpotLight,
  SRGBColorSpace,
  type BufferGeometry,
  type Light,
} from 'three';

export type V3 = [number, number, number];

export interface LightSpec {
  kind: 'ambient' | 'hemisphere' | 'directional' | 'point' | 'spot';
  color?: number;
  groundColor?: number;
  intensity?: number;
  position?: V3;
  target?: V3;
  distance?: number;
  decay?: number;
  angle?: number;
  penumbra?: number;
  visible?: boolean;
}

export interface LightingSceneSpec {
  size: number;
  geometry: { kind: 'sphere'; widthSegments: number; heightSegments: number } | { kind: 'plane' };
  /** Perspective with `fov`, or orthographic with `orthographic` = half the view's height. */
  camera: { position: V3; target: V3; fov: number; orthographic?: number };
  lights: LightSpec[];
  /** PhongModelMaterial options, JSON only (colours as numbers); `map` comes from `texture`. */
  material: Record<string, unknown>;
  texture?: boolean;
  /** A colour attribute 0.5 + 0.5·position. */
  vertexColors?: boolean;
}

export const TEXTURE_SIZE = { width: 32, height: 16 } as const;

/** A smooth, periodic-in-u sRGB texture: bilinear filtering of it is what the reference computes exactly. */
export function textureData(): Uint8Array {
  const { width, height } = TEXTURE_SIZE;
  const data = new Uint8Array(width * height * 4);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const u = (i + 0.5) / width;
      const v = (j + 0.5) / height;
      const k = (j * width + i) * 4;
      data[k] = Math.round(255 * (0.5 + 0.45 * Math.cos(2 * Math.PI * u)));
      data[k + 1] = Math.round(255 * (0.15 + 0.8 * v));
      data[k + 2] = Math.round(255 * (0.5 + 0.45 * Math.sin(2 * Math.PI * u)));
      data[k + 3] = 255;
    }
  }
  return data;
}

export function makeTexture(): DataTexture {
  const { width, height } = TEXTURE_SIZE;
  const t = new DataTexture(textureData(), width, height, RGBAFormat);
  t.colorSpace = SRGBColorSpace;
  t.magFilter = t.minFilter = LinearFilter;
  t.generateMipmaps = false;
  t.wrapS = RepeatWrapping;
  t.wrapT = ClampToEdgeWrapping;
  t.needsUpdate = true;
  return t;
}

/** An RGB attribute with colour f(x, y, z) at each vertex position of g. */
export function colorAttribute(g: BufferGeometry, f: (x: number, y: number, z: number) => readonly [number, number, number]): BufferAttribute {
  const p = g.getAttribute('position');
  const c = new Float32Array(p.count * 3);
  for (let i = 0; i < p.count; i++) c.set(f(p.getX(i), p.getY(i), p.getZ(i)), i * 3);
  return new BufferAttribute(c, 3);
}

export function makeGeometry(spec: LightingSceneSpec): BufferGeometry {
  const g = spec.geometry.kind === 'sphere' ? new SphereGeometry(1, spec.geometry.widthSegments, spec.geometry.heightSegments) : new PlaneGeometry(2, 2);
  if (spec.vertexColors) g.setAttribute('color', colorAttribute(g, (x, y, z) => [0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 + 0.5 * z]));
  return g;
}

export function makeLight(s: LightSpec): Light {
  const color = s.color ?? 0xffffff;
  const intensity = s.intensity ?? 1;
  let light: Light;
  switch (s.kind) {
    case 'ambient':
      light = new AmbientLight(color, intensity);
      break;
    case 'hemisphere':
      light = new HemisphereLight(color, s.groundColor ?? 0x000000, intensity);
      break;
    case 'directional':
      light = new DirectionalLight(color, intensity);
      break;
    case 'point':
      light = new PointLight(color, intensity, s.distance ?? 0, s.decay ?? 2);
      break;
    case 'spot':
      light = new SpotLight(color, intensity, s.distance ?? 0, s.angle ?? Math.PI / 3, s.penumbra ?? 0, s.decay ?? 2);
      break;
  }
  if (s.position) light.position.fromArray(s.position);
  light.visible = s.visible ?? true;
  const target = (light as DirectionalLight).target;
  if (target && s.target) target.position.fromArray(s.target);
  return light;
}

export function makeCamera(spec: LightingSceneSpec): PerspectiveCamera | OrthographicCamera {
  const h = spec.camera.orthographic;
  const camera = h ? new OrthographicCamera(-h, h, h, -h, 0.1, 50) : new PerspectiveCamera(spec.camera.fov, 1, 0.1, 50);
  camera.position.fromArray(spec.camera.position);
  camera.lookAt(...spec.camera.target);
  camera.updateMatrixWorld(true);
  return camera;
}

/** Scene, camera and lights (targets added to the scene so their matrices update). */
export function buildLightingScene(spec: LightingSceneSpec, material: Mesh['material'] | null) {
  const scene = new Scene();
  const lights = spec.lights.map(makeLight);
  for (const l of lights) {
    scene.add(l);
    const target = (l as DirectionalLight).target;
    if (target) scene.add(target);
  }
  const mesh = new Mesh(makeGeometry(spec), material ?? undefined);
  scene.add(mesh);
  const camera = makeCamera(spec);
  scene.updateMatrixWorld(true);
  return { scene, camera, mesh, lights };
}
