// PhongModelMaterial({ brdf: 'three', ...P }) against MeshPhongMaterial(P) in three's scenes:
// fog, clipping, received shadows, every map, sides, colours per vertex and instance, light
// probes, transparency, dithering, tone mapping, a logarithmic depth buffer — and the program
// count while shadow-casting lights come and go. For test/browser/citizenship*.test.ts.
import {
  ACESFilmicToneMapping,
  AdditiveBlending,
  AmbientLight,
  ArrayCamera,
  BackSide,
  BasicShadowMap,
  BoxGeometry,
  Color,
  CubeRefractionMapping,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  Euler,
  Fog,
  FogExp2,
  HemisphereLight,
  BufferAttribute,
  NoToneMapping,
  InstancedMesh,
  LightProbe,
  Matrix4,
  Mesh,
  MeshPhongMaterial,
  MixOperation,
  AddOperation,
  MultiplyOperation,
  ObjectSpaceNormalMap,
  PCFShadowMap,
  Plane,
  PlaneGeometry,
  PointLight,
  Quaternion,
  Scene,
  SphereGeometry,
  SphericalHarmonics3,
  SpotLight,
  TangentSpaceNormalMap,
  Vector2,
  Vector3,
  Vector4,
  VSMShadowMap,
  WebGLRenderer,
  type Material,
  type ShadowMapType,
} from 'three';
import { renderer, type EncodedPixels } from '../../../../tools/page/gl';
import { kit, type Built, type Make, type PairResult, type V3 } from './citizenshipKit';

const SIZE = 256;
const { addLight, perspective, standardLights, everyLight, textures, backdrop } = kit;

// ---------------------------------------------------------------- scenes

/** A sphere that fills about half the frame, in front of nothing (black), with the usual lights. */
function sphereScene(m: Make, p: ConstructorParameters<typeof MeshPhongMaterial>[0], segments: [number, number] = [64, 32]): Built & { mesh: Mesh } {
  const scene = new Scene();
  standardLights(scene);
  const mesh = new Mesh(new SphereGeometry(1, ...segments), m.phong({ color: 0xd08850, specular: 0x555555, shininess: 40, ...p }));
  mesh.rotation.set(0.3, -0.5, 0.1);
  scene.add(mesh);
  return { scene, camera: perspective([0, 0.4, 3.4], [0, 0, 0]), mesh };
}

/** Spheres on a wide floor running away from the camera (for fog). */
function fogScene(m: Make, fog: Scene['fog'], materialFog?: boolean): Built {
  const scene = new Scene();
  scene.fog = fog;
  standardLights(scene);
  const extra = materialFog === undefined ? {} : { fog: materialFog };
  const floor = new Mesh(new PlaneGeometry(40, 40, 8, 8), m.phong({ color: 0x88aa66, specular: 0x222222, shininess: 10, ...extra }));
  floor.rotation.x = -Math.PI / 2;
  floor.position.set(0, -1, -12);
  scene.add(floor);
  [0, -4, -9, -16].forEach((z, i) => {
    const s = new Mesh(new SphereGeometry(1, 48, 24), m.phong({ color: [0xd08850, 0x5088d0, 0xc0c040, 0xd050a0][i], specular: 0x666666, shininess: 30, ...extra }));
    s.position.set(i % 2 ? 1.4 : -1.2, 0, z);
    scene.add(s);
  });
  return { scene, camera: perspective([0, 1.2, 5], [0, -0.2, -4], 50) };
}

export interface ShadowArgs {
  light: 'directional' | 'spot' | 'point';
  type: 'basic' | 'pcf' | 'vsm';
  intensity?: number;
  bias?: number;
  normalBias?: number;
  radius?: number;
  blurSamples?: number;
  mapSize?: number;
}

const SHADOW_TYPES: Record<ShadowArgs['type'], ShadowMapType> = { basic: BasicShadowMap, pcf: PCFShadowMap, vsm: VSMShadowMap };

