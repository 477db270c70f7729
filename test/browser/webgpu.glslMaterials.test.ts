// Our GLSL classes under WebGPURenderer: an error that points to the node class, on both of its
// backends (three alone would log "not compatible" and draw a plain node material instead).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { HarnessPage } from './harness/page';
import { assertWebGPU } from './harness/page';
import { BACKENDS, openWebGPUHarness } from './webgpu/kit/harness';

let h: HarnessPage;
beforeAll(async () => {
  h = await openWebGPUHarness();
  await assertWebGPU(h.page);
});
afterAll(async () => h?.close());

describe('a WebGL material given to WebGPURenderer', () => {
  for (const backend of BACKENDS) {
    for (const material of ['PhongModelMaterial', 'PatternMaterial', 'TextureMaterial']) {
      it(`${material} on the ${backend} backend: render() throws, naming the node class and its entry`, async () => {
        const { thrown } = await h.call<{ thrown: string | null }>('renderGlslMaterial', { backend, material });
        const node = material.replace('Material', 'NodeMaterial');
        expect(thrown).toContain(`${material} is a GLSL material for WebGLRenderer`);
        expect(thrown).toContain(`use ${node} from 'shading-lab/webgpu'`);
      });
    }
  }
});
