import { afterAll, beforeAll, describe, it } from 'vitest';
import { openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { expectSamePixels } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const draw = (which: 'three' | 'ours', recipe: string | null) => h.call<EncodedPixels>('renderRecipe', { which, recipe });

// three's hook points are kept in our shaders: a recipe written for MeshPhongMaterial works
// on PhongModelMaterial({ brdf: 'three' }) and draws the same, and it does change the picture.
describe('onBeforeCompile recipes on three’s #include hook points', () => {
  for (const recipe of ['tint', 'inflate', 'wobble', 'invertOutput', 'flatNormal']) {
    it(`"${recipe}" draws as on MeshPhongMaterial`, async () => {
      const control = await draw('three', null);
      // measured: max 0/255 for every recipe (the same shader code, chunk for chunk)
      expectSamePixels(recipe, { three: await draw('three', recipe), ours: await draw('ours', recipe), control }, { max: 1, effect: { over: 8, fraction: 0.02 } });
    });
  }
});