/** A shadow-casting light of a kind, set up per the args. */
function shadowLight(a: ShadowArgs): DirectionalLight | SpotLight | PointLight {
  let light: DirectionalLight | SpotLight | PointLight;
  if (a.light === 'directional') {
    light = new DirectionalLight(0xffffff, 1.4);
    const c = light.shadow.camera;
    c.left = c.bottom = -3.5;
    c.right = c.top = 3.5;
    c.near = 0.5;
    c.far = 14;
  } else if (a.light === 'spot') {
    light = new SpotLight(0xffffff, 30, 0, Math.PI / 5, 0.3, 2);
    light.shadow.camera.near = 0.5;
    light.shadow.camera.far = 14;
  } else {
    light = new PointLight(0xffffff, 14, 0, 2);
    light.shadow.camera.near = 0.1;
    light.shadow.camera.far = 14;
  }
  light.castShadow = true;
  const size = a.mapSize ?? (a.light === 'point' ? 256 : 512);
  light.shadow.mapSize.set(size, size);
  if (a.intensity !== undefined) light.shadow.intensity = a.intensity;
  if (a.bias !== undefined) light.shadow.bias = a.bias;
  if (a.normalBias !== undefined) light.shadow.normalBias = a.normalBias;
  if (a.radius !== undefined) light.shadow.radius = a.radius;
  if (a.blurSamples !== undefined) light.shadow.blurSamples = a.blurSamples;
  return light;
}

const SHADOW_LIGHT_POSITION: Record<ShadowArgs['light'], V3> = { directional: [2, 4, 1.5], spot: [1.5, 4, 1.5], point: [1, 2.6, 1] };

/**
 * A floor receiving the shadows of a sphere and a box (both cast and receive), lit by one
 * shadow-casting light and a dim ambient one. `materialOf` makes each mesh's material.
 */
function shadowStage(materialOf: (what: 'floor' | 'sphere' | 'box') => Material, a: ShadowArgs, castShadow = true): Built {
  const scene = new Scene();
  addLight(scene, new AmbientLight(0x505050, 1));
  const light = addLight(scene, shadowLight(a), SHADOW_LIGHT_POSITION[a.light], [0, -1, 0]);
  light.castShadow = castShadow;
  const floor = new Mesh(new PlaneGeometry(8, 8), materialOf('floor'));
  floor.rotation.x = -Math.PI / 2;
  floor.position.y = -1;
  floor.receiveShadow = true;
  const sphere = new Mesh(new SphereGeometry(0.7, 48, 24), materialOf('sphere'));
  sphere.position.set(-0.4, -0.1, 0);
  const box = new Mesh(new BoxGeometry(0.6, 0.9, 0.6), materialOf('box'));
  box.position.set(0.9, -0.55, 0.6);
  box.rotation.y = 0.5;
  for (const o of [sphere, box]) o.castShadow = o.receiveShadow = true;
  scene.add(floor, sphere, box);
  return {
    scene,
    camera: perspective([0, 3, 4.5], [0, -0.6, 0], 50),
    setup: (r) => {
      r.shadowMap.enabled = true;
      r.shadowMap.type = SHADOW_TYPES[a.type];
    },
  };
}

const stageColors = { floor: 0xa0b0a0, sphere: 0xd08850, box: 0x5088d0 } as const;

/** The half cylinder and the plane seen from behind, for side. */
function sidesScene(m: Make, side: Material['side']): Built {
  const scene = new Scene();
  addLight(scene, new AmbientLight(0x303030, 1));
  addLight(scene, new PointLight(0xffffff, 8, 0, 2), [0.5, 1, -2.5]);
  addLight(scene, new DirectionalLight(0xaaccff, 0.7), [-2, 1, 3], [0, 0, 0]);
  const plane = new Mesh(new PlaneGeometry(2.2, 2.2), m.phong({ color: 0x88aa55, specular: 0x888888, shininess: 30, side }));
  plane.position.set(-0.9, 0, 0);
  plane.rotation.y = 0.3;
  const half = new Mesh(new CylinderGeometry(0.8, 0.8, 1.8, 48, 1, true, 0, Math.PI), m.phong({ color: 0xd08850, specular: 0x666666, shininess: 50, side }));
  half.position.set(0.9, 0, 0);
  half.rotation.y = 2.4;
  scene.add(plane, half);
  // Behind: the plane faces +z, the camera is on −z.
  return { scene, camera: perspective([0.3, 0.4, -3.6], [0, 0, 0]) };
}

