// The light texture's layout, three ways: stated here on its own, read back from the texels
// the runtime uploads for three's lights, and parsed from the GLSL's texelFetch columns.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { DirectionalLight, PerspectiveCamera, PointLight, SpotLight, type Light } from 'three';
import { describe, expect, it } from 'vitest';
import type { WebGLRenderer } from 'three';
import { createLightUniforms, lightSet, updateLightUniforms } from '../../src/materials/lighting/lightPack';
import { shadowPars } from '../../src/materials/lighting/shadowShaders';

// The layout, as this test states it: four RGBA float texels a light, 256 lights a row of the
// texture (light i at row i / 256, texels (i % 256)·4 …), in the order directional, then point
// and spot lights of unlimited range, then point and spot lights of finite range (whatever the
// scene's order).
const LAYOUT = {
  /** xyz: position (point, spot) or unit direction towards the light (directional); w: decay, or −1 for directional. */
  position: 0,
  /** rgb: colour × intensity; a: 1/distance (0: no cut-off). */
  colorCutoff: 1,
  /** xyz: unit spot axis (target → light) × 1/(cos inner − cos outer); w: −cos outer × that (0, 0, 0, 1: no cone). */
  spot: 2,
  /** x: the shadow slot (the GLSL's SL_NO_SHADOW for none). */
  shadow: 3,
} as const;
const TEXELS_PER_LIGHT = 4;
const LIGHTS_A_ROW = 256;
/** Just what updateLightUniforms asks of a renderer: how tall a texture may be. */
const fakeRenderer = (maxTextureSize = 8192) => ({ capabilities: { maxTextureSize } }) as unknown as WebGLRenderer;

