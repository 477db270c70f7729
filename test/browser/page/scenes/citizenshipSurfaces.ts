// TextureMaterial and PatternMaterial in three's scenes: fog, clipping and received shadows.
// Unlit, TextureMaterial({ map: T }) must draw as MeshBasicMaterial({ map: T }); lit
// (lit: true, brdf: 'three') as MeshPhongMaterial({ map: T }). A PatternMaterial checker with
// antialias 'none' is compared with the same materials whose map is a NearestFilter texture of
// that checker (one texel per square). A flat-coloured PatternMaterial under fog is also
// returned with and without fog, for the test to apply three's fog formula itself.
import {
  AmbientLight,
  BasicShadowMap,
  Color,
  DirectionalLight,
  Fog,
  FogExp2,
  Mesh,
  MeshBasicMaterial,
  MeshPhongMaterial,
  PCFShadowMap,
  Plane,
  PlaneGeometry,
  PointLight,
  Scene,
  SphereGeometry,
  SpotLight,
  Vector3,
  VSMShadowMap,
  type Material,
  type ShadowMapType,
  type Texture,
} from 'three';
import { PatternMaterial, type PatternOptions } from '../../../../src/materials/PatternMaterial';
import { TextureMaterial, type TextureMaterialOptions } from '../../../../src/materials/TextureMaterial';
import { renderer, type EncodedPixels } from '../../../../tools/page/gl';
import { kit, type Built, type PairResult, type V3 } from './citizenshipKit';

const SIZE = 256;
const { addLight, perspective, textures, dataTexture } = kit;

export interface SurfaceArgs {
  subject: 'texture' | 'pattern';
  lit: boolean;
  feature: 'none' | 'fog' | 'fogExp2' | 'clipGlobal' | 'clipLocal' | 'clipLocalIntersection' | 'shadow';
  shadowType?: 'basic' | 'pcf' | 'vsm';
  shadowLight?: 'directional' | 'spot' | 'point';
  control?: boolean;
}

/** The checker PatternMaterial draws and its texture twin: 8 squares per unit of uv, color1 where floor(u·8) + floor(v·8) is even. */
const CHECKER = { frequency: 8, color1: 0xe8b040, color2: 0x2a4a80 } as const;

function checkerTexture(): Texture {
  const c1 = new Color(CHECKER.color1).getHex(); // the sRGB bytes (getHex encodes back to sRGB)
  const c2 = new Color(CHECKER.color2).getHex();
  const rgba = (hex: number): [number, number, number, number] => [((hex >> 16) & 255) / 255, ((hex >> 8) & 255) / 255, (hex & 255) / 255, 1];
  return dataTexture(CHECKER.frequency, CHECKER.frequency, (_u, _v, i, j) => rgba((i + j) % 2 === 0 ? c1 : c2), { filter: 'nearest', wrap: 'clamp' });
}
let checker: Texture | null = null;

/** The subject's material: three's (MeshBasicMaterial / MeshPhongMaterial with the map) or ours. */
function subjectMaterial(which: 'three' | 'ours', a: SurfaceArgs): Material {
  const map = a.subject === 'texture' ? textures.color() : (checker ??= checkerTexture());
  if (which === 'three') return a.lit ? new MeshPhongMaterial({ map }) : new MeshBasicMaterial({ map });
  const lit = a.lit ? ({ lit: true, brdf: 'three' } as const) : {};
  if (a.subject === 'texture') return new TextureMaterial({ map, ...lit } as unknown as TextureMaterialOptions) as unknown as Material;
  return new PatternMaterial({ pattern: 'checker', antialias: 'none', frequency: CHECKER.frequency, color1: CHECKER.color1, color2: CHECKER.color2, ...lit } as unknown as PatternOptions) as unknown as Material;
}

const SHADOW_TYPES: Record<string, ShadowMapType> = { basic: BasicShadowMap, pcf: PCFShadowMap, vsm: VSMShadowMap };

/**
 * A floor of the subject's material running away from the camera, a sphere (three's
 * MeshPhongMaterial in both renders) casting its shadow on it, an ambient and a
 * directional (or spot, or point) light. `on` false: the feature is left out (the control).
 */