/** An opaque backdrop behind a sphere with `p` (transparency, blending). */
function overBackdrop(m: Make, p: ConstructorParameters<typeof MeshPhongMaterial>[0]): Built {
  const b = sphereScene(m, p);
  b.scene.add(backdrop());
  return b;
}

type CaseArgs = { case: string; control?: boolean } & Partial<ShadowArgs> & Record<string, unknown>;
type Case = (m: Make, on: boolean, a: CaseArgs) => Built;

const v2 = (x: number, y: number) => new Vector2(x, y);

const CASES: Record<string, Case> = {
  // Plain parameters (colour, emissive, specular, shininess) under every light kind.
  plain: (m) => {
    const scene = new Scene();
    everyLight(scene);
    const s = new Mesh(new SphereGeometry(1, 64, 32), m.phong({ color: 0xc8743a, emissive: 0x101030, emissiveIntensity: 1.5, specular: 0x8899aa, shininess: 55 }));
    const floor = new Mesh(new PlaneGeometry(6, 6), m.phong({ color: 0x88aa66, specular: 0x222222, shininess: 10 }));
    floor.rotation.x = -Math.PI / 2;
    floor.position.y = -1;
    scene.add(s, floor);
    return { scene, camera: perspective([0.4, 1.0, 3.6], [0, -0.3, 0]) };
  },
  // An ArrayCamera (as WebXR's): three draws every object once per sub-camera within one render, so
  // the view-space lights of each sub-camera must be its own (a pack per camera, not per frame).
  arrayCamera: (m) => {
    const { scene } = CASES.plain(m, true, { case: 'plain' });
    const halves = [perspective([0.4, 1.0, 3.6], [0, -0.3, 0]), perspective([-3.2, 1.6, 1.2], [0, -0.3, 0])];
    halves.forEach((c, i) => {
      c.aspect = 0.5;
      c.updateProjectionMatrix();
      (c as typeof c & { viewport: Vector4 }).viewport = new Vector4((i * SIZE) / 2, 0, SIZE / 2, SIZE);
    });
    return { scene, camera: new ArrayCamera(halves) };
  },
  // scene.environment: three 0.187 gives it to MeshPhongMaterial when material.envMap is null, rotated by
  // scene.environmentRotation (environmentIntensity goes to the envMapIntensity uniform, which the Phong
  // shader does not read).
  sceneEnvironment: (m, on) => {
    const b = sphereScene(m, { combine: MixOperation, reflectivity: 0.5 });
    if (on) {
      b.scene.environment = textures.cube();
      b.scene.environmentIntensity = 0.7;
      b.scene.environmentRotation.set(0, 0.6, 0.2);
    }
    return b;
  },
  fogLinear: (m, on) => fogScene(m, on ? new Fog(0x6688aa, 2.5, 16) : null),
  fogExp2: (m, on) => fogScene(m, on ? new FogExp2(0x6688aa, 0.09) : null),
  // fog: false on every material: the scene's fog does not apply (control: three with fog: true).
  fogOff: (m, on) => fogScene(m, new Fog(0x6688aa, 2.5, 16), on ? false : true),

  clipGlobal: (m, on) => {
    const b = sphereScene(m, {});
    const floor = new Mesh(new PlaneGeometry(6, 6), m.phong({ color: 0x88aa66 }));
    floor.position.z = -1.5;
    b.scene.add(floor);
    return { ...b, setup: (r) => void (r.clippingPlanes = on ? [new Plane(new Vector3(-1, 0.2, 0.3).normalize(), 0.35), new Plane(new Vector3(0.1, 1, 0).normalize(), 0.6)] : []) };
  },
  clipLocalUnion: (m, on) => clipLocal(m, on, false),
  clipLocalIntersection: (m, on) => clipLocal(m, on, true),
  // A clipped sphere casting its shadow: clipShadows clips the shadow too (control: clipShadows false).
  clipShadows: (m, on) => {
    const planes = [new Plane(new Vector3(0, -1, 0), 0.05), new Plane(new Vector3(-1, 0, 0.4).normalize(), 0.1)];
    const b = shadowStage(
      (w) => (w === 'floor' ? m.phong({ color: stageColors.floor }) : m.phong({ color: stageColors[w], side: DoubleSide, clippingPlanes: planes, clipShadows: on, clipIntersection: false })),
      { light: 'directional', type: 'pcf' },
    );
    const setup = b.setup!;
    return { ...b, setup: (r) => (setup(r), (r.localClippingEnabled = true)) };
  },

  shadow: (m, on, a) => shadowStage((w) => m.phong({ color: stageColors[w], specular: 0x333333, shininess: 20 }), a as unknown as ShadowArgs, on),

  map: (m, on) => {
    const t = textures.color().clone();
    t.repeat.set(2, 1.5);
    t.offset.set(0.1, -0.2);
    t.rotation = 0.4;
    t.center.set(0.5, 0.5);
    return sphereScene(m, on ? { map: t, color: 0xffeedd } : { color: 0xffeedd });
  },
  normalMapTangent: (m, on) => sphereScene(m, on ? { normalMap: textures.normalTangent(), normalMapType: TangentSpaceNormalMap, normalScale: v2(0.8, -0.6) } : {}),
  normalMapObject: (m, on) => sphereScene(m, on ? { normalMap: textures.normalObject(), normalMapType: ObjectSpaceNormalMap, normalScale: v2(0.7, 0.7) } : {}),
  bumpMap: (m, on) => sphereScene(m, on ? { bumpMap: textures.height(), bumpScale: 12 } : {}),
  alphaMapTransparent: (m, on) => overBackdrop(m, on ? { alphaMap: textures.alpha(), transparent: true } : { transparent: true }),
  alphaTest: (m, on) => overBackdrop(m, on ? { map: textures.colorAlpha(), alphaTest: 0.5, side: DoubleSide } : { map: textures.colorAlpha(), side: DoubleSide }),
  alphaTestAlphaMap: (m, on) => overBackdrop(m, on ? { alphaMap: textures.alpha(), alphaTest: 0.55 } : { alphaMap: textures.alpha() }),
  emissiveMap: (m, on) => sphereScene(m, on ? { emissive: 0xffffff, emissiveIntensity: 0.8, emissiveMap: textures.emissive() } : {}),
  specularMap: (m, on) => sphereScene(m, on ? { specular: 0xffffff, shininess: 40, specularMap: textures.specular() } : { specular: 0xffffff, shininess: 40 }),
  aoMap: (m, on) => {
    const b = sphereScene(m, on ? { aoMap: textures.ao(), aoMapIntensity: 0.85 } : {});
    addLight(b.scene, new AmbientLight(0x606060, 1));
    addLight(b.scene, new HemisphereLight(0x6688ff, 0x553311, 0.8));
    return b;
  },
  lightMap: (m, on) => sphereScene(m, on ? { lightMap: textures.light(), lightMapIntensity: 1.5 } : {}),
  envMapMultiply: (m, on) => sphereScene(m, on ? { envMap: textures.cube(), combine: MultiplyOperation, reflectivity: 0.7 } : {}),
  envMapMix: (m, on) => sphereScene(m, on ? { envMap: textures.cube(), combine: MixOperation, reflectivity: 0.6, envMapRotation: new Euler(0.3, 0.8, 0), envMapIntensity: 0.7 } : {}),
  envMapAdd: (m, on) => sphereScene(m, on ? { envMap: textures.cube(), combine: AddOperation, reflectivity: 0.4 } : {}),
  envMapRefraction: (m, on) => sphereScene(m, on ? { envMap: textures.cube(CubeRefractionMapping), combine: MixOperation, reflectivity: 0.8, refractionRatio: 0.9 } : {}),
  // A displaced sphere casting its (displaced) shadow on a floor.
  displacementMap: (m, on) => {
    const scene = new Scene();
    addLight(scene, new AmbientLight(0x404040, 1));
    const key = addLight(scene, new DirectionalLight(0xffffff, 1.2), [2, 4, 3], [0, 0, 0]);
    key.castShadow = true;
    key.shadow.mapSize.set(512, 512);
    const s = new Mesh(new SphereGeometry(1, 128, 64), m.phong({ color: 0xd08850, specular: 0x555555, shininess: 40, ...(on ? { displacementMap: textures.height(), displacementScale: 0.35, displacementBias: -0.15 } : {}) }));
    s.castShadow = s.receiveShadow = true;
    const floor = new Mesh(new PlaneGeometry(8, 8), m.phong({ color: 0xa0b0a0 }));
    floor.rotation.x = -Math.PI / 2;
    floor.position.y = -1.3;
    floor.receiveShadow = true;
    scene.add(s, floor);
    return { scene, camera: perspective([0, 1.2, 3.8], [0, -0.3, 0], 45), setup: (r) => void (r.shadowMap.enabled = true) };
  },

  flatShading: (m, on) => sphereScene(m, { flatShading: on }, [20, 10]),
  doubleSideFromBehind: (m, on) => sidesScene(m, on ? DoubleSide : BackSide),
  backSideFromBehind: (m, on) => sidesScene(m, on ? BackSide : DoubleSide),
  vertexColors: (m, on) => {
    const b = sphereScene(m, { vertexColors: on, color: 0xffffff });
    const g = b.mesh.geometry;
    const p = g.getAttribute('position');
    const c = new Float32Array(p.count * 3);
    for (let i = 0; i < p.count; i++) c.set([0.5 + 0.5 * p.getX(i), 0.5 + 0.5 * p.getY(i), 0.5 + 0.5 * p.getZ(i)], i * 3);
    g.setAttribute('color', new BufferAttribute(c, 3));
    return b;
  },
  instanceColor: (m, on) => {
    const scene = new Scene();
    standardLights(scene);
    const mesh = new InstancedMesh(new SphereGeometry(0.45, 32, 16), m.phong({ color: 0xffffff, specular: 0x444444, shininess: 30 }), 9);
    for (let i = 0; i < 9; i++) {
      const t = new Matrix4().compose(new Vector3(((i % 3) - 1) * 1.05, (Math.floor(i / 3) - 1) * 1.05, 0), new Quaternion().setFromEuler(new Euler(i * 0.3, i * 0.5, 0)), new Vector3(1, 0.7 + 0.05 * i, 1));
      mesh.setMatrixAt(i, t);
      if (on) mesh.setColorAt(i, new Color().setHSL(i / 9, 0.7, 0.55));
    }
    scene.add(mesh);
    return { scene, camera: perspective([0, 0.3, 4.6], [0, 0, 0]) };
  },
  lightProbe: (m, on) => {
    const scene = new Scene();
    addLight(scene, new DirectionalLight(0xffffff, 0.3), [2, 3, 4], [0, 0, 0]);
    if (on) {
      const sh = new SphericalHarmonics3().set([
        new Vector3(0.6, 0.5, 0.4),
        new Vector3(0.2, 0.1, -0.1),
        new Vector3(-0.1, 0.25, 0.3),
        new Vector3(0.15, -0.05, 0.2),
        new Vector3(0.05, 0.1, -0.05),
        new Vector3(-0.08, 0.02, 0.1),
        new Vector3(0.1, -0.1, 0.05),
        new Vector3(0.03, 0.07, -0.02),
        new Vector3(-0.05, 0.04, 0.06),
      ]);
      scene.add(new LightProbe(sh, 1.2));
    }
    const s = new Mesh(new SphereGeometry(1, 64, 32), m.phong({ color: 0xe0c0a0, specular: 0x222222 }));
    scene.add(s);
    return { scene, camera: perspective([0, 0.4, 3.4], [0, 0, 0]) };
  },
  transparentOpacity: (m, on) => {
    const scene = new Scene();
    standardLights(scene);
    const back = new Mesh(new PlaneGeometry(6, 6), m.phong({ color: 0x4466aa, map: textures.stripes() }));
    back.position.z = -1.5;
    const s = new Mesh(new SphereGeometry(1, 64, 32), m.phong({ color: 0xd08850, specular: 0x888888, shininess: 40, transparent: true, opacity: on ? 0.5 : 1 }));
    scene.add(back, s);
    return { scene, camera: perspective([0, 0.4, 3.4], [0, 0, 0]) };
  },
  dithering: (m, on) => {
    const scene = new Scene();
    addLight(scene, new AmbientLight(0x080808, 1));
    addLight(scene, new DirectionalLight(0x6070a0, 0.25), [2, 3, 4], [0, 0, 0]);
    const s = new Mesh(new SphereGeometry(1, 64, 32), m.phong({ color: 0xd0d0d0, specular: 0x101010, dithering: on }));
    scene.add(s);
    return { scene, camera: perspective([0, 0.4, 3.4], [0, 0, 0]) };
  },
  additiveBlending: (m, on) => overBackdrop(m, on ? { blending: AdditiveBlending, transparent: true, opacity: 0.7 } : { transparent: true, opacity: 0.7 }),
  premultipliedAlpha: (m, on) => overBackdrop(m, { transparent: true, opacity: 0.6, premultipliedAlpha: on }),
  alphaHash: (m, on) => overBackdrop(m, on ? { alphaHash: true, opacity: 0.6 } : { opacity: 1 }),
  wireframe: (m, on) => sphereScene(m, { wireframe: on }, [24, 12]),
  // Tone mapping (ACES, exposure 1.6): the left sphere tone-mapped, the right one toneMapped: false.
  toneMapped: (m, on) => {
    const scene = new Scene();
    everyLight(scene);
    const a = new Mesh(new SphereGeometry(0.8, 48, 24), m.phong({ color: 0xffc080, specular: 0xffffff, shininess: 30, emissive: 0x331100 }));
    const b = new Mesh(new SphereGeometry(0.8, 48, 24), m.phong({ color: 0x80c0ff, specular: 0xffffff, shininess: 30, emissive: 0x001133, toneMapped: false }));
    a.position.x = -0.9;
    b.position.x = 0.9;
    scene.add(a, b);
    return { scene, camera: perspective([0, 0.3, 4.2], [0, 0, 0]), setup: (r) => ((r.toneMapping = on ? ACESFilmicToneMapping : NoToneMapping), (r.toneMappingExposure = 1.6)) };
  },
};

