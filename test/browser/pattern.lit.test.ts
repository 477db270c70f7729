// lit: true — the filtered pattern is the diffuse (and ambient) colour of the same lighting model
// PhongModelMaterial uses. With both pattern colours equal to c, the pattern is the flat colour c,
// so the image must be PhongModelMaterial's with c_d·c and c_a·c (colours are linear).
import { Color } from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const hex = (c: Color) => `#${c.getHexString()}`;
const linear = (c: Color) => [c.r, c.g, c.b];

describe('PatternMaterial lit', () => {
  for (const specularModel of ['blinn', 'phong'] as const) {
    it(`equals PhongModelMaterial with the pattern colour folded into c_d and c_a (${specularModel})`, async () => {
      const c = new Color('#c89650'); // the pattern's (flat) colour, linear inside
      const diffuse = new Color('#e0e0ff');
      const ambient = new Color('#808080');
      const light = { specular: '#ffffff', shininess: 24, emissive: '#101008', specularModel };
      const out = await h.call<{ pattern: EncodedPixels; phong: EncodedPixels }>('patternLitSphere', {
        size: 160,
        pattern: { lit: true, pattern: 'checker', antialias: 'box', color1: hex(c), color2: hex(c), diffuse: hex(diffuse), ambient: hex(ambient), ...light },
        // Linear [r, g, b] products: exactly what the shader does with surface · c_d.
        phong: { diffuse: linear(diffuse.clone().multiply(c)), ambient: linear(ambient.clone().multiply(c)), ...light },
      });
      const a = decodePixels(out.pattern);
      const b = decodePixels(out.phong);
      let worst = 0, lit = 0;
      for (let i = 0; i < a.data.length; i += 4) {
        for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(a.data[i + k] - b.data[i + k]));
        if (a.data[i] + a.data[i + 1] + a.data[i + 2] > 60) lit++;
      }
      expect(lit, 'the sphere is there and lit').toBeGreaterThan(8000);
      expect(worst, 'largest channel difference, /255').toBeLessThanOrEqual(1);
    });
  }

  it('unlit by default: the pattern colour itself, whatever the lights', async () => {
    const out = await h.call<{ pattern: EncodedPixels; phong: EncodedPixels }>('patternLitSphere', {
      size: 96,
      pattern: { pattern: 'stripes', antialias: 'none', color1: '#336699', color2: '#336699' },
      phong: {},
    });
    const a = decodePixels(out.pattern);
    const centre = ((48 * 96) + 48) * 4;
    expect([a.data[centre], a.data[centre + 1], a.data[centre + 2]]).toEqual([0x33, 0x66, 0x99]);
  });
});