function surfaceScene(which: 'three' | 'ours', a: SurfaceArgs, on: boolean): Built {
  const scene = new Scene();
  const f = on ? a.feature : 'none';
  addLight(scene, new AmbientLight(0x606060, 1));
  const kind = a.shadowLight ?? 'directional';
  const light =
    kind === 'directional'
      ? new DirectionalLight(0xffffff, 1.3)
      : kind === 'spot'
        ? new SpotLight(0xffffff, 40, 0, Math.PI / 4, 0.3, 2)
        : new PointLight(0xffffff, 16, 0, 2);
  addLight(scene, light, kind === 'point' ? [0.8, 2.4, 1] : [1.5, 4, 1.5], [0, -1, -1]);
  if (light instanceof DirectionalLight) {
    const c = light.shadow.camera;
    c.left = c.bottom = -4;
    c.right = c.top = 4;
  }
  light.shadow.camera.near = 0.1;
  light.shadow.camera.far = 14;
  light.shadow.mapSize.set(512, 512);
  light.castShadow = f === 'shadow';
  const material = subjectMaterial(which, a);
  if (f === 'clipLocal' || f === 'clipLocalIntersection') {
    material.clippingPlanes = [new Plane(new Vector3(-1, 0, -0.3).normalize(), 0.8), new Plane(new Vector3(0.2, 0, 1).normalize(), 0.5)];
    material.clipIntersection = f === 'clipLocalIntersection';
  }
  const floor = new Mesh(new PlaneGeometry(7, 9), material);
  floor.rotation.x = -Math.PI / 2;
  floor.position.set(0, -1, -1.5);
  floor.receiveShadow = true;
  const sphere = new Mesh(new SphereGeometry(0.7, 48, 24), new MeshPhongMaterial({ color: 0xd08850, specular: 0x333333 }));
  sphere.position.set(-0.3, -0.1, -0.5);
  sphere.castShadow = true;
  scene.add(floor, sphere);
  if (f === 'fog') scene.fog = new Fog(0x8090a0, 2.5, 10);
  if (f === 'fogExp2') scene.fog = new FogExp2(0x8090a0, 0.14);
  return {
    scene,
    camera: perspective([0, 2.6, 3.6], [0, -1, -1.5], 55),
    setup: (r) => {
      if (f === 'shadow') {
        r.shadowMap.enabled = true;
        r.shadowMap.type = SHADOW_TYPES[a.shadowType ?? 'pcf'];
      }
      if (f === 'clipGlobal') r.clippingPlanes = [new Plane(new Vector3(1, 0, 0.4).normalize(), 0.9)];
      if (f === 'clipLocal' || f === 'clipLocalIntersection') r.localClippingEnabled = true;
    },
  };
}

/** Three's material and ours for the subject in one scene with one feature. */
export function citizenshipSurfacePair(a: SurfaceArgs): PairResult {
  const r = renderer(SIZE, SIZE);
  const three = kit.renderBuilt(r, () => surfaceScene('three', a, true));
  const ours = kit.renderBuilt(r, () => surfaceScene('ours', a, true));
  return { three, ours, control: a.control ? kit.renderBuilt(r, () => surfaceScene('three', a, false)) : undefined };
}

export interface FlatFogArgs {
  color: number;
  fogColor: number;
  fog: { kind: 'linear'; near: number; far: number } | { kind: 'exp2'; density: number };
  camera: { position: V3; target: V3; fov: number };
  /** The floor: y of the plane and its half extent around the origin. */
  floorY: number;
  floorHalf: number;
  lit: boolean;
}

/**
 * A flat-coloured PatternMaterial (color1 = color2) on a floor, with the scene's fog and
 * without: the test blends the second by three's fog formula and compares with the first.
 */
export function citizenshipFlatPatternFog(a: FlatFogArgs): { fogged: EncodedPixels; clear: EncodedPixels } {
  const r = renderer(SIZE, SIZE);
  const build = (fog: boolean): Built => {
    const scene = new Scene();
    if (a.lit) {
      addLight(scene, new AmbientLight(0x808080, 1));
      addLight(scene, new DirectionalLight(0xffffff, 1), [0, 5, 1], [0, 0, 0]);
    }
    const m = new PatternMaterial({ pattern: 'checker', color1: a.color, color2: a.color, ...(a.lit ? { lit: true, brdf: 'three' } : {}) } as unknown as PatternOptions) as unknown as Material;
    const floor = new Mesh(new PlaneGeometry(2 * a.floorHalf, 2 * a.floorHalf), m);
    floor.rotation.x = -Math.PI / 2;
    floor.position.y = a.floorY;
    scene.add(floor);
    if (fog) scene.fog = a.fog.kind === 'linear' ? new Fog(a.fogColor, a.fog.near, a.fog.far) : new FogExp2(a.fogColor, a.fog.density);
    return { scene, camera: perspective(a.camera.position, a.camera.target, a.camera.fov) };
  };
  return { fogged: kit.renderBuilt(r, () => build(true)), clear: kit.renderBuilt(r, () => build(false)) };
}