function clipLocal(m: Make, on: boolean, clipIntersection: boolean): Built {
  const planes = [new Plane(new Vector3(-1, 0, 0.2).normalize(), 0.25), new Plane(new Vector3(0, -1, 0.3).normalize(), 0.2)];
  const b = sphereScene(m, { side: DoubleSide, clippingPlanes: on ? planes : [], clipIntersection });
  const floor = new Mesh(new PlaneGeometry(6, 6), m.phong({ color: 0x88aa66 }));
  floor.position.z = -1.5;
  b.scene.add(floor);
  return { ...b, setup: (r) => void (r.localClippingEnabled = true) };
}

/** One case of CASES: three's pixels and ours (and three's without the feature, when asked). */
export function citizenshipPair(args: CaseArgs): PairResult {
  const c = CASES[args.case];
  if (!c) throw new Error(`no citizenship case "${args.case}"; there are ${Object.keys(CASES).join(', ')}`);
  return kit.renderPair(renderer(SIZE, SIZE), (m, on) => c(m, on, args), args.control === true);
}

// ---------------------------------------------------------------- logarithmic depth buffer

let logDepth: WebGLRenderer | null = null;

/** A second renderer with logarithmicDepthBuffer (a context option), cached like gl.ts's. */
function logDepthRenderer(): WebGLRenderer {
  if (!logDepth) {
    const canvas = document.createElement('canvas');
    document.body.appendChild(canvas);
    logDepth = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true, alpha: false, logarithmicDepthBuffer: true });
    if (!(logDepth.getContext() instanceof WebGL2RenderingContext)) throw new Error('no WebGL2 context');
  }
  logDepth.setPixelRatio(1);
  logDepth.setSize(SIZE, SIZE, false);
  logDepth.setClearColor(0x000000, 1);
  return logDepth;
}

