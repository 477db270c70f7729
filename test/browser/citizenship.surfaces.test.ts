// TextureMaterial and PatternMaterial honour fog, clipping and received shadows, as three's
// materials do. Unlit, TextureMaterial({ map: T }) (default sampler options) must draw as
// MeshBasicMaterial({ map: T }); lit (lit: true, brdf: 'three') as MeshPhongMaterial({ map: T }).
// A PatternMaterial checker with antialias 'none' draws what a NearestFilter texture of that
// checker (one texel per square) draws, so it is compared with the same three materials with
// that texture as map — the 'none' cases check it without any feature. Not to the last pixel:
// at a square's edge, floor(u·8) in the shader and the sampler's nearest texel may disagree for
// a pixel whose centre lies within rounding of the edge (a couple of pixels in 47 000 here),
// so the max is not bounded for the pattern; p99, p99.9 and the 0.1% over 24/255 are. Fog is also
// checked to the pixel on a flat-coloured pattern against three's formula (last describe).
// Clipping planes are given as properties (material.clippingPlanes = …), as with any
// THREE.Material. Scenes: test/browser/page/scenes/citizenshipSurfaces.ts.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Color, PerspectiveCamera, Vector3 } from 'three';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { expectSamePixels, P99, OVER24, type Expectation, type Pair } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

type Subject = 'texture' | 'pattern';
const SUBJECT_NAME = { texture: 'TextureMaterial', pattern: 'PatternMaterial (checker, antialias none)' } as const;
const twin = (subject: Subject, lit: boolean) => `${lit ? 'MeshPhongMaterial' : 'MeshBasicMaterial'}({ map: ${subject === 'texture' ? 'T' : 'the checker texture'} })`;
const label = (subject: Subject, lit: boolean) => `${SUBJECT_NAME[subject]}${lit ? " lit (brdf 'three')" : ' unlit'} as ${twin(subject, lit)}`;

async function surface(args: Record<string, unknown>, control: boolean): Promise<Pair> {
  return h.call<Pair>('citizenshipSurfacePair', { ...args, control });
}

const COMBOS: [Subject, boolean][] = [
  ['texture', false],
  ['texture', true],
  ['pattern', false],
  ['pattern', true],
];

// Measured: TextureMaterial's max ≤ 1/255 in every case; the pattern's p99.9 ≤ 1/255, its
// max up to 190/255 (a handful of the checker's edge pixels in 47 000, see the top), so the
// pattern's worst pixels are bounded by the p99.9 (P999) and the 0.1% over 24/255.
const TEXTURE_MAX = 2;

function surfaceCase(title: string, subject: Subject, lit: boolean, args: Record<string, unknown>, e: Expectation) {
  e = { ...e, max: subject === 'pattern' ? undefined : TEXTURE_MAX };
  it(title, async () => {
    expectSamePixels(`${subject}${lit ? ' lit' : ''} ${JSON.stringify(args)}`, await surface({ subject, lit, ...args }, e.effect !== undefined), e);
  });
}

describe('without any feature (the premise of the comparisons below)', () => {
  for (const [subject, lit] of COMBOS) surfaceCase(`${label(subject, lit)}`, subject, lit, { feature: 'none' }, {});
});

describe('fog (material.fog left at its default)', () => {
  for (const [subject, lit] of COMBOS) {
    surfaceCase(`THREE.Fog: ${label(subject, lit)}`, subject, lit, { feature: 'fog' }, { effect: { over: 8, fraction: 0.2 } });
    surfaceCase(`THREE.FogExp2: ${label(subject, lit)}`, subject, lit, { feature: 'fogExp2' }, { effect: { over: 8, fraction: 0.2 } });
  }
});

describe('clipping', () => {
  for (const [subject, lit] of COMBOS) {
    surfaceCase(`renderer.clippingPlanes: ${label(subject, lit)}`, subject, lit, { feature: 'clipGlobal' }, { effect: { over: 8, fraction: 0.05 } });
    surfaceCase(`material.clippingPlanes, clipIntersection false: ${label(subject, lit)}`, subject, lit, { feature: 'clipLocal' }, { effect: { over: 8, fraction: 0.05 } });
  }
  surfaceCase(`material.clippingPlanes, clipIntersection true: ${label('texture', false)}`, 'texture', false, { feature: 'clipLocalIntersection' }, { effect: { over: 8, fraction: 0.02 } });
  surfaceCase(`material.clippingPlanes, clipIntersection true: ${label('pattern', true)}`, 'pattern', true, { feature: 'clipLocalIntersection' }, { effect: { over: 8, fraction: 0.02 } });
});

describe('received shadows (the floor receives a sphere’s shadow)', () => {
  const typeName = { basic: 'BasicShadowMap', pcf: 'PCFShadowMap', vsm: 'VSMShadowMap' } as const;
  for (const subject of ['texture', 'pattern'] as const) {
    for (const shadowType of ['basic', 'pcf', 'vsm'] as const) {
      surfaceCase(`DirectionalLight, ${typeName[shadowType]}: ${label(subject, true)}`, subject, true, { feature: 'shadow', shadowType }, { effect: { over: 8, fraction: 0.01 } });
    }
  }
  surfaceCase(`SpotLight, PCFShadowMap: ${label('texture', true)}`, 'texture', true, { feature: 'shadow', shadowType: 'pcf', shadowLight: 'spot' }, { effect: { over: 8, fraction: 0.01 } });
  surfaceCase(`PointLight, PCFShadowMap: ${label('pattern', true)}`, 'pattern', true, { feature: 'shadow', shadowType: 'pcf', shadowLight: 'point' }, { effect: { over: 8, fraction: 0.01 } });
  // MeshBasicMaterial receives no shadows: neither may the unlit materials.
  for (const subject of ['texture', 'pattern'] as const) {
    surfaceCase(`unlit, no shadow received (as MeshBasicMaterial): ${label(subject, false)}`, subject, false, { feature: 'shadow', shadowType: 'pcf' }, {});
  }
});

