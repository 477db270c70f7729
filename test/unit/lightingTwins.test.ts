import { describe, expect, it } from 'vitest';
import { blinnSpecular, distanceAttenuation, hemisphereIrradiance, lambert, phongColor, phongLight, phongSpecular, phongTerms, spotAttenuation, NO_SPOT } from '../../src/reference/lighting/index';
// The runtime's packing (what the twins' inputs are made from), judged by three's formulas written out here.
import { BLACK_LIGHT, inverseCutoff, packLights, spotScaleOffset, writeLightTexels } from '../../src/materials/lighting/packLights';
import { normalize, smoothstep, type Vec3 } from '../../src/reference/vec3';

const n: Vec3 = [0, 0, 1];

describe('lighting twins', () => {
  it('lambert clamps n·l at zero', () => {
    expect(lambert(n, normalize([0, 1, 1]))).toBeCloseTo(Math.SQRT1_2);
    expect(lambert(n, [0, 0, -1])).toBe(0);
  });

  it('Phong (e·r)^p and Blinn (n·h)^p peak at the mirror direction and vanish behind the surface', () => {
    const l = normalize([1, 0, 1]);
    const mirror = normalize([-1, 0, 1]);
    expect(phongSpecular(n, l, mirror, 50)).toBeCloseTo(1);
    expect(blinnSpecular(n, l, mirror, 50)).toBeCloseTo(1);
    const off = normalize([-1, 0.3, 1]);
    expect(phongSpecular(n, l, off, 50)).toBeLessThan(blinnSpecular(n, l, off, 50));
    expect(phongSpecular(n, [0, 0, -1], [0, 0, 1], 10)).toBe(0);
    expect(blinnSpecular(n, normalize([0, 1, -0.01]), [0, 0, 1], 1)).toBe(0);
  });

  it('0^0 is 1 and l = -e gives no NaN', () => {
    expect(blinnSpecular(n, [0, 0, 1], [0, 0, 1], 0)).toBe(1);
    expect(Number.isNaN(blinnSpecular(n, [1, 0, 0], [-1, 0, 0], 8))).toBe(false);
  });

  it("distanceAttenuation is three.js's getDistanceAttenuation", () => {
    const three = (d: number, cutoff: number, decay: number) => {
      let f = 1 / Math.max(Math.pow(d, decay), 0.01);
      if (cutoff > 0) f *= Math.pow(Math.min(Math.max(1 - Math.pow(d / cutoff, 4), 0), 1), 2);
      return f;
    };
    for (const [d, c, k] of [[1, 0, 2], [2.5, 0, 1], [2, 3, 2], [3.5, 3, 2], [0.01, 0, 2], [4, 10, 0]]) {
      expect(distanceAttenuation(d, inverseCutoff(c), k)).toBeCloseTo(three(d, c, k), 12);
    }
  });

  it("spotAttenuation is three's smoothstep(coneCos, penumbraCos, cos), and 1 everywhere for a non-spot", () => {
    const cone = Math.cos(0.5);
    const inner = Math.cos(0.3);
    const [a, b] = spotScaleOffset(cone, inner);
    for (const angle of [0.6, 0.5, 0.45, 0.4, 0.35, 0.3, 0.2]) {
      const c = Math.cos(angle);
      expect(spotAttenuation(c, a, b)).toBeCloseTo(smoothstep(cone, inner, c), 12);
      expect(spotAttenuation(c, ...NO_SPOT)).toBe(1);
    }
    expect(spotAttenuation(Math.cos(0.6), a, b)).toBe(0);
    expect(spotAttenuation(Math.cos(0.2), a, b)).toBe(1);
  });

  it('hemisphereIrradiance is sky straight up, ground straight down, the mean sideways', () => {
    const sky: Vec3 = [0, 0, 1];
    const ground: Vec3 = [1, 0, 0];
    expect(hemisphereIrradiance([0, 1, 0], [0, 1, 0], sky, ground)).toEqual(sky);
    expect(hemisphereIrradiance([0, -1, 0], [0, 1, 0], sky, ground)).toEqual(ground);
    expect(hemisphereIrradiance([1, 0, 0], [0, 1, 0], sky, ground)).toEqual([0.5, 0, 0.5]);
  });

  it('the model: the surface colour scales diffuse and ambient, not emissive or specular', () => {
    const s = { emissive: [0.1, 0, 0] as Vec3, ambient: [0.5, 0.5, 0.5] as Vec3, diffuse: [1, 1, 1] as Vec3, specular: [1, 1, 1] as Vec3, shininess: 10 };
    const sums = phongLight({ ambient: [0.4, 0.4, 0.4], diffuse: [0, 0, 0], specular: [0, 0, 0] }, n, [0, 0, 1], [0, 0, 1], [1, 1, 1], s.shininess, { specularModel: 'blinn', twoSided: false });
    const t = phongTerms(s, sums);
    // scaled = ambient 0.5·0.4 + diffuse 1; add = emissive + specular 1
    expect(phongColor(t, [0, 0, 0])).toEqual([1.1, 1, 1]);
    expect(phongColor(t, [1, 0, 0])[0]).toBeCloseTo(2.3);
  });

  it('two-sided turns the normal towards the light for diffuse and specular', () => {
    const s = { emissive: [0, 0, 0] as Vec3, ambient: [0, 0, 0] as Vec3, diffuse: [1, 1, 1] as Vec3, specular: [1, 1, 1] as Vec3, shininess: 10 };
    const behind: Vec3 = [0, 0, -1];
    const none = { ambient: [0, 0, 0] as Vec3, diffuse: [0, 0, 0] as Vec3, specular: [0, 0, 0] as Vec3 };
    const one = phongTerms(s, phongLight(none, n, behind, behind, [1, 1, 1], s.shininess, { specularModel: 'phong', twoSided: false }));
    const two = phongTerms(s, phongLight(none, n, behind, behind, [1, 1, 1], s.shininess, { specularModel: 'phong', twoSided: true }));
    expect(phongColor(one, [1, 1, 1])).toEqual([0, 0, 0]);
    expect(phongColor(two, [1, 1, 1])[0]).toBeCloseTo(2);
  });
});

