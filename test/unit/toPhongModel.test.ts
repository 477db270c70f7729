import {
  AddOperation, BackSide, BoxGeometry, Color, CubeTexture, CustomBlending, DataTexture, DoubleSide, DstAlphaFactor,
  EquirectangularReflectionMapping, Euler, FrontSide, GreaterDepth, Group, LessEqualDepth, Mesh, MeshBasicMaterial, MeshLambertMaterial, MeshNormalMaterial,
  MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, MeshToonMaterial, MixOperation, ObjectSpaceNormalMap,
  Plane, Points, PointsMaterial, ReverseSubtractEquation, RGBAFormat, Scene, ShaderMaterial, Texture, UnsignedByteType, Vector2,
  Vector3, type Material,
} from 'three';
import { describe, expect, it } from 'vitest';
import { PhongModelMaterial } from '../../src/materials/PhongModelMaterial';
import { phongParametersOf, SUPPORTED_MATERIAL_TYPES, UNREADABLE_MAP_MEAN } from '../../src/materials/convert/phongParameters';
import { dfgMean, environmentReflectance } from '../../src/materials/convert/environmentReflectance';
import {
  DIELECTRIC_F0, dielectricF0, diffuseFromMetalness, highlightEnergy, MAX_SHININESS, MIN_SHININESS, roughnessToPhong,
  shininessFromRoughness, specularFromMetalness,
} from '../../src/materials/convert/roughnessToPhong';
import { convertToPhongModel, toPhongModel } from '../../src/materials/convert/toPhongModel';

type Params = Record<string, unknown>;

const expectColor = (actual: unknown, r: number, g: number, b: number) => {
  const c = actual as Color;
  expect(c.isColor).toBe(true);
  expect([c.r, c.g, c.b].map((x) => +x.toFixed(6))).toEqual([r, g, b].map((x) => +x.toFixed(6)));
};

// ---- every base Material property, set away from its default, on each supported type ----

const planes = [new Plane(new Vector3(0, 1, 0), 2)];

function withBase<M extends Material>(m: M): M {
  Object.assign(m, {
    name: 'painted', side: DoubleSide, shadowSide: BackSide, transparent: true, opacity: 0.25, alphaTest: 0.5,
    alphaHash: true, alphaToCoverage: true, blending: CustomBlending, blendSrc: DstAlphaFactor, blendDst: DstAlphaFactor,
    blendEquation: ReverseSubtractEquation, blendAlpha: 0.5, premultipliedAlpha: true, depthTest: false, depthWrite: false,
    depthFunc: GreaterDepth, colorWrite: false, stencilWrite: true, stencilRef: 3, clippingPlanes: planes,
    clipIntersection: true, clipShadows: true, polygonOffset: true, polygonOffsetFactor: 2, polygonOffsetUnits: 3,
    dithering: true, toneMapped: false, visible: false, vertexColors: true, forceSinglePass: true,
    userData: { gltf: { extras: { tag: [1, 2] } } },
  });
  m.blendColor.setRGB(0.1, 0.2, 0.3);
  return m;
}

function expectBase(p: Params, source: Material) {
  expect(p).toMatchObject({
    name: 'painted', side: DoubleSide, shadowSide: BackSide, transparent: true, opacity: 0.25, alphaTest: 0.5,
    alphaHash: true, alphaToCoverage: true, blending: CustomBlending, blendSrc: DstAlphaFactor, blendDst: DstAlphaFactor,
    blendEquation: ReverseSubtractEquation, blendAlpha: 0.5, premultipliedAlpha: true, depthTest: false, depthWrite: false,
    depthFunc: GreaterDepth, colorWrite: false, stencilWrite: true, stencilRef: 3, clipIntersection: true,
    clipShadows: true, polygonOffset: true, polygonOffsetFactor: 2, polygonOffsetUnits: 3, dithering: true,
    toneMapped: false, visible: false, vertexColors: true, forceSinglePass: true,
  });
  expectColor(p.blendColor, 0.1, 0.2, 0.3);
  expect(p.blendColor).not.toBe(source.blendColor);
  // The same planes (the application moves them), in a new array.
  expect(p.clippingPlanes).toEqual(planes);
  expect(p.clippingPlanes).not.toBe(source.clippingPlanes);
  expect((p.clippingPlanes as Plane[])[0]).toBe(planes[0]);
  // userData: a structured clone, deep.
  expect(p.userData).toEqual({ gltf: { extras: { tag: [1, 2] } } });
  expect(p.userData).not.toBe(source.userData);
  expect((p.userData as { gltf: object }).gltf).not.toBe(source.userData.gltf);
}

const sources: Record<string, () => Material> = {
  MeshStandardMaterial: () => new MeshStandardMaterial(),
  MeshPhysicalMaterial: () => new MeshPhysicalMaterial(),
  MeshPhongMaterial: () => new MeshPhongMaterial(),
  MeshLambertMaterial: () => new MeshLambertMaterial(),
  MeshBasicMaterial: () => new MeshBasicMaterial(),
  MeshToonMaterial: () => new MeshToonMaterial(),
};