// ---- a flat-coloured PatternMaterial under fog, against three's fog formula applied here

const CAMERA = { position: [0, 2.2, 4] as [number, number, number], target: [0, -1, -4] as [number, number, number], fov: 55 };
const FLOOR = { y: -1, half: 14 };

/**
 * The fog factor of every pixel from the camera: the view depth (−z in view space, three's
 * vFogDepth) of the point of the floor the pixel centre sees; NaN off the floor.
 */
function viewDepths(size: number): Float64Array {
  const camera = new PerspectiveCamera(CAMERA.fov, 1, 0.1, 60);
  camera.position.fromArray(CAMERA.position);
  camera.lookAt(...CAMERA.target);
  camera.updateMatrixWorld(true);
  camera.updateProjectionMatrix();
  const depth = new Float64Array(size * size).fill(NaN);
  const near = new Vector3();
  const far = new Vector3();
  for (let row = 0; row < size; row++) {
    for (let x = 0; x < size; x++) {
      const nx = ((x + 0.5) / size) * 2 - 1;
      const ny = 1 - ((row + 0.5) / size) * 2;
      near.set(nx, ny, -1).unproject(camera);
      far.set(nx, ny, 1).unproject(camera);
      const dir = far.sub(near);
      const t = (FLOOR.y - near.y) / dir.y;
      if (!(t > 0)) continue;
      const p = near.clone().addScaledVector(dir, t);
      if (Math.abs(p.x) > FLOOR.half || Math.abs(p.z) > FLOOR.half) continue;
      depth[row * size + x] = -p.applyMatrix4(camera.matrixWorldInverse).z;
    }
  }
  return depth;
}

const smoothstep = (a: number, b: number, x: number) => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};

describe('a flat-coloured PatternMaterial (color1 = color2) under fog, against three’s fog formula computed here', () => {
  const fogs = [
    { kind: 'linear', near: 3, far: 14 },
    { kind: 'exp2', density: 0.11 },
  ] as const;
  for (const lit of [false, true]) {
    for (const fog of fogs) {
      it(`${fog.kind === 'linear' ? 'THREE.Fog' : 'THREE.FogExp2'}, ${lit ? "lit (brdf 'three')" : 'unlit'}: fogged = mix(unfogged, fog colour, factor)`, async () => {
        const color = 0xc06030;
        const fogColor = 0x80a0c0;
        const out = await h.call<{ fogged: EncodedPixels; clear: EncodedPixels }>('citizenshipFlatPatternFog', { color, fogColor, fog, camera: CAMERA, floorY: FLOOR.y, floorHalf: FLOOR.half, lit });
        const fogged = decodePixels(out.fogged);
        const clear = decodePixels(out.clear);
        const size = fogged.width;
        const depth = viewDepths(size);
        // three mixes in the output colour space (fog_fragment comes after colorspace_fragment),
        // with the fog colour in that space: for the canvas, the sRGB bytes of fogColor.
        const fogSRGB = new Color(fogColor).getRGB(new Color(), 'srgb');
        const fc = [fogSRGB.r, fogSRGB.g, fogSRGB.b];
        const diffs: number[] = [];
        let maxFactor = 0;
        for (let k = 0; k < size * size; k++) {
          const d = depth[k];
          if (Number.isNaN(d)) continue;
          // the renders must agree that the floor is here (its edge pixels may go either way)
          if (clear.data[k * 4] === 0 && clear.data[k * 4 + 1] === 0 && clear.data[k * 4 + 2] === 0) continue;
          const f = fog.kind === 'linear' ? smoothstep(fog.near, fog.far, d) : 1 - Math.exp(-fog.density * fog.density * d * d);
          maxFactor = Math.max(maxFactor, f);
          let m = 0;
          for (let ch = 0; ch < 3; ch++) {
            const expected = 255 * (clear.data[k * 4 + ch] / 255 + (fc[ch] - clear.data[k * 4 + ch] / 255) * f);
            m = Math.max(m, Math.abs(fogged.data[k * 4 + ch] - expected));
          }
          diffs.push(Math.ceil(m - 0.5)); // the render rounds to a byte: within ½ is exact
        }
        diffs.sort((a, b) => a - b);
        const p99 = diffs[Math.floor(0.99 * (diffs.length - 1))];
        const max = diffs[diffs.length - 1];
        const over24 = diffs.filter((v) => v > 24).length / diffs.length;
        console.log(`[citizenship] flat pattern fog ${fog.kind}${lit ? ' lit' : ''}: p99 ${p99}/255, >24/255 ${(over24 * 100).toFixed(3)}%, max ${max}/255 over ${diffs.length} floor pixels; largest fog factor ${maxFactor.toFixed(3)}`);
        expect(diffs.length, 'the floor covers much of the frame').toBeGreaterThan(0.3 * size * size);
        expect(maxFactor, 'the fog is thick somewhere').toBeGreaterThan(0.5);
        expect(p99, `p99 ≤ ${P99}`).toBeLessThanOrEqual(P99);
        expect(over24).toBeLessThanOrEqual(OVER24);
        // measured: max 1/255 in all four (the render rounds; three's formula is exact)
        expect(max, 'max ≤ 2/255').toBeLessThanOrEqual(2);
      });
    }
  }
});
