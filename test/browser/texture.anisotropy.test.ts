// Anisotropic filtering against the supersampled level-0 ground truth of the texture
// benchmark: a plane at a grazing angle, where trilinear blurs along the footprint's long axis.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, type HarnessPage } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const TRILINEAR = 'linearMipmapLinear (trilinear)';
const ANISO = 'anisotropic ×16';

describe('anisotropy', () => {
  it('the renderer offers ×16 (EXT_texture_filter_anisotropic)', async () => {
    expect(await h.call<number>('textureMaxAnisotropy')).toBeGreaterThanOrEqual(16);
  });

  for (const texture of ['checker', 'photo']) {
    it(`×16 has under half trilinear's error at a grazing angle (${texture}), and trilinear beats linear without mip-maps`, async () => {
      const e = await h.call<Record<string, number>>('textureMinificationErrors', { modes: [TRILINEAR, ANISO, 'linear'], texture, size: 256, samples: 6 });
      expect(e[ANISO], JSON.stringify(e)).toBeLessThan(0.5 * e[TRILINEAR]);
      expect(e[TRILINEAR], JSON.stringify(e)).toBeLessThan(e.linear);
    });
  }
});