describe('phongParametersOf: base Material properties', () => {
  it('the supported list is the six types', () => {
    expect([...SUPPORTED_MATERIAL_TYPES].sort()).toEqual(Object.keys(sources).sort());
  });

  it.each(Object.keys(sources))('%s carries every base property', (type) => {
    const source = withBase(sources[type]());
    expectBase(phongParametersOf(source), source);
  });

  it.each(Object.keys(sources))('%s at its defaults leaves null parameters out and keeps three’s defaults', (type) => {
    const p = phongParametersOf(sources[type]());
    expect(p).toMatchObject({ side: FrontSide, transparent: false, opacity: 1, alphaTest: 0, depthFunc: LessEqualDepth, name: '' });
    for (const key of ['clippingPlanes', 'shadowSide', 'blendSrcAlpha', 'precision', 'map', 'normalMap', 'envMap']) expect(p).not.toHaveProperty(key);
  });
});

// ---- the surface maps, shared by Standard, Physical, Phong, Lambert and Toon ----

const tex = () => new Texture();

function withSurface<M extends MeshStandardMaterial | MeshPhongMaterial | MeshLambertMaterial | MeshToonMaterial>(m: M) {
  const maps = { map: tex(), lightMap: tex(), aoMap: tex(), emissiveMap: tex(), bumpMap: tex(), normalMap: tex(), displacementMap: tex(), alphaMap: tex() };
  Object.assign(m, maps, {
    lightMapIntensity: 2, aoMapIntensity: 0.5, emissiveIntensity: 3, bumpScale: 4, normalMapType: ObjectSpaceNormalMap,
    displacementScale: 5, displacementBias: -1, wireframe: true, wireframeLinewidth: 2, fog: false,
  });
  m.color.setRGB(0.5, 0.25, 0.125);
  m.emissive.setRGB(0.1, 0.2, 0.3);
  m.normalScale.set(2, -3);
  if ('flatShading' in m) m.flatShading = true;
  return { m, maps };
}

function expectSurface(p: Params, m: MeshStandardMaterial | MeshPhongMaterial | MeshLambertMaterial | MeshToonMaterial, maps: Record<string, Texture>) {
  for (const [key, texture] of Object.entries(maps)) expect(p[key], key).toBe(texture); // the same objects
  expect(p).toMatchObject({
    lightMapIntensity: 2, aoMapIntensity: 0.5, emissiveIntensity: 3, bumpScale: 4, normalMapType: ObjectSpaceNormalMap,
    displacementScale: 5, displacementBias: -1, wireframe: true, wireframeLinewidth: 2, fog: false,
  });
  expectColor(p.emissive, 0.1, 0.2, 0.3);
  expect(p.emissive).not.toBe(m.emissive);
  expect(p.normalScale).toEqual(new Vector2(2, -3));
  expect(p.normalScale).not.toBe(m.normalScale);
}

