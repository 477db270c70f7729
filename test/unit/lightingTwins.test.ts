import { describe, expect, it } from 'vitest';
import { blinnSpecular, distanceAttenuation, hemisphereIrradiance, lambert, lambertTwoSided, phongColor, phongLight, phongSpecular, phongTerms, spotAttenuation, inverseCutoff, spotScaleOffset, NO_SPOT } from '../../src/reference/lighting/index';
import { normalize, smoothstep, type Vec3 } from '../../src/reference/vec3';

const n: Vec3 = [0, 0, 1];

describe('lighting twins', () => {
  it('lambert clamps n·l at zero; the two-sided form is |n·l|', () => {
    expect(lambert(n, normalize([0, 1, 1]))).toBeCloseTo(Math.SQRT1_2);
    expect(lambert(n, [0, 0, -1])).toBe(0);
    expect(lambertTwoSided(n, [0, 0, -1])).toBe(1);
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
    const { packLights, hemisphereAmbient, hemisphereIrradiance } = await import('../../src/reference/lighting/index');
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
    const { BLACK_LIGHT, phongPackedLight } = await import('../../src/reference/lighting/index');
    const sums = { ambient: [0.1, 0.2, 0.3] as Vec3, diffuse: [0.4, 0.5, 0.6] as Vec3, specular: [0.7, 0.8, 0.9] as Vec3 };
    for (const p of [[0, 0, 0], [0.3, -2, -5], [0, 0, 1]] as Vec3[])
      for (const n of [[0, 0, 1], normalize([1, -1, 0.2]), [0, 0, -1]] as Vec3[])
        for (const specularModel of ['blinn', 'phong'] as const)
          for (const twoSided of [false, true]) {
            const out = phongPackedLight(sums, BLACK_LIGHT, p, n, normalize([0.2, 0.1, 1]), 30, { specularModel, twoSided });
            expect(out).toEqual(sums);
          }
  });

  it('writeLightTexels writes four texels a light (the last the shadow slot), and the black light when there is none', async () => {
    const { BLACK_LIGHT, packLights, writeLightTexels } = await import('../../src/reference/lighting/index');
    const out = new Float32Array(32).fill(7);
    expect(writeLightTexels([], out, 6)).toBe(0);
    expect(Array.from(out.subarray(0, 16))).toEqual([...BLACK_LIGHT.position, ...BLACK_LIGHT.colorCutoff, ...BLACK_LIGHT.spot, 6, 0, 0, 0]);
    const { lights } = packLights({ ambient: [0, 0, 0], hemisphere: [], directional: [{ direction: [0, 2, 0], color: [1, 2, 3], shadowSlot: 2 }], point: [{ position: [4, 5, 6], color: [1, 1, 1], distance: 8, decay: 2 }], spot: [] });
    expect(writeLightTexels([...lights, ...lights], out, 6)).toBe(2);
    // a unit direction with w −1 and shadow slot 2; a position with w = decay and a = 1/distance, no shadow; both without a cone
    expect(Array.from(out)).toEqual([0, 1, 0, -1, 1, 2, 3, 0, 0, 0, 0, 1, 2, 0, 0, 0, 4, 5, 6, 2, 1, 1, 1, 0.125, 0, 0, 0, 1, 6, 0, 0, 0]);
  });
});
