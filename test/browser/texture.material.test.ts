// TextureMaterial as a material: the texture composed into the lighting model, the
// vertex-shader height map, and sampler options that never modify the map passed in.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LinearFilter, LinearMipmapLinearFilter, MirroredRepeatWrapping, NearestFilter, RepeatWrapping } from 'three';
import { fromBytes, sampleNearest, displaceByHeight } from '../../src/reference/texture/index';
import { phongColor, phongLight, phongTerms } from '../../src/reference/lighting/index';
import { linearToSRGB } from '../../src/reference/output';
import type { Vec3 } from '../../src/reference/vec3';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

describe('lit: the texture is the diffuse and ambient colour of the lighting model', () => {
  it('every pixel is phongColor(terms, texel) for a light along the view axis', async () => {
    const W = 4;
    const N = 32;
    const bytes: number[] = [];
    for (let k = 0; k < W * W; k++) bytes.push(40 + ((k * 37) % 200), 60 + ((k * 53) % 180), 30 + ((k * 71) % 210), 255);
    const img = fromBytes(W, W, bytes);
    const material = { lit: true, diffuse: [0.7, 0.6, 0.5], ambient: [1, 1, 1], specular: [0.1, 0.1, 0.1], emissive: [0.02, 0.01, 0], shininess: 20, magFilter: 'nearest', minFilter: 'nearest', wrap: 'clamp' };
    const p = decodePixels(await h.call<EncodedPixels>('textureQuad', { width: N, height: N, texture: { kind: 'bytes', width: W, height: W, bytes }, material, lights: { directional: 0.8, ambient: 0.3 } }));
    // Orthographic camera looking down −z: n = l = e = +z in view space.
    const surface = { emissive: [0.02, 0.01, 0], ambient: [1, 1, 1], diffuse: [0.7, 0.6, 0.5], specular: [0.1, 0.1, 0.1], shininess: 20 } as const;
    const z: Vec3 = [0, 0, 1];
    const sums = phongLight({ ambient: [0.3, 0.3, 0.3], diffuse: [0, 0, 0], specular: [0, 0, 0] }, z, z, z, [0.8, 0.8, 0.8], surface.shininess, { specularModel: 'blinn', twoSided: false });
    const terms = phongTerms(surface, sums);
    let err = 0;
    for (let row = 0; row < N; row++) {
      for (let x = 0; x < N; x++) {
        const y = N - 1 - row;
        const t = sampleNearest(img, (x + 0.5) / N, (y + 0.5) / N, 'clamp');
        const c = phongColor(terms, [t[0], t[1], t[2]] as Vec3);
        // Compared before the output's rounding: the expected value is the unrounded sRGB code.
        for (let k = 0; k < 3; k++) err = Math.max(err, Math.abs(p.data[(row * N + x) * 4 + k] - Math.min(1, linearToSRGB(c[k])) * 255));
      }
    }
    expect(err).toBeLessThanOrEqual(1);
  });
});

describe('the vertex shader displaces by the height map (textureLod, level 0)', () => {
  it("the strip's top edge is the heights × scale at every pixel column", async () => {
    const segments = 8;
    const cols = segments + 1;
    const heights = [0.1, 0.5, 0.9, 0.3, 0.7, 1.0, 0.2, 0.6, 0.4].map((x) => Math.round(x * 255));
    const bytes: number[] = [];
    for (let i = 0; i < cols; i++) bytes.push(0, 0, 0, 255); // row 0: the base edge stays at height 0
    for (let i = 0; i < cols; i++) bytes.push(heights[i], 0, 0, 255);
    const args = { width: 64, height: 48, worldWidth: 1, worldHeight: 0.75, segments, heightBytes: bytes, scale: 0.6 };
    const p = decodePixels(await h.call<EncodedPixels>('textureDisplacedStrip', args));
    // Where each vertex of the displaced row lands (twin of displaceByHeight), in world units.
    const tops = heights.map((b, i) => {
      const pos = displaceByHeight([i / segments, 0, 0], [0, 1, 0], b / 255, args.scale);
      return pos[1];
    });
    const pxSize = args.worldWidth / args.width;
    let mismatches = 0;
    let covered = 0;
    for (let row = 0; row < args.height; row++) {
      for (let x = 0; x < args.width; x++) {
        const wx = (x + 0.5) * pxSize;
        const wy = (args.height - 1 - row + 0.5) * pxSize;
        const seg = Math.min(Math.floor(wx * segments), segments - 1);
        const t = wx * segments - seg;
        const top = tops[seg] * (1 - t) + tops[seg + 1] * t;
        if (Math.abs(wy - top) < 1e-3 * pxSize) continue; // a pixel centre exactly on the edge: either is right
        const inside = wy < top;
        const lit = p.data[(row * args.width + x) * 4] > 127;
        if (lit) covered++;
        if (inside !== lit) mismatches++;
      }
    }
    expect(covered).toBeGreaterThan(500);
    expect(mismatches).toBe(0);
  });
});