describe('phongParametersOf: each type', () => {
  it('MeshPhongMaterial: everything, colours cloned', () => {
    const { m, maps } = withSurface(new MeshPhongMaterial({ specular: 0x336699, shininess: 77, specularMap: tex() }));
    const p = phongParametersOf(m);
    expectSurface(p, m, maps);
    expectColor(p.color, 0.5, 0.25, 0.125);
    expect(p.color).not.toBe(m.color);
    expect((p.specular as Color).getHex()).toBe(0x336699);
    expect(p.specular).not.toBe(m.specular);
    expect(p.shininess).toBe(77);
    expect(p.specularMap).toBe(m.specularMap);
    expect(p.flatShading).toBe(true);
    expect(p).not.toHaveProperty('envMap'); // none set: no environment parameters at all
    expect(p).not.toHaveProperty('combine');
  });

  it('MeshPhongMaterial: an envMap comes with its blending, as it is', () => {
    const envMap = tex();
    const m = new MeshPhongMaterial({ envMap, combine: MixOperation, reflectivity: 0.3, refractionRatio: 0.5, envMapRotation: new Euler(0, 1, 0) });
    const p = phongParametersOf(m);
    expect(p).toMatchObject({ combine: MixOperation, reflectivity: 0.3, refractionRatio: 0.5 });
    expect(p.envMap).toBe(envMap);
    expect(p.envMapRotation).toEqual(new Euler(0, 1, 0));
    expect(p.envMapRotation).not.toBe(m.envMapRotation);
  });

  it('MeshLambertMaterial: the same maps, a black highlight, its envMap and specularMap', () => {
    const { m, maps } = withSurface(new MeshLambertMaterial({ envMap: tex(), combine: AddOperation, specularMap: tex() }));
    const p = phongParametersOf(m);
    expectSurface(p, m, maps);
    expectColor(p.color, 0.5, 0.25, 0.125);
    expectColor(p.specular, 0, 0, 0);
    expect(p.flatShading).toBe(true);
    expect(p.envMap).toBe(m.envMap);
    expect(p.specularMap).toBe(m.specularMap);
    expect(p.combine).toBe(AddOperation);
  });

  it('MeshToonMaterial: the same maps, a black highlight, no gradientMap', () => {
    const { m, maps } = withSurface(new MeshToonMaterial({ gradientMap: tex() }));
    const p = phongParametersOf(m);
    expectSurface(p, m, maps);
    expectColor(p.color, 0.5, 0.25, 0.125);
    expectColor(p.specular, 0, 0, 0);
    expect(p).not.toHaveProperty('gradientMap');
  });

  it('MeshBasicMaterial is unlit: its colour and map become the emissive ones, diffuse and specular black', () => {
    const map = tex();
    const m = new MeshBasicMaterial({ color: 0x804020, map, alphaMap: tex(), aoMap: tex(), lightMap: tex(), specularMap: tex(), wireframe: true, fog: false });
    const p = phongParametersOf(m);
    expect((p.emissive as Color).getHex()).toBe(0x804020);
    expect(p.emissive).not.toBe(m.color);
    expect(p.emissiveMap).toBe(map);
    expect(p.map).toBe(map); // kept for its alpha
    expectColor(p.color, 0, 0, 0);
    expectColor(p.specular, 0, 0, 0);
    expect(p.alphaMap).toBe(m.alphaMap);
    expect(p.specularMap).toBe(m.specularMap);
    expect(p).toMatchObject({ wireframe: true, fog: false });
    expect(p).not.toHaveProperty('aoMap');
    expect(p).not.toHaveProperty('lightMap');
  });

  // highlightEnergy at the shininess the cases below land on: 2(s + 4)/(s + 2).
  const E30 = (2 * 34) / 32; // roughness 0.5
  const E1 = (2 * 5) / 3; // roughness ≥ 0.904 (shininess clamped to 1)

  it('MeshStandardMaterial: the maps, and roughness 0.5 / metalness 0 as shininess 30, specular 0.04 grey × its energy, the colour', () => {
    const { m, maps } = withSurface(new MeshStandardMaterial({ roughness: 0.5, metalness: 0 }));
    const p = phongParametersOf(m);
    expectSurface(p, m, maps);
    expect(p.shininess).toBeCloseTo(30, 9); // α = 0.25, 2/0.0625 − 2
    expectColor(p.specular, 0.04 * E30, 0.04 * E30, 0.04 * E30); // 0.085
    expectColor(p.color, 0.5, 0.25, 0.125);
    expect(p.color).not.toBe(m.color);
    expect(p.flatShading).toBe(true);
    for (const key of ['roughness', 'metalness', 'roughnessMap', 'metalnessMap', 'envMapIntensity']) expect(p).not.toHaveProperty(key);
  });

  it('MeshStandardMaterial: a metal’s highlight has its colour and it has no diffuse; half metal is half way', () => {
    const metal = phongParametersOf(new MeshStandardMaterial({ color: new Color(1, 0.5, 0.25), metalness: 1, roughness: 1 }));
    expectColor(metal.specular, E1, 0.5 * E1, 0.25 * E1);
    expectColor(metal.color, 0, 0, 0);
    expect(metal.shininess).toBe(1);
    const half = phongParametersOf(new MeshStandardMaterial({ color: new Color(1, 0.5, 0.25), metalness: 0.5 })); // roughness 1
    expectColor(half.specular, 0.52 * E1, 0.27 * E1, 0.145 * E1); // 0.04 + (c − 0.04)/2
    expectColor(half.color, 0.5, 0.25, 0.125);
  });

  it('MeshStandardMaterial: roughness and metalness maps count by the mean of their G and B channels', () => {
    // Two texels: G = 255, 0 (mean 0.5); B = 255, 0 (mean 0.5); R and A ignored.
    const orm = new DataTexture(new Uint8Array([9, 255, 255, 255, 9, 0, 0, 255]), 2, 1, RGBAFormat, UnsignedByteType);
    const p = phongParametersOf(new MeshStandardMaterial({ color: new Color(1, 0.5, 0.25), roughness: 1, metalness: 1, roughnessMap: orm, metalnessMap: orm }));
    expect(p.shininess).toBeCloseTo(30, 9);
    expectColor(p.specular, 0.52 * E30, 0.27 * E30, 0.145 * E30);
    expectColor(p.color, 0.5, 0.25, 0.125);
  });

  it('MeshStandardMaterial: a map whose texels cannot be read counts as UNREADABLE_MAP_MEAN (0.5)', () => {
    expect(UNREADABLE_MAP_MEAN).toBe(0.5);
    const p = phongParametersOf(new MeshStandardMaterial({ roughness: 1, roughnessMap: new Texture(), metalness: 1, metalnessMap: new Texture() }));
    expect(p.shininess).toBeCloseTo(30, 9);
    expectColor(p.color, 0.5, 0.5, 0.5);
  });

  it('MeshStandardMaterial: its envMap is added, weighted by environmentReflectance(roughness, F0) × envMapIntensity', () => {
    const envMap = tex();
    const rotation = new Euler(0, 1, 0);
    const dielectric = phongParametersOf(new MeshStandardMaterial({ envMap, envMapIntensity: 2, envMapRotation: rotation, metalness: 0, roughness: 0.5 }));
    expect(dielectric.envMap).toBe(envMap);
    expect(dielectric.combine).toBe(AddOperation);
    expect(dielectric.envMapRotation).toEqual(rotation);
    expect(dielectric.envMapRotation).not.toBe(rotation);
    expect(dielectric.reflectivity).toBeCloseTo(2 * environmentReflectance(0.5, new Color(0.04, 0.04, 0.04)), 9);
    expect(dielectric.reflectivity).toBeGreaterThan(2 * 0.04); // the Fresnel rim adds to F0
    expect(dielectric.reflectivity).toBeLessThan(2 * 0.08);
    const whiteMetal = phongParametersOf(new MeshStandardMaterial({ envMap, metalness: 1, roughness: 0.5 }));
    expect(whiteMetal.reflectivity).toBeCloseTo(1, 9); // all of it
    const halfMetal = phongParametersOf(new MeshStandardMaterial({ envMap, metalness: 0.5, roughness: 0.5 }));
    // F0 = 0.52: between the dielectric's and the white metal's (0.50: a lobe this rough loses
    // more than its grazing Fresnel adds).
    expect(halfMetal.reflectivity).toBeGreaterThan(0.45);
    expect(halfMetal.reflectivity).toBeLessThan(0.55);
  });

  it('MeshPhysicalMaterial: as Standard, with F0 from ior, specularColor and specularIntensity', () => {
    const { m, maps } = withSurface(new MeshPhysicalMaterial({ roughness: 0.5, metalness: 0, clearcoat: 1, sheen: 1, transmission: 0.5 }));
    const p = phongParametersOf(m);
    expectSurface(p, m, maps);
    expectColor(p.specular, 0.04 * E30, 0.04 * E30, 0.04 * E30); // ior 1.5
    for (const key of ['clearcoat', 'sheen', 'transmission', 'ior', 'specularColor']) expect(p).not.toHaveProperty(key);
    const ior2 = phongParametersOf(new MeshPhysicalMaterial({ ior: 2, metalness: 0, roughness: 0.5 }));
    expectColor(ior2.specular, E30 / 9, E30 / 9, E30 / 9); // ((2 − 1)/(2 + 1))²
    const tinted = phongParametersOf(new MeshPhysicalMaterial({ specularColor: new Color(1, 0.5, 0), specularIntensity: 0.5, metalness: 0, roughness: 0.5 }));
    expectColor(tinted.specular, 0.02 * E30, 0.01 * E30, 0);
  });

  it.each([
    ['MeshNormalMaterial', () => new MeshNormalMaterial()],
    ['ShaderMaterial', () => new ShaderMaterial()],
    ['PointsMaterial', () => new PointsMaterial()],
  ] as const)('%s is not supported: the error names it and the supported types', (type, make) => {
    expect(() => phongParametersOf(make())).toThrow(type);
    expect(() => phongParametersOf(make())).toThrow(SUPPORTED_MATERIAL_TYPES.join(', '));
  });
});

