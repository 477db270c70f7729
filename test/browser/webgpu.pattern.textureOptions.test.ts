// TextureNodeMaterial takes TextureMaterial's options (one schema, src/params/texture.ts): the
// same errors, defaults and JSON block; clones and JSON round-trip; the map passed is never modified.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, type HarnessPage } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness('/test/browser/webgpu-pattern/index.html');
});
afterAll(async () => h?.close());

describe('TextureNodeMaterial options are TextureMaterial’s', () => {
  it('bad options give the same errors', async () => {
    const bad = [{ lod: 'mip' }, { bias: 'x' }, { level: -1 }, { gradScale: 0 }, { display: 'heat' }, { minFilter: 'cubic' }, { wrap: 'tile' }, { map: 'image.png' }, { displacementLevel: 99 }, { biass: 1 }];
    const results = await h.call<{ gl: string; node: string }[]>('textureNodeErrors', bad);
    results.forEach((r, i) => {
      expect(r.gl, `TextureMaterial rejects ${JSON.stringify(bad[i])}`).not.toBe('no error');
      expect(r.node, 'names the option').toContain(Object.keys(bad[i])[0]);
      expect(r.node.replaceAll('TextureNodeMaterial', 'TextureMaterial')).toBe(r.gl);
    });
  });

  it('defaults, options, JSON, clone and fromJSON match and round-trip; the map is never modified', async () => {
    const r = await h.call<Record<string, any>>('textureNodeRoundTrips', { lod: 'grad', gradScale: 2.5, minFilter: 'nearestMipmapLinear', wrap: 'mirror', display: 'mipColors', bias: 0.25 });
    expect(r.defaults.node).toEqual(r.defaults.gl);
    expect(r.options.node).toEqual(r.options.gl);
    expect(r.options.node).toMatchObject({ lod: 'grad', gradScale: 2.5, wrap: 'mirror' });
    expect(r.json.node).toEqual(r.json.gl);
    expect(r.json.type).toBe('TextureNodeMaterial');
    expect(r.restored).toEqual(r.options.node);
    expect(r.clone.isNode).toBe(true);
    expect(r.clone.options).toEqual(r.options.node);
    expect(r.mapUntouched, 'the map keeps its own sampler settings').toBe(true);
    expect(r.sampledIsCopy, 'mip colours: another texture is sampled').toBe(true);
  });
});