describe('packed lights', () => {
  it('folded hemisphere lights equal the sum of each light’s mix(ground, sky, 0.5·n·up + 0.5)', async () => {
    const { hemisphereAmbient, hemisphereIrradiance } = await import('../../src/reference/lighting/index');
    const hemis = [
      { direction: normalize([0.2, 1, 0.1]), skyColor: [0.4, 0.5, 0.9] as Vec3, groundColor: [0.3, 0.2, 0.1] as Vec3 },
      { direction: normalize([1, -0.5, 0.3]), skyColor: [0.1, 0.8, 0.2] as Vec3, groundColor: [0, 0, 0.4] as Vec3 },
    ];
    const packed = packLights({ ambient: [0.05, 0.05, 0.05], hemisphere: hemis, directional: [], point: [], spot: [] });
    for (const nn of [[0, 1, 0], [1, 0, 0], [0.3, -0.8, 0.5], [0, 0, -1]] as Vec3[]) {
      const n = normalize(nn);
      const sum = hemis.reduce<Vec3>((acc, h) => {
        const c = hemisphereIrradiance(n, h.direction, h.skyColor, h.groundColor);
        return [acc[0] + c[0], acc[1] + c[1], acc[2] + c[2]];
      }, [0.05, 0.05, 0.05]);
      const folded = hemisphereAmbient(n, packed.ambient, packed.hemisphereGradient);
      for (let i = 0; i < 3; i++) expect(folded[i]).toBeCloseTo(sum[i], 12);
    }
  });

  it('the black light in row 0 (no lights) adds exactly nothing, whatever the options', async () => {
    const { phongPackedLight } = await import('../../src/reference/lighting/index');
    const sums = { ambient: [0.1, 0.2, 0.3] as Vec3, diffuse: [0.4, 0.5, 0.6] as Vec3, specular: [0.7, 0.8, 0.9] as Vec3 };
    for (const p of [[0, 0, 0], [0.3, -2, -5], [0, 0, 1]] as Vec3[])
      for (const n of [[0, 0, 1], normalize([1, -1, 0.2]), [0, 0, -1]] as Vec3[])
        for (const specularModel of ['blinn', 'phong'] as const)
          for (const twoSided of [false, true]) {
            const out = phongPackedLight(sums, BLACK_LIGHT, p, n, normalize([0.2, 0.1, 1]), 30, { specularModel, twoSided });
            expect(out).toEqual(sums);
          }
  });

  it('a shaped light adds what the packed light adds, for every kind, decay class and cut-off (the twins of the two GLSL forms)', async () => {
    const { lightShape, phongPackedLight, phongShapedLight } = await import('../../src/reference/lighting/index');
    const { lights } = packLights({
      ambient: [0, 0, 0],
      hemisphere: [],
      directional: [{ direction: [0.3, 1, 0.5], color: [1, 0.8, 0.6] }],
      point: [0, 1, 2, 1.5].flatMap((decay) => [0, 6].map((distance) => ({ position: [1, 2, 1.5] as Vec3, color: [0.9, 1, 1.1] as Vec3, distance, decay }))),
      spot: [0, 2, 0.7].flatMap((decay) => [0, 5].map((distance) => ({ position: [-1, 1.5, 2] as Vec3, direction: [0.4, -0.6, -0.7] as Vec3, color: [2, 2, 1] as Vec3, distance, decay, coneCos: 0.8, penumbraCos: 0.9 }))),
    });
    expect(new Set(lights.map(lightShape)).size, 'every shape once').toBe(lights.length);
    const sums = { ambient: [0, 0, 0] as Vec3, diffuse: [0.1, 0.1, 0.1] as Vec3, specular: [0, 0, 0] as Vec3 };
    for (const L of lights)
      for (const p of [[0, 0, 0], [0.2, 0.4, -0.3], [0.5, 1.2, 0.8]] as Vec3[])
        for (const specularModel of ['blinn', 'phong'] as const) {
          const args = [p, normalize([0.2, 0.9, 0.3]), normalize([0.1, 0.3, 1]), 30, { specularModel, twoSided: false }] as const;
          const shaped = phongShapedLight(sums, lightShape(L), L, ...args);
          const packed = phongPackedLight(sums, L, ...args);
          for (const k of ['diffuse', 'specular'] as const) for (let i = 0; i < 3; i++) expect(shaped[k][i]).toBeCloseTo(packed[k][i], 9);
        }
  });

  it('writeLightTexels writes four texels a light (the last the shadow slot), and the black light when there is none', () => {
    const out = new Float32Array(32).fill(7);
    expect(writeLightTexels([], out, 6)).toBe(0);
    expect(Array.from(out.subarray(0, 16))).toEqual([...BLACK_LIGHT.position, ...BLACK_LIGHT.colorCutoff, ...BLACK_LIGHT.spot, 6, 0, 0, 0]);
    const { lights } = packLights({ ambient: [0, 0, 0], hemisphere: [], directional: [{ direction: [0, 2, 0], color: [1, 2, 3], shadowSlot: 2 }], point: [{ position: [4, 5, 6], color: [1, 1, 1], distance: 8, decay: 2 }], spot: [] });
    expect(writeLightTexels([...lights, ...lights], out, 6)).toBe(2);
    // a unit direction with w −1 and shadow slot 2; a position with w = decay and a = 1/distance, no shadow; both without a cone
    expect(Array.from(out)).toEqual([0, 1, 0, -1, 1, 2, 3, 0, 0, 0, 0, 1, 2, 0, 0, 0, 4, 5, 6, 2, 1, 1, 1, 0.125, 0, 0, 0, 1, 6, 0, 0, 0]);
  });
});

