import { afterAll, beforeAll, describe, it } from 'vitest';
import { openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { expectSamePixels } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

type Args = { fog: 'none' | 'linear' | 'exp2'; clip: 'none' | 'global' | 'local' };
const draw = (which: 'three' | 'ours', a: Args) => h.call<EncodedPixels>('renderGouraudFogClip', { which, ...a });

describe("fog and clipping under Gouraud shading (shading: 'vertex')", () => {
  const cases: [string, Args][] = [
    ['THREE.Fog', { fog: 'linear', clip: 'none' }],
    ['THREE.FogExp2', { fog: 'exp2', clip: 'none' }],
    ['renderer clipping planes', { fog: 'none', clip: 'global' }],
    ['material clipping planes', { fog: 'none', clip: 'local' }],
  ];
  for (const [name, a] of cases) {
    it(`${name}, as on MeshPhongMaterial`, async () => {
      const control = await draw('three', { fog: 'none', clip: 'none' });
      // measured: max 1/255 in every case (p99.9 ≤ 1)
      expectSamePixels(`vertex shading, ${name}`, { three: await draw('three', a), ours: await draw('ours', a), control }, { max: 2, effect: { over: 8, fraction: 0.02 } });
    });
  }
});