// ---- the roughness mapping, against values computed by hand ----

describe('roughnessToPhong', () => {
  it('shininess = 2/α² − 2 with α = roughness², at points worked by hand', () => {
    expect(shininessFromRoughness(0)).toBe(1000); // α = 0: the maximum
    expect(shininessFromRoughness(0.2)).toBe(1000); // 2/0.0016 − 2 = 1248, clamped
    expect(shininessFromRoughness(0.25)).toBeCloseTo(510, 9); // α = 1/16: 2·256 − 2
    expect(shininessFromRoughness(0.5)).toBeCloseTo(30, 9); // α = 1/4: 2·16 − 2
    expect(shininessFromRoughness(Math.SQRT1_2)).toBeCloseTo(6, 9); // α = 1/2: 2·4 − 2
    expect(shininessFromRoughness(0.9)).toBeCloseTo(2 / 0.6561 - 2, 9); // 1.0483…, not clamped
    expect(shininessFromRoughness(1)).toBe(1); // 2 − 2 = 0, clamped to 1
    expect([MIN_SHININESS, MAX_SHININESS]).toEqual([1, 1000]);
  });

  it('roughness outside [0, 1] is clamped', () => {
    expect(shininessFromRoughness(-1)).toBe(1000);
    expect(shininessFromRoughness(3)).toBe(1);
  });

  it('rougher never means shinier, and strictly less shiny between the clamps', () => {
    let last = Infinity;
    for (let i = 0; i <= 100; i++) {
      const s = shininessFromRoughness(i / 100);
      expect(s).toBeLessThanOrEqual(last);
      if (s > 1 && s < 1000) expect(s).toBeLessThan(last);
      last = s;
    }
  });

  it('metal: coloured highlight, no diffuse; dielectric: 0.04 grey highlight over its colour', () => {
    const gold = new Color(1, 0.766, 0.336);
    expectColor(specularFromMetalness(gold, 1), 1, 0.766, 0.336);
    expectColor(diffuseFromMetalness(gold, 1), 0, 0, 0);
    expect(DIELECTRIC_F0).toBe(0.04);
    expectColor(specularFromMetalness(gold, 0), 0.04, 0.04, 0.04);
    expectColor(diffuseFromMetalness(gold, 0), 1, 0.766, 0.336);
    expectColor(specularFromMetalness(gold, 0.25), 0.28, 0.2215, 0.114); // 0.04 + (c − 0.04)/4
    expectColor(diffuseFromMetalness(gold, 0.25), 0.75, 0.5745, 0.252);
    expectColor(specularFromMetalness(gold, 2), 1, 0.766, 0.336); // metalness clamped
    expectColor(gold, 1, 0.766, 0.336); // input untouched
  });

  it('a given dielectric F0 is the highlight of metalness 0', () => {
    expectColor(specularFromMetalness(new Color(1, 0, 0), 0, new Color(0.1, 0.2, 0.3)), 0.1, 0.2, 0.3);
    expectColor(specularFromMetalness(new Color(1, 0, 0), 0.5, new Color(0.1, 0.2, 0.3)), 0.55, 0.1, 0.15);
  });

  it('dielectricF0 is ((ior − 1)/(ior + 1))² · specularColor, at most 1, · specularIntensity', () => {
    expectColor(dielectricF0(1.5, new Color(1, 1, 1), 1), 0.04, 0.04, 0.04);
    expectColor(dielectricF0(2, new Color(1, 1, 1), 1), 1 / 9, 1 / 9, 1 / 9);
    expectColor(dielectricF0(1.5, new Color(1, 0.5, 0), 0.5), 0.02, 0.01, 0);
    expectColor(dielectricF0(100, new Color(100, 100, 100), 0.5), 0.5, 0.5, 0.5); // 0.96·100 clamped to 1
  });

  it('roughnessToPhong bundles them: specular is the reflectance × highlightEnergy(shininess)', () => {
    const r = roughnessToPhong(0.5, 1, new Color(0.2, 0.4, 0.6));
    expect(r.shininess).toBeCloseTo(30, 9);
    expectColor(r.reflectance, 0.2, 0.4, 0.6);
    expectColor(r.specular, 0.2 * 2.125, 0.4 * 2.125, 0.6 * 2.125);
    expectColor(r.diffuse, 0, 0, 0);
  });
});