describe('the twins of the probe, the BRDF factors and the light texture', () => {
  it("the probes folded into ambient + gradient·n + probeIrradiance(n) are three's SphericalHarmonics3.getIrradianceAt, in any lighting space", async () => {
    const { LightProbe, Matrix3, Matrix4, SphericalHarmonics3, Vector3 } = await import('three');
    const { probeIrradiance } = await import('../../src/reference/lighting/index');
    const { foldProbes, probeCoefficients } = await import('../../src/materials/lighting/probeFold');
    const sh = new SphericalHarmonics3();
    sh.coefficients.forEach((c, i) => c.set(0.1 * i, 0.3 - 0.05 * i, Math.sin(i)));
    const probe = new LightProbe(sh, 0.8);
    // view → world: the rotation of a camera's matrixWorld; world space: identity
    const rotation = new Matrix3().setFromMatrix4(new Matrix4().makeRotationFromQuaternion(new (await import('three')).Quaternion().setFromAxisAngle(new Vector3(1, 2, 3).normalize(), 0.9)));
    for (const toWorld of [new Matrix3(), rotation]) {
      const f = foldProbes(probeCoefficients([probe]), toWorld);
      for (const nn of [[0, 1, 0], [1, 0, 0], [0.3, -0.8, 0.5], [0, 0, -1]] as Vec3[]) {
        const n = normalize(nn);
        const world = new Vector3(...n).applyMatrix3(toWorld);
        const three = sh.getIrradianceAt(world, new Vector3()).multiplyScalar(0.8);
        const quad = probeIrradiance(n, f.quadratic);
        const g = f.gradient;
        for (let i = 0; i < 3; i++) {
          const ours = f.ambient[i] + g[i] * n[0] + g[3 + i] * n[1] + g[6 + i] * n[2] + quad[i];
          expect(ours).toBeCloseTo([three.x, three.y, three.z][i], 10);
        }
      }
    }
  });

  it("diffuseBrdf and specularBrdf: the lecture's c_d and Σ·c_s; three's c_d/π and Σ (c_s inside)", async () => {
    const { diffuseBrdf, specularBrdf } = await import('../../src/reference/lighting/index');
    expect(diffuseBrdf([0.5, 1, 0], 'classic')).toEqual([0.5, 1, 0]);
    expect(diffuseBrdf([Math.PI, 0, 0], 'three')[0]).toBeCloseTo(1, 15);
    expect(specularBrdf([0.5, 1, 2], [0.5, 0.5, 1], 'classic')).toEqual([0.25, 0.5, 2]);
    expect(specularBrdf([0.5, 1, 2], [0.5, 0.5, 1], 'three')).toEqual([0.5, 1, 2]);
  });

  it('phongLightSlot reads a light from the texels writeLightTexels writes, times its shadow factor', async () => {
    const { phongLightSlot, phongPackedLight } = await import('../../src/reference/lighting/index');
    const { lights } = packLights({ ambient: [0, 0, 0], hemisphere: [], directional: [{ direction: [0, 1, 1], color: [1, 0.5, 0.2], shadowSlot: 1 }], point: [{ position: [1, 2, 3], color: [1, 1, 1], distance: 8, decay: 2 }], spot: [] });
    const texels = new Float32Array(32);
    writeLightTexels(lights, texels, 6);
    const sums = { ambient: [0, 0, 0] as Vec3, diffuse: [0, 0, 0] as Vec3, specular: [0, 0, 0] as Vec3 };
    const args = [[0.1, 0.2, 0.3], normalize([0.2, 0.4, 1]), normalize([0, 0, 1]), 20, { specularModel: 'blinn', twoSided: false }] as const;
    for (let i = 0; i < 2; i++) {
      const direct = phongPackedLight(sums, lights[i], ...args);
      const slot = phongLightSlot(sums, texels, i, ...args);
      for (let c = 0; c < 3; c++) expect(slot.diffuse[c]).toBeCloseTo(direct.diffuse[c], 6); // texels are float32
    }
    const half = phongLightSlot(sums, texels, 0, ...args, (slot) => (slot === 1 ? 0.5 : 1));
    expect(half.diffuse[0]).toBeCloseTo(0.5 * phongPackedLight(sums, lights[0], ...args).diffuse[0], 6);
  });
});