/**
 * Near and far quads (and two planes that cut through each other) over a depth range of
 * 0.1…1000, drawn with a logarithmic depth buffer. `mixed` says which mesh gets whose
 * material: all three's, or mixed (ours near in front of three's far, three's near in front of
 * ours far, and one of each for the intersecting pair). Emissive colours only, so that only
 * depth decides the picture.
 */
function logDepthScene(mixed: boolean): Built {
  const scene = new Scene();
  standardLights(scene);
  addLight(scene, new AmbientLight(0x606060, 1));
  // Emissive only (no diffuse, no specular): the picture depends on depth alone, not on shading.
  const mat = (ours: boolean, color: number) => (mixed && ours ? kit.oursMake : kit.threeMake).phong({ color: 0x000000, specular: 0x000000, emissive: color });
  const quad = (w: number, h: number, pos: V3, ours: boolean, color: number, rotY = 0) => {
    const q = new Mesh(new PlaneGeometry(w, h), mat(ours, color));
    q.position.fromArray(pos);
    q.rotation.y = rotY;
    scene.add(q);
    return q;
  };
  // far: left half three's, right half ours
  quad(60, 120, [-30, 0, -60], false, 0x4060a0);
  quad(60, 120, [30, 0, -60], true, 0xa06040);
  // near: left ours in front of three's far, right three's in front of ours far
  quad(1.2, 1.2, [-1.0, 0.6, -4], true, 0xe0c040);
  quad(1.2, 1.2, [1.0, 0.6, -4], false, 0x40e0c0);
  // two planes crossing at an angle, one of each: the intersection line is where depth must agree
  quad(3, 1.4, [0, -0.9, -6], false, 0xe04080, 0.6);
  quad(3, 1.4, [0, -0.9, -6], true, 0x80e040, -0.6);
  const camera = perspective([0, 0, 0], [0, 0, -1], 50, 0.1, 1000);
  return { scene, camera };
}