// ---- the highlight's amount and the environment's, against numerical integrals of three's BRDFs ----

/**
 * Numerical oracles, written from three's shader formulas (bsdfs.glsl.js and
 * lights_physical_pars_fragment.glsl.js), sharing no code with the converter: the albedo of a
 * BRDF for the view at cos θ = nv, integrated over the light's hemisphere on a
 * (cos θ, φ) grid, then averaged over views with weight 2·nv (as a sphere shows them).
 */
type Brdf = (nl: number, nv: number, nh: number, vh: number) => number;
function albedoAt(nv: number, brdf: Brdf, n: number): number {
  const vx = Math.sqrt(1 - nv * nv);
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const nl = (i + 0.5) / n;
    const sl = Math.sqrt(1 - nl * nl);
    for (let j = 0; j < 2 * n; j++) {
      const phi = ((j + 0.5) / (2 * n)) * 2 * Math.PI;
      const [hx, hy, hz] = [sl * Math.cos(phi) + vx, sl * Math.sin(phi), nl + nv];
      const len = Math.hypot(hx, hy, hz);
      sum += brdf(nl, nv, hz / len, (vx * hx + nv * hz) / len) * nl;
    }
  }
  return (sum * Math.PI) / (n * n); // d(cos θ) dφ = (1/n)(π/n)
}
function sphereMean(albedo: (nv: number) => number, views: number): number {
  let sum = 0;
  for (let k = 0; k < views; k++) {
    const nv = (k + 0.5) / views;
    sum += (albedo(nv) * 2 * nv) / views;
  }
  return sum;
}
const schlick = (f0: number, vh: number) => f0 + (1 - f0) * (1 - vh) ** 5;
/** three's BRDF_BlinnPhong: F · ¼ · (s/2 + 1)/π · (n·h)^s. */
const blinnPhong = (s: number, f0: number): Brdf => (_nl, _nv, nh, vh) => schlick(f0, vh) * 0.25 * ((s / 2 + 1) / Math.PI) * nh ** s;
/** three's BRDF_GGX: F · V_GGX_SmithCorrelated · D_GGX, α = roughness². */
const ggx = (roughness: number, f0: number): Brdf => (nl, nv, nh, vh) => {
  const a2 = roughness ** 4;
  const v = 0.5 / (nl * Math.sqrt(a2 + (1 - a2) * nv * nv) + nv * Math.sqrt(a2 + (1 - a2) * nl * nl));
  const d = a2 / (Math.PI * (nh * nh * (a2 - 1) + 1) ** 2);
  return schlick(f0, vh) * v * d;
};

