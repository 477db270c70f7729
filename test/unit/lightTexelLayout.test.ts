// The light texture's layout, three ways: stated here on its own, read back from the texels
// the runtime uploads for three's lights, and parsed from the GLSL's texelFetch columns.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { DirectionalLight, PerspectiveCamera, PointLight, SpotLight, type Light } from 'three';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { createLightUniforms, lightSet, updateLightUniforms } from '../../src/materials/lighting/lightPack';
import { shadowPars } from '../../src/materials/lighting/shadowShaders';
import { MAX_LIGHTS } from '../../src/params/lighting';

// The layout, as this test states it: one row of four RGBA float texels a light, in the
// order directional, point, spot (whatever the scene's order).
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

/** The column a texelFetch(slLightData, ivec2(c, i), 0) expression reads, or null. */
const column = (expr: string): number | null => {
  const m = /^texelFetch\(slLightData, ivec2\((\d+), i\), 0\)$/.exec(expr);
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
    const n = updateLightUniforms(u, lightSet(lights, [], new PerspectiveCamera(), 'world'));
    expect(n).toBe(3);
    const texture = u.slLightData.value;
    expect([texture.image.width, texture.image.height]).toEqual([TEXELS_PER_LIGHT, MAX_LIGHTS]);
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

describe('more lights than MAX_LIGHTS', () => {
  afterEach(() => vi.restoreAllMocks());

  it('drops spot lights first, then point lights, and one warning names those dropped', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const spots = ['rim', 'fill'].map((name) => Object.assign(new SpotLight(0xff0000, 1), { name }));
    const points = Array.from({ length: MAX_LIGHTS }, (_, i) => Object.assign(new PointLight(0xffffff, 1), { name: i === MAX_LIGHTS - 1 ? 'last point' : '' }));
    points.forEach((p, i) => p.position.set(i, 0, 0));
    const directional = new DirectionalLight(0x00ff00, 1);
    const lights: Light[] = [...spots, ...points, directional];
    for (const l of lights) l.updateMatrixWorld(true);
    const u = createLightUniforms();
    const n = updateLightUniforms(u, lightSet(lights, [], new PerspectiveCamera(), 'world'));
    expect(n).toBe(MAX_LIGHTS);
    const data = u.slLightData.value.image.data as Float32Array;
    const row = (r: number) => Array.from(data.subarray(r * TEXELS_PER_LIGHT * 4, r * TEXELS_PER_LIGHT * 4 + 4));
    // the directional light is kept (row 0, w −1), then the first MAX_LIGHTS − 1 point lights in scene order
    expect(row(0)[3]).toBe(-1);
    for (let r = 1; r < MAX_LIGHTS; r++) expect(row(r).slice(0, 3)).toEqual([r - 1, 0, 0]);
    expect(warn).toHaveBeenCalledTimes(1);
    expect(String(warn.mock.calls[0][0])).toMatch(new RegExp(`${MAX_LIGHTS + 3} directional/point/spot lights.*at most ${MAX_LIGHTS}.*ignored: 1 PointLight \\("last point"\\), 2 SpotLight \\("rim", "fill"\\)`));
    // once, not every frame
    updateLightUniforms(u, lightSet(lights, [], new PerspectiveCamera(), 'world'));
    expect(warn).toHaveBeenCalledTimes(1);
  });
});
