// PhongModelMaterial({ brdf: 'three', ...P }) draws the pixels of MeshPhongMaterial(P), for
// MeshPhongMaterial's parameters and the base Material's, in three's scenes: fog, clipping,
// received shadows of every light kind under every shadow-map type, every map, sides,
// colours per vertex and per instance, light probes, transparency, dithering, tone mapping
// and a logarithmic depth buffer. Each case renders one scene twice (three's material, then
// ours; test/browser/page/scenes/citizenship.ts) and compares the two pictures.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { expectSamePixels, type Expectation, type Pair } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

async function pair(args: Record<string, unknown>, withControl: boolean): Promise<Pair> {
  return h.call<Pair>('citizenshipPair', { ...args, control: withControl });
}

/** One `it` per case: the case name in the page, the expectation. */
function cases(list: [title: string, name: string, e: Expectation][]) {
  for (const [title, name, e] of list) {
    it(title, async () => {
      expectSamePixels(name, await pair({ case: name }, e.effect !== undefined), { max: PHONG_MAX, ...e });
    });
  }
}

// Every case bounds the worst pixel. Measured: max ≤ 1/255 in all 49 cases, the hard-edged ones
// too (clipping, shadows, alpha test and hash, wireframe): both materials run three's own
// chunks for those features, so their edges fall on the same pixels.
const PHONG_MAX = 2;
const tight = (effect?: Expectation['effect']): Expectation => ({ max: PHONG_MAX, effect });
const changes = (fraction = 0.02, over = 8) => ({ over, fraction });

describe('plain parameters', () => {
  cases([
    ['colour, emissive (× intensity), specular, shininess under ambient, hemisphere, directional, point and spot lights', 'plain', tight()],
    ['an ArrayCamera of two sub-cameras seeing the scene from two sides (each its own view-space lights within one render)', 'arrayCamera', tight()],
    ['scene.environment (with environmentRotation) and no envMap: three 0.187 reflects it in MeshPhongMaterial (combine Mix, reflectivity 0.5)', 'sceneEnvironment', tight(changes(0.1))],
  ]);
});

describe('fog', () => {
  cases([
    ['THREE.Fog (linear), material.fog default true', 'fogLinear', tight(changes(0.1))],
    ['THREE.FogExp2, material.fog default true', 'fogExp2', tight(changes(0.1))],
    ['fog: false on every material: the scene’s fog does not apply', 'fogOff', tight(changes(0.1))],
  ]);
});

describe('clipping', () => {
  cases([
    ['renderer.clippingPlanes (global, two planes)', 'clipGlobal', { effect: changes(0.05) }],
    ['material.clippingPlanes, clipIntersection false (union: clipped by either plane)', 'clipLocalUnion', { effect: changes(0.05) }],
    ['material.clippingPlanes, clipIntersection true (clipped where both planes clip)', 'clipLocalIntersection', { effect: changes(0.02) }],
    ['clipShadows: the clipped caster’s shadow is clipped too', 'clipShadows', { effect: changes(0.01) }],
  ]);
});

describe('received shadows', () => {
  // Shadow parameters varied across the cases: intensity, bias, normalBias, radius, blurSamples.
  const params: Record<string, Record<string, Record<string, number>>> = {
    directional: { basic: {}, pcf: { intensity: 0.5, bias: -0.0005, normalBias: 0.02, radius: 3 }, vsm: { radius: 4, blurSamples: 8 } },
    spot: { basic: { bias: -0.001 }, pcf: {}, vsm: { intensity: 0.5, radius: 6, bias: -0.0005 } },
    point: { basic: { normalBias: 0.02, intensity: 0.7 }, pcf: { radius: 2, bias: -0.002 }, vsm: {} },
  };
  const typeName = { basic: 'BasicShadowMap', pcf: 'PCFShadowMap', vsm: 'VSMShadowMap' } as const;
  const lightName = { directional: 'DirectionalLight', spot: 'SpotLight', point: 'PointLight' } as const;
  for (const light of ['directional', 'spot', 'point'] as const) {
    for (const type of ['basic', 'pcf', 'vsm'] as const) {
      const p = params[light][type];
      const shown = Object.entries(p)
        .map(([k, v]) => `${k} ${v}`)
        .join(', ');
      // three has no VSM for point lights (it warns and draws the light unshadowed): compare anyway.
      const unsupported = light === 'point' && type === 'vsm';
      it(`${lightName[light]} under ${typeName[type]}${shown ? ` (shadow ${shown})` : ''}${unsupported ? ' — three: not supported, compared anyway' : ''}`, async () => {
        const args = { case: 'shadow', light, type, ...p };
        expectSamePixels(`shadow ${light} ${type}`, await pair(args, !unsupported), unsupported ? { max: PHONG_MAX } : { max: PHONG_MAX, effect: changes(0.02) });
      });
    }
  }
});