describe('highlightEnergy: how much brighter three’s GGX is than its Blinn-Phong', () => {
  it('2(s + 4)/(s + 2), at points worked by hand', () => {
    expect(highlightEnergy(0)).toBe(4);
    expect(highlightEnergy(1)).toBeCloseTo(10 / 3, 12);
    expect(highlightEnergy(30)).toBeCloseTo(2.125, 12);
    expect(highlightEnergy(1000)).toBeCloseTo(2008 / 1002, 12);
    expect(highlightEnergy(-5)).toBe(4); // clamped to s = 0
  });

  it.each([1, 6, 30])('is the inverse of the white Blinn-Phong lobe’s mean albedo at s = %d (numerical integral)', (s) => {
    const mean = sphereMean((nv) => albedoAt(nv, blinnPhong(s, 1), 80), 32);
    expect(mean * highlightEnergy(s)).toBeCloseTo(1, 2);
    expect(Math.abs(mean * highlightEnergy(s) - 1)).toBeLessThan(0.003);
  });

  it('so a white metal, once converted, reflects what three’s compensated GGX does: all of it, at every roughness', () => {
    for (const roughness of [0.3, 0.6, 1]) {
      const { shininess, specular } = roughnessToPhong(roughness, 1, new Color(1, 1, 1));
      // Phong with Schlick F from the scaled specular colour (F = c_s + (1 − c_s)(1 − v·h)⁵, as three writes it).
      const phong = sphereMean((nv) => albedoAt(nv, blinnPhong(shininess, specular.r), 60), 24);
      // three's multiple-scattering compensation makes a white metal's direct light all of it (1 / Ess × Ess).
      // measured: 0.996, 0.996, 0.997 (Schlick's F from a c_s above 1 falls toward 1 at grazing angles)
      expect(phong, `roughness ${roughness}`).toBeGreaterThan(0.98);
      expect(phong, `roughness ${roughness}`).toBeLessThan(1.01);
    }
  });
});

describe('environmentReflectance: the environment MeshStandardMaterial reflects, as one number', () => {
  it('a white metal reflects all of it, at every roughness (multiple scattering included)', () => {
    for (const r of [0, 0.25, 0.5, 0.75, 1]) expect(environmentReflectance(r, new Color(1, 1, 1))).toBeCloseTo(1, 9);
  });

  // The grid integral needs a lobe wider than its cells: roughness 0.4 and up.
  it.each([0.4, 0.5, 0.75, 1])('a 0.04 dielectric at roughness %s: within 0.005 of the GGX integral (with three’s compensation)', (r) => {
    const white = (nv: number) => albedoAt(nv, ggx(r, 1), 60);
    const oracle = sphereMean((nv) => albedoAt(nv, ggx(r, 0.04), 60) * (1 + 0.04 * (1 / white(nv) - 1)), 24);
    const value = environmentReflectance(r, new Color(0.04, 0.04, 0.04));
    expect(Math.abs(value - oracle), `${value} vs ${oracle}`).toBeLessThan(0.005);
  });

  it.each([0.4, 0.6, 0.75, 1])('the (A, B) table at roughness %s: within 0.003 of the GGX integrals', (r) => {
    const [a, b] = dfgMean(r);
    const b0 = sphereMean((nv) => albedoAt(nv, ggx(r, 0), 60), 24); // F0 = 0: the bias B
    const a1 = sphereMean((nv) => albedoAt(nv, ggx(r, 1), 60), 24) - b0; // F0 = 1: A + B
    expect(Math.abs(a - a1), `A ${a} vs ${a1}`).toBeLessThan(0.003);
    expect(Math.abs(b - b0), `B ${b} vs ${b0}`).toBeLessThan(0.003);
  });

  it('the mirror’s (A, B), by hand: B = ∫ 2μ(1 − μ)⁵ dμ = 1/21', () => {
    const [a, b] = dfgMean(0);
    expect(b).toBeCloseTo(1 / 21, 4);
    expect(a).toBeCloseTo(20 / 21, 4);
  });

  it('a dielectric reflects less the rougher it is (roughness dims the Fresnel rim); a tint counts by its luminance', () => {
    let last = Infinity;
    for (let i = 0; i <= 10; i++) {
      const value = environmentReflectance(i / 10, new Color(0.04, 0.04, 0.04));
      expect(value).toBeLessThan(last);
      expect(value).toBeGreaterThan(0.01);
      last = value;
    }
    const red = environmentReflectance(0.5, new Color(1, 0, 0));
    const green = environmentReflectance(0.5, new Color(0, 1, 0));
    expect(green).toBeGreaterThan(red); // Rec. 709: green weighs most
    expect(environmentReflectance(0.5, new Color(0.5, 0.5, 0.5))).toBeLessThan(1);
  });
});