export function citizenshipLogDepth(): { allThree: EncodedPixels; mixed: EncodedPixels; logarithmic: boolean } {
  const r = logDepthRenderer();
  return {
    allThree: kit.renderBuilt(r, () => logDepthScene(false)),
    mixed: kit.renderBuilt(r, () => logDepthScene(true)),
    logarithmic: r.capabilities.logarithmicDepthBuffer,
  };
}

// ---------------------------------------------------------------- programs while shadowed lights change

/**
 * One scene (shadow map on, PCF) whose lights change between frames: shadow-casting
 * directional, spot and point lights added (up to 4 directional + spot and 2 point), hidden,
 * made to stop casting, shown again and removed. After each frame: the number of programs
 * the renderer holds, not counting the shadow passes' own (MeshDepthMaterial,
 * MeshDistanceMaterial), and the program each of the two materials was last drawn with; and
 * how many distinct programs each material was drawn with over all the steps.
 */
export function citizenshipProgramCounts(args: { which: 'three' | 'ours' }): { counts: Record<string, number>; drawnWith: Record<string, number[]>; distinct: number; types: string[]; material: string } {
  const r = renderer(SIZE, SIZE);
  const make = args.which === 'ours' ? kit.oursMake : kit.threeMake;
  kit.resetRenderer(r);
  r.shadowMap.enabled = true;
  r.shadowMap.type = PCFShadowMap;
  const scene = new Scene();
  addLight(scene, new AmbientLight(0x404040, 1));
  addLight(scene, new DirectionalLight(0xffffff, 0.3), [0, 3, 3], [0, 0, 0]);
  const material = make.phong({ color: 0xd08850, specular: 0x444444 });
  const floorMaterial = make.phong({ color: 0xa0b0a0 });
  const floor = new Mesh(new PlaneGeometry(8, 8), floorMaterial);
  floor.rotation.x = -Math.PI / 2;
  floor.position.y = -1;
  floor.receiveShadow = true;
  const sphere = new Mesh(new SphereGeometry(0.7, 32, 16), material);
  sphere.castShadow = sphere.receiveShadow = true;
  scene.add(floor, sphere);
  const camera = perspective([0, 3, 4.5], [0, -0.6, 0], 50);
  // WebGLProgram.type is the material's type (three sets it; @types/three does not declare it).
  const programType = (p: unknown) => (p as { type: string }).type;
  const ownPrograms = () => (r.info.programs ?? []).filter((p) => programType(p) !== 'MeshDepthMaterial' && programType(p) !== 'MeshDistanceMaterial');
  const counts: Record<string, number> = {};
  const drawnWith: Record<string, number[]> = {};
  const seen = new Set<number>();
  // The program three last drew a material with (renderer.properties: three's per-object state).
  const programOf = (m: Material) => (r.properties.get(m) as { currentProgram?: { id: number } }).currentProgram?.id ?? -1;
  const step = (name: string) => {
    scene.updateMatrixWorld(true);
    r.render(scene, camera);
    counts[name] = ownPrograms().length;
    drawnWith[name] = [programOf(material), programOf(floorMaterial)];
    drawnWith[name].forEach((id) => seen.add(id));
  };
  const shadowed = (a: ShadowArgs, pos: V3) => {
    const l = shadowLight({ ...a, mapSize: 128 });
    addLight(scene, l, pos, [0, -1, 0]);
    return l;
  };
  try {
    step('first frame');
    const d1 = shadowed({ light: 'directional', type: 'pcf' }, [2, 4, 1.5]);
    step('add a shadowed DirectionalLight');
    const s1 = shadowed({ light: 'spot', type: 'pcf' }, [1.5, 4, 1.5]);
    step('add a shadowed SpotLight');
    const p1 = shadowed({ light: 'point', type: 'pcf' }, [1, 2.6, 1]);
    step('add a shadowed PointLight');
    const d2 = shadowed({ light: 'directional', type: 'pcf' }, [-2, 4, 1]);
    const s2 = shadowed({ light: 'spot', type: 'pcf' }, [-1.5, 4, 0.5]);
    step('4 shadowed directional + spot');
    const p2 = shadowed({ light: 'point', type: 'pcf' }, [-1, 2.4, 1.2]);
    step('2 shadowed point lights');
    d1.visible = false;
    p1.visible = false;
    step('hide a directional and a point light');
    s1.castShadow = false;
    step('a spot light stops casting');
    d1.visible = p1.visible = s1.castShadow = true;
    step('all shown and casting again');
    scene.remove(d1, (d1 as DirectionalLight).target, s1, (s1 as SpotLight).target, p1);
    step('remove three lights');
    scene.remove(d2, (d2 as DirectionalLight).target, s2, (s2 as SpotLight).target, p2);
    step('remove the rest');
    return { counts, drawnWith, distinct: seen.size, types: ownPrograms().map(programType), material: material.type };
  } finally {
    kit.resetRenderer(r);
    kit.disposeScene(scene);
  }
}