describe('maps', () => {
  cases([
    ['map with offset, repeat, rotation and centre (× colour)', 'map', tight(changes(0.2))],
    ['normalMap, TangentSpaceNormalMap, normalScale (0.8, −0.6)', 'normalMapTangent', tight(changes(0.1))],
    ['normalMap, ObjectSpaceNormalMap (on a rotated sphere)', 'normalMapObject', tight(changes(0.1))],
    ['bumpMap, bumpScale 12', 'bumpMap', tight(changes(0.1))],
    ['alphaMap + transparent, over a backdrop', 'alphaMapTransparent', tight(changes(0.1))],
    ['alphaTest 0.5 on the map’s alpha (DoubleSide)', 'alphaTest', { effect: changes(0.1) }],
    ['alphaTest 0.55 on an alphaMap', 'alphaTestAlphaMap', { effect: changes(0.1) }],
    ['emissiveMap × emissive × emissiveIntensity', 'emissiveMap', tight(changes(0.1))],
    ['specularMap', 'specularMap', tight(changes(0.02))],
    ['aoMap, aoMapIntensity 0.85 (ambient and hemisphere light)', 'aoMap', tight(changes(0.1))],
    ['lightMap, lightMapIntensity 1.5', 'lightMap', tight(changes(0.1))],
    ['envMap (a CubeTexture of DataTextures), combine MultiplyOperation', 'envMapMultiply', tight(changes(0.1))],
    ['envMap, combine MixOperation, reflectivity 0.6, envMapRotation (and envMapIntensity 0.7, which three 0.187’s Phong shader sets but does not use)', 'envMapMix', tight(changes(0.1))],
    ['envMap, combine AddOperation, reflectivity 0.4', 'envMapAdd', tight(changes(0.1))],
    ['envMap with CubeRefractionMapping, refractionRatio 0.9', 'envMapRefraction', tight(changes(0.1))],
    ['displacementMap (scale, bias), the displaced shadow on a floor', 'displacementMap', { effect: changes(0.05) }],
  ]);
});

describe('geometry, sides, colours, light probes, blending and output', () => {
  cases([
    ['flatShading', 'flatShading', tight(changes(0.05))],
    ['side DoubleSide, seen from behind (a plane and an open half cylinder)', 'doubleSideFromBehind', tight(changes(0.05))],
    ['side BackSide, seen from behind', 'backSideFromBehind', tight(changes(0.05))],
    ['vertexColors', 'vertexColors', tight(changes(0.1))],
    ['an InstancedMesh with instanceColor', 'instanceColor', tight(changes(0.1))],
    ['a LightProbe with spherical harmonics set by hand', 'lightProbe', tight(changes(0.1))],
    ['transparent with opacity 0.5 over a backdrop of the same material kind', 'transparentOpacity', tight(changes(0.1))],
    ['dithering', 'dithering', tight(changes(0.1, 0))],
    ['blending AdditiveBlending (transparent, opacity 0.7) over a backdrop', 'additiveBlending', tight(changes(0.1))],
    ['premultipliedAlpha (transparent, opacity 0.6) over a backdrop', 'premultipliedAlpha', tight()],
    ['alphaHash (opacity 0.6) over a backdrop', 'alphaHash', { effect: changes(0.1) }],
    ['wireframe', 'wireframe', { effect: changes(0.1), coverage: 0.1 }],
    ['toneMapped (default true, and false on one sphere) under ACESFilmicToneMapping', 'toneMapped', tight(changes(0.1))],
  ]);
});

describe('logarithmicDepthBuffer', () => {
  it('ours and three’s meshes in front of each other (and cutting through each other) draw as the all-three scene', async () => {
    const out = await h.call<{ allThree: EncodedPixels; mixed: EncodedPixels; logarithmic: boolean }>('citizenshipLogDepth');
    expect(out.logarithmic, 'the renderer has a logarithmic depth buffer').toBe(true);
    expectSamePixels('logarithmicDepthBuffer', { three: out.allThree, ours: out.mixed }, { max: PHONG_MAX, coverage: 0.9 });
  });
});