describe('sampler options and the map you pass', () => {
  it('overrides sample a copy with those settings; the map itself is left as it was', async () => {
    const r = await h.call<{ before: number[]; after: number[]; sampled: number[]; same: boolean }>('textureOverrideKeepsMap');
    expect(r.after).toEqual(r.before);
    expect(r.before).toEqual([LinearFilter, LinearMipmapLinearFilter, RepeatWrapping, RepeatWrapping, 1]);
    expect(r.sampled).toEqual([NearestFilter, NearestFilter, MirroredRepeatWrapping, MirroredRepeatWrapping, 4]);
    expect(r.same).toBe(false);
  });
});

describe("the user's image file (textureFromFile)", () => {
  it('a PNG becomes an sRGB texture the right way up (its top row at v = 1)', async () => {
    const p = decodePixels(await h.call<EncodedPixels>('textureFileQuad', { size: 8 }));
    // Canvas quadrants: top-left red, top-right green, bottom-left blue, bottom-right white (sRGB in, sRGB out).
    const at = (x: number, row: number) => Array.from(p.data.slice((row * 8 + x) * 4, (row * 8 + x) * 4 + 3));
    expect(at(1, 1)).toEqual([255, 0, 0]);
    expect(at(6, 1)).toEqual([0, 255, 0]);
    expect(at(1, 6)).toEqual([0, 0, 255]);
    expect(at(6, 6)).toEqual([255, 255, 255]);
  });
  it('a file that is not an image is refused with a message naming it', async () => {
    const r = await h.call<{ error: string; name: string }>('textureFileQuad', { size: 8, bad: 'type' });
    expect(r.name).toBe('ImageFileError');
    expect(r.error).toMatch(/^notes\.txt: "text\/plain" is not a supported image type/);
  });
  it('a broken image is refused with a message naming it', async () => {
    const r = await h.call<{ error: string; name: string }>('textureFileQuad', { size: 8, bad: 'data' });
    expect(r.name).toBe('ImageFileError');
    expect(r.error).toMatch(/^broken\.png: the browser could not decode it/);
  });
});

describe('the natural photograph (loadPhoto)', () => {
  it('decodes the bundled CC0 panorama into a 512×256 sRGB texture with mip-maps, whose last level is its mean', async () => {
    const r = await h.call<{ width: number; height: number; colorSpace: string; mips: boolean; mean: EncodedPixels; full: EncodedPixels }>('texturePhoto');
    expect([r.width, r.height, r.colorSpace, r.mips]).toEqual([512, 256, 'srgb', true]);
    const mean = decodePixels(r.mean);
    const full = decodePixels(r.full);
    // The 1×1 level is uniform; the photo itself is not (a real image, not a flat colour).
    const px = (p: typeof mean, k: number) => [p.data[k * 4], p.data[k * 4 + 1], p.data[k * 4 + 2]];
    for (let k = 1; k < 64; k++) expect(px(mean, k)).toEqual(px(mean, 0));
    const colours = new Set<string>();
    for (let k = 0; k < 64 * 64; k++) colours.add(px(full, k).join());
    expect(colours.size).toBeGreaterThan(500);
    expect(px(mean, 0).every((c) => c > 20 && c < 235)).toBe(true);
  });
});