describe('the metallic-roughness mapping (the lecture’s alternative workflow)', () => {
  const orange = new Color(1, 0.5, 0.1);
  const convert = (metalness: number, roughness: number) => phongParametersOf(new MeshStandardMaterial({ color: orange, metalness, roughness }));
  const E = (roughness: number) => highlightEnergy(shininessFromRoughness(roughness));

  it('plastic: its colour as diffuse, a white highlight at 0.04 × the energy factor', () => {
    const p = convert(0, 0.5);
    expectColor(p.color, 1, 0.5, 0.1);
    expectColor(p.specular, 0.04 * E(0.5), 0.04 * E(0.5), 0.04 * E(0.5));
  });

  it('metal: no diffuse, a highlight of its own colour', () => {
    const p = convert(1, 0.5);
    expectColor(p.color, 0, 0, 0);
    expectColor(p.specular, E(0.5), 0.5 * E(0.5), 0.1 * E(0.5));
  });

  it('half metal: half the diffuse, a highlight half way from white 0.04 to the colour', () => {
    const p = convert(0.5, 0.5);
    expectColor(p.color, 0.5, 0.25, 0.05);
    expectColor(p.specular, 0.52 * E(0.5), 0.27 * E(0.5), 0.07 * E(0.5));
  });

  it('rough against smooth: the rough highlight is wider (lower shininess) and scaled up more, the same colour', () => {
    const smooth = convert(1, 0.3);
    const rough = convert(1, 0.95);
    expect(smooth.shininess).toBeCloseTo(2 / 0.3 ** 4 - 2, 9); // 244.9
    expect(rough.shininess).toBe(1);
    expect(E(0.3)).toBeCloseTo(2 * (2 / 0.3 ** 4 + 2) / (2 / 0.3 ** 4), 9); // ≈ 2.016
    expect(E(0.95)).toBeCloseTo(10 / 3, 12);
    const ratio = (p: Params) => (p.specular as Color).r / (p.specular as Color).g;
    expect(ratio(smooth)).toBeCloseTo(2, 9); // the colour's own hue, whatever the roughness
    expect(ratio(rough)).toBeCloseTo(2, 9);
    expect((rough.specular as Color).r).toBeGreaterThan((smooth.specular as Color).r);
  });
});

// ---- the scene's environment ----

describe('scene.environment, as the converter receives it', () => {
  const environmentTexture = () => new CubeTexture();
  function sceneWith(material: Material, environment: Texture | null) {
    const scene = new Scene();
    scene.environment = environment;
    scene.environmentIntensity = 0.5;
    scene.environmentRotation.set(0, 2, 0);
    scene.add(new Mesh(new BoxGeometry(), material));
    return scene;
  }
  const convertedOf = (scene: Scene) => (scene.children[0] as Mesh).material as PhongModelMaterial & Params;

  it('a metal reflects it: it becomes the envMap, added, × environmentIntensity, with the scene’s rotation', () => {
    const environment = environmentTexture();
    const scene = sceneWith(new MeshStandardMaterial({ metalness: 1, roughness: 0.5 }), environment);
    convertToPhongModel(scene);
    const m = convertedOf(scene);
    expect(m.envMap).toBe(environment);
    expect(m.combine).toBe(AddOperation);
    expect(m.reflectivity).toBeCloseTo(0.5, 9); // all of it × 0.5
    expect(m.envMapRotation.y).toBe(2);
    expect(m.envMapRotation).not.toBe(scene.environmentRotation);
  });

  it('a plastic is left to the renderer, which lights its diffuse by the environment (Phong cannot have both)', () => {
    const scene = sceneWith(new MeshStandardMaterial({ metalness: 0, roughness: 0.5 }), environmentTexture());
    convertToPhongModel(scene);
    expect(convertedOf(scene).envMap).toBe(null);
  });

  it('a black plastic has no diffuse to lose: it reflects the environment', () => {
    const environment = environmentTexture();
    const scene = sceneWith(new MeshStandardMaterial({ color: 0x000000, metalness: 0, roughness: 0.5 }), environment);
    convertToPhongModel(scene);
    expect(convertedOf(scene).envMap).toBe(environment);
    expect(convertedOf(scene).reflectivity).toBeCloseTo(0.5 * environmentReflectance(0.5, new Color(0.04, 0.04, 0.04)), 9);
  });

  it('only a cube map is set: not a PMREM, nor an equirectangular map; the material’s own envMap wins over the scene’s', () => {
    const pmrem = Object.assign(environmentTexture(), { isPMREMTexture: true });
    const metal = sceneWith(new MeshStandardMaterial({ metalness: 1 }), pmrem);
    convertToPhongModel(metal);
    expect(convertedOf(metal).envMap).toBe(null);
    const equirect = Object.assign(new Texture(), { mapping: EquirectangularReflectionMapping });
    const underEquirect = sceneWith(new MeshStandardMaterial({ metalness: 1 }), equirect);
    convertToPhongModel(underEquirect);
    expect(convertedOf(underEquirect).envMap).toBe(null);
    const own = environmentTexture();
    const withOwn = sceneWith(new MeshStandardMaterial({ metalness: 1, envMap: own, envMapIntensity: 2 }), environmentTexture());
    convertToPhongModel(withOwn);
    expect(convertedOf(withOwn).envMap).toBe(own);
    expect(convertedOf(withOwn).reflectivity).toBeCloseTo(2, 9);
  });

  it('a root that is not a Scene has none; options.environment gives one, to toPhongModel too', () => {
    const group = new Group();
    group.add(new Mesh(new BoxGeometry(), new MeshStandardMaterial({ metalness: 1 })));
    convertToPhongModel(group);
    expect(((group.children[0] as Mesh).material as PhongModelMaterial).envMap).toBe(null);
    const environment = environmentTexture();
    const m = toPhongModel(new MeshStandardMaterial({ metalness: 1 }), { environment: { texture: environment, intensity: 3 } });
    expect(m.envMap).toBe(environment);
    expect((m as unknown as Params).reflectivity).toBeCloseTo(3, 9);
    expect(phongParametersOf(new MeshStandardMaterial({ metalness: 1 }), { texture: environment }).reflectivity).toBeCloseTo(1, 9);
  });
});