const glsl = (path: string) => readFileSync(fileURLToPath(new URL(`../../src/glsl/${path}`, import.meta.url)), 'utf8');
const NO_SHADOW = Number(/#define SL_NO_SHADOW (\d+)/.exec(shadowPars('fragment'))![1]);

/** The top-level comma-separated arguments of the first call to `fn` in `src`. */
function callArguments(src: string, fn: string): string[] {
  const start = src.indexOf(`${fn}(`, src.indexOf('{')) + fn.length + 1;
  const args: string[] = [];
  let depth = 0;
  let current = '';
  for (const ch of src.slice(start)) {
    if (depth === 0 && (ch === ',' || ch === ')')) {
      args.push(current.trim());
      current = '';
      if (ch === ')') break;
      continue;
    }
    if (ch === '(') depth++;
    if (ch === ')') depth--;
    current += ch;
  }
  return args;
}

/** Parameter names of a GLSL function's definition. */
const parameters = (src: string, fn: string): string[] =>
  new RegExp(`void ${fn}\\(([^)]*)\\)`).exec(src)![1].split(',').map((p) => p.trim().split(/\s+/).pop()!);

/** The texel after the light's first a texelFetch(slLightData, at [+ ivec2(c, 0)], 0) expression reads, or null. */
const column = (expr: string): number | null => {
  if (/^texelFetch\(slLightData, at, 0\)$/.test(expr)) return 0;
  const m = /^texelFetch\(slLightData, at \+ ivec2\((\d+), 0\), 0\)$/.exec(expr);
  return m ? Number(m[1]) : null;
};

describe('the light texel layout', () => {
  it("the GLSL fetches each field from the column this test states (phongLightSlot.glsl's texelFetch → slPhongPackedLight's parameters)", () => {
    const slot = glsl('lighting/phongLightSlot.glsl');
    const packed = glsl('lighting/phongPackedLight.glsl');
    const names = parameters(packed, 'slPhongPackedLight');
    const args = callArguments(slot, 'slPhongPackedLight');
    const fetched = Object.fromEntries(names.map((name, k) => [name, column(args[k])]).filter(([, c]) => c !== null));
    expect(fetched).toEqual({ position: LAYOUT.position, colorCutoff: LAYOUT.colorCutoff, spot: LAYOUT.spot });
    // the shadow slot: the texel whose x goes to slShadowOf
    const shadowVar = /slShadowOf\(int\((\w+)\.x\)\)/.exec(slot)![1];
    expect(column(new RegExp(`vec4 ${shadowVar} = ([^;]+);`).exec(slot)![1])).toBe(LAYOUT.shadow);
    // and nothing else is fetched from the light texture
    expect(slot.match(/texelFetch\(slLightData/g)).toHaveLength(TEXELS_PER_LIGHT);
    // light i's first texel: column (i % 256) · 4 of row i / 256
    expect(slot).toContain(`ivec2 at = ivec2((i & ${LIGHTS_A_ROW - 1}) * ${TEXELS_PER_LIGHT}, i >> ${Math.log2(LIGHTS_A_ROW)});`);
  });

  it('the uploaded texture holds, per light type, each field in its column (read from three’s light objects)', () => {
    const spot = new SpotLight(0x336699, 5, 12, 0.6, 0.25, 1.5);
    spot.position.set(-1, 4, 2);
    spot.target.position.set(0.5, 0, -1);
    const point = new PointLight(0xff8800, 3, 8, 1.25);
    point.position.set(1, 2, 3);
    const directional = new DirectionalLight(0x80ff40, 0.7);
    directional.position.set(0, 3, 4);
    const lights: Light[] = [spot, point, directional]; // not in the texture's order
    for (const l of [spot, spot.target, point, directional, directional.target]) l.updateMatrixWorld(true);

    const u = createLightUniforms();
    const n = updateLightUniforms(u, lightSet(lights, [], new PerspectiveCamera(), 'world'), fakeRenderer()).lights.length;
    expect(n).toBe(3);
    const texture = u.slLightData.value;
    expect([texture.image.width, texture.image.height]).toEqual([TEXELS_PER_LIGHT * LIGHTS_A_ROW, 1]);
    const data = texture.image.data as Float32Array;
    const texel = (row: number, field: keyof typeof LAYOUT) => Array.from(data.subarray((row * TEXELS_PER_LIGHT + LAYOUT[field]) * 4, (row * TEXELS_PER_LIGHT + LAYOUT[field]) * 4 + 4));
    const rgbTimes = (l: Light) => [l.color.r * l.intensity, l.color.g * l.intensity, l.color.b * l.intensity];
    const close = (got: number[], want: number[]) => want.forEach((w, c) => expect(got[c], `component ${c}`).toBeCloseTo(w, 5)); // float32 texels

    // row 0: the directional light
    close(texel(0, 'position'), [0, 3 / 5, 4 / 5, -1]);
    close(texel(0, 'colorCutoff'), [...rgbTimes(directional), 0]);
    close(texel(0, 'spot'), [0, 0, 0, 1]);
    expect(texel(0, 'shadow')[0]).toBe(NO_SHADOW);
    // row 1: the point light
    close(texel(1, 'position'), [1, 2, 3, 1.25]);
    close(texel(1, 'colorCutoff'), [...rgbTimes(point), 1 / 8]);
    close(texel(1, 'spot'), [0, 0, 0, 1]);
    expect(texel(1, 'shadow')[0]).toBe(NO_SHADOW);
    // row 2: the spot light
    const axis = [-1 - 0.5, 4 - 0, 2 + 1];
    const len = Math.hypot(...axis);
    const outer = Math.cos(0.6);
    const inner = Math.cos(0.6 * (1 - 0.25));
    const k = 1 / (inner - outer);
    close(texel(2, 'position'), [-1, 4, 2, 1.5]);
    close(texel(2, 'colorCutoff'), [...rgbTimes(spot), 1 / 12]);
    close(texel(2, 'spot'), [...axis.map((a) => (a / len) * k), -outer * k]);
    expect(texel(2, 'shadow')[0]).toBe(NO_SHADOW);
  });
});

describe('any number of lights', () => {
  const pointsAt = (n: number, distance = 0) =>
    Array.from({ length: n }, (_, i) => {
      const p = new PointLight(0xffffff, 1, distance);
      p.position.set(i, 0, 0);
      p.updateMatrixWorld(true);
      return p;
    });

  it('1000 lights: every one in the texture, light i in row i / 256 at texel (i % 256)·4, the texture grown to hold them', () => {
    const u = createLightUniforms();
    const lights = pointsAt(1000);
    expect(updateLightUniforms(u, lightSet(lights, [], new PerspectiveCamera(), 'world'), fakeRenderer()).lights).toHaveLength(1000);
    const texture = u.slLightData.value;
    expect(texture.image.width).toBe(TEXELS_PER_LIGHT * LIGHTS_A_ROW);
    expect(texture.image.height).toBeGreaterThanOrEqual(Math.ceil(1000 / LIGHTS_A_ROW));
    const data = texture.image.data as Float32Array;
    for (const i of [0, 255, 256, 999]) {
      const at = ((i >> 8) * texture.image.width + (i & 255) * TEXELS_PER_LIGHT) * 4;
      expect(Array.from(data.subarray(at, at + 3)), `light ${i}`).toEqual([i, 0, 0]);
    }
    expect(u.slLightCount.value).toBe(1000);
  });

  it('lights of unlimited range and directional lights first (every pixel reads them), then those of finite range (which clusters cull)', () => {
    const finite = pointsAt(3, 5);
    const unlimited = pointsAt(2);
    const directional = new DirectionalLight(0xffffff, 1);
    const spot = new SpotLight(0xffffff, 1, 4);
    for (const l of [directional, spot]) l.updateMatrixWorld(true);
    const packed = updateLightUniforms(createLightUniforms(), lightSet([...finite, spot, ...unlimited, directional], [], new PerspectiveCamera(), 'world'), fakeRenderer());
    expect(packed.global).toBe(3);
    expect(packed.lights.map((l) => `${l.kind} ${l.range}`)).toEqual(['DirectionalLight 0', 'PointLight 0', 'PointLight 0', 'PointLight 5', 'PointLight 5', 'PointLight 5', 'SpotLight 4']);
  });

  it('a count the GPU cannot hold is refused with an error that says the limit and what to do', () => {
    const u = createLightUniforms();
    expect(() => updateLightUniforms(u, lightSet(pointsAt(600), [], new PerspectiveCamera(), 'world'), fakeRenderer(2))).toThrow(/600 directional\/point\/spot lights.*at most 512.*MAX_TEXTURE_SIZE 2.*Merge distant lights/);
  });
});