// ---- to a PhongModelMaterial (needs PhongModelMaterial to take MeshPhongMaterial's parameters) ----

describe('toPhongModel', () => {
  it('makes a PhongModelMaterial with brdf "three" unless told, carrying the base properties', () => {
    const source = new MeshStandardMaterial({ name: 'rock', side: DoubleSide, transparent: true, opacity: 0.5, userData: { a: 1 } });
    const m = toPhongModel(source);
    expect(m).toBeInstanceOf(PhongModelMaterial);
    expect(m).toMatchObject({ name: 'rock', side: DoubleSide, transparent: true, opacity: 0.5, userData: { a: 1 } });
    expect((m as unknown as { brdf: string }).brdf).toBe('three');
    expect((toPhongModel(source, { brdf: 'classic' }) as unknown as { brdf: string }).brdf).toBe('classic');
  });

  it('disposes the source only when asked', () => {
    let disposed = 0;
    const source = new MeshPhongMaterial();
    source.addEventListener('dispose', () => disposed++);
    toPhongModel(source);
    expect(disposed).toBe(0);
    toPhongModel(source, { dispose: true });
    expect(disposed).toBe(1);
  });
});

describe('convertToPhongModel', () => {
  function tree() {
    const box = new BoxGeometry();
    const shared = new MeshStandardMaterial({ name: 'shared' });
    const a = new MeshBasicMaterial({ name: 'a' });
    const b = new MeshLambertMaterial({ name: 'b' });
    const root = new Group();
    const m1 = new Mesh(box, shared);
    const m2 = new Mesh(box, shared);
    const multi = new Mesh(box, [shared, a, a, b]);
    const inner = new Group();
    const m3 = new Mesh(box, b);
    const points = new Points(box, new PointsMaterial());
    root.add(m1, inner, points);
    inner.add(m2, multi, m3);
    return { root, shared, a, b, m1, m2, multi, m3, points };
  }

  it('converts each distinct material once and keeps sharing, in arrays too', () => {
    const t = tree();
    const pointsMaterial = t.points.material;
    expect(convertToPhongModel(t.root)).toBe(3);
    const [s, a1, a2, b1] = t.multi.material as Material[];
    for (const m of [t.m1.material, s, a1, b1]) expect(m).toBeInstanceOf(PhongModelMaterial);
    expect(t.m1.material).toBe(t.m2.material);
    expect(s).toBe(t.m1.material);
    expect(a1).toBe(a2);
    expect(b1).toBe(t.m3.material);
    expect(new Set([s, a1, b1]).size).toBe(3);
    expect((s as Material).name).toBe('shared');
    expect(t.points.material).toBe(pointsMaterial); // not a Mesh: left alone
  });

  it('a second run finds only PhongModelMaterials and converts nothing', () => {
    const t = tree();
    convertToPhongModel(t.root);
    const before = t.m1.material;
    expect(convertToPhongModel(t.root)).toBe(0);
    expect(t.m1.material).toBe(before);
  });

  it('disposes each source once when asked, and not otherwise', () => {
    const t = tree();
    const counts = new Map<Material, number>();
    for (const m of [t.shared, t.a, t.b]) m.addEventListener('dispose', () => counts.set(m, (counts.get(m) ?? 0) + 1));
    convertToPhongModel(t.root);
    expect(counts.size).toBe(0);
    const u = tree();
    for (const m of [u.shared, u.a, u.b]) m.addEventListener('dispose', () => counts.set(m, (counts.get(m) ?? 0) + 1));
    convertToPhongModel(u.root, { dispose: true });
    expect([...counts.values()]).toEqual([1, 1, 1]);
  });

  it('an unsupported material throws before any mesh is changed', () => {
    const t = tree();
    const odd = new Mesh(new BoxGeometry(), new MeshNormalMaterial());
    t.root.add(odd); // after the convertible ones, so they are converted first
    expect(() => convertToPhongModel(t.root)).toThrow('MeshNormalMaterial');
    expect(t.m1.material).toBe(t.shared);
    expect(t.multi.material).toEqual([t.shared, t.a, t.a, t.b]);
  });
});
