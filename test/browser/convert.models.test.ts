// The converter on real models: the Draco-compressed GLB models of the npm package
// @pmndrs/assets (pmndrs: textured; bunny: transparent, double-sided; suzi: glTF's default
// material; and pmndrs dressed with a normal map and an emissive map from the same package,
// since none of its models has one). Loaded in the page by three's GLTFLoader + DRACOLoader
// (test/browser/page/scenes/convertModels.ts); nothing from the network.
//   1. convertToPhongModel converts each distinct material once, keeps sharing, and carries
//      map, normalMap, side, transparent, alphaTest, emissive and emissiveMap.
//   2. MeshPhongMaterial(phongParametersOf(m)) and toPhongModel(m) (brdf 'three') draw the same
//      picture of each model.
//   3. The converted model draws, with no WebGL error, and as bright as three's
//      MeshStandardMaterial draws it (mean luminance within 15%).
//   4. The same under scene.environment (a cube-map sky made in the page), converted by
//      convertToPhongModel(scene): a metal reflects it, ours draws as three's Phong does.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage, type Pixels } from './harness/page';
import { formatStats, OVER24, P99, pixelStats } from './lighting/pixelStats';

const MODELS = ['pmndrs', 'bunny', 'suzi', 'pmndrsDressed'] as const;
const DOUBLE_SIDE = 2; // THREE.DoubleSide
const FRONT_SIDE = 0; // THREE.FrontSide

let h: HarnessPage;
const consoleErrors: string[] = [];
const consoleWarnings: string[] = [];
const pageErrors: string[] = [];

beforeAll(async () => {
  h = await openHarness();
  h.page.on('console', (msg) => {
    // Chromium asks for /favicon.ico on its own and logs the server's 404 as an error; on a
    // loaded machine that can land after the page is open. Not the page's doing.
    if (msg.type() === 'error' && msg.location().url.endsWith('/favicon.ico')) return;
    if (msg.type() === 'error') consoleErrors.push(msg.text());
    else if (msg.type() === 'warning') consoleWarnings.push(msg.text());
  });
  h.page.on('pageerror', (e) => pageErrors.push(e.message));
});
afterAll(async () => {
  if (consoleWarnings.length) console.log(`[convert.models] console warnings: ${JSON.stringify([...new Set(consoleWarnings)])}`);
  await h?.close();
});

/**
 * Nothing went to the page's console as an error, nothing was thrown in it, so far; and no
 * warning from WebGL (Chromium logs "WebGL: INVALID_OPERATION …" as a warning) or three.
 */
function expectQuietPage() {
  expect(pageErrors, 'page errors').toEqual([]);
  expect(consoleErrors, 'console errors').toEqual([]);
  expect(consoleWarnings.filter((w) => /WebGL|GL_INVALID|THREE\./.test(w)), 'WebGL and three warnings').toEqual([]);
}

interface TextureRef {
  uuid: string;
  name: string;
}
interface Carried {
  map: TextureRef | null;
  normalMap: TextureRef | null;
  emissiveMap: TextureRef | null;
  emissive: number[] | null;
  emissiveIntensity: number;
  side: number;
  transparent: boolean;
  alphaTest: number;
  opacity: number;
  normalScale: number[] | null;
}
type Source = Carried & { name: string; type: string; color?: number[]; roughness?: number; metalness?: number };

interface Structure {
  meshes: number;
  slots: number;
  distinctSources: number;
  count: number;
  distinctConverted: number;
  materials: {
    models: string[];
    slots: number;
    convertedCount: number;
    convertedIsNew: boolean;
    isPhongModelMaterial: boolean;
    brdf: string;
    convertedType: string;
    sameTexture: Record<'map' | 'normalMap' | 'emissiveMap', boolean>;
    emissiveIsCopy: boolean;
    source: Source;
    converted: Carried & { shininess: number; specular: number[]; diffuse: number[] };
  }[];
}

describe('convertToPhongModel on the models of @pmndrs/assets', () => {
  it('converts each distinct material once, keeps shared materials shared, and carries maps, side, transparency, alphaTest and emissive', async () => {
    const s = await h.call<Structure>('convertModelsStructure');
    console.log(
      `[convert.models] structure: ${s.meshes} meshes, ${s.slots} material slots, ${s.distinctSources} distinct materials, convertToPhongModel returned ${s.count}, ${s.distinctConverted} distinct conversions; ` +
        s.materials.map((m) => `${m.models.join('+')} "${m.source.name}" (${m.source.type} → ${m.convertedType}, ${m.slots} slots)`).join('; '),
    );
    // Every model was loaded twice: there is sharing to keep.
    expect(s.slots).toBeGreaterThan(s.distinctSources);
    expect(s.count).toBe(s.distinctSources);
    expect(s.distinctConverted).toBe(s.distinctSources);
    for (const m of s.materials) {
      const label = `${m.models.join('+')} "${m.source.name}"`;
      expect(m.slots, `${label}: shared by both copies`).toBeGreaterThanOrEqual(2);
      expect(m.convertedCount, `${label}: its meshes share one conversion`).toBe(1);
      expect(m.convertedIsNew, label).toBe(true);
      expect(m.isPhongModelMaterial, label).toBe(true);
      expect(m.convertedType, label).toBe('PhongModelMaterial');
      expect(m.brdf, label).toBe('three');
      expect(m.sameTexture, `${label}: the same texture objects`).toEqual({ map: true, normalMap: true, emissiveMap: true });
      expect(m.emissiveIsCopy, `${label}: emissive is a copy`).toBe(true);
      const { name: _n, type: _t, color: _c, roughness: _r, metalness: _m, ...sourceCarried } = m.source;
      const { shininess: _s, specular: _sp, diffuse: _d, ...convertedCarried } = m.converted;
      expect(convertedCarried, `${label}: carried fields`).toEqual(sourceCarried);
    }
    // The models between them exercise each carried field (else the comparison above proves little).
    const sources = s.materials.map((m) => m.source);
    expect(sources.some((x) => x.map), 'some source has a map').toBe(true);
    expect(sources.some((x) => x.normalMap), 'some source has a normalMap').toBe(true);
    expect(sources.some((x) => x.emissiveMap), 'some source has an emissiveMap').toBe(true);
    expect(sources.some((x) => x.emissive && x.emissive.some((v) => v > 0)), 'some source has an emissive colour').toBe(true);
    expect(sources.some((x) => x.transparent), 'some source is transparent').toBe(true);
    expect(sources.some((x) => !x.transparent), 'some source is opaque').toBe(true);
    expect(sources.some((x) => x.alphaTest > 0), 'some source has alphaTest').toBe(true);
    expect(sources.some((x) => x.side === DOUBLE_SIDE), 'some source is double-sided').toBe(true);
    expect(sources.some((x) => x.side === FRONT_SIDE), 'some source is front-sided').toBe(true);
    expectQuietPage();
  });
});

interface PixelPair {
  three: EncodedPixels;
  ours: EncodedPixels;
  drawnWith: { three: string[]; ours: string[] };
  errors: string[];
  background: [number, number, number];
  sources: Source[];
  parameters: { color?: number[]; specular?: number[]; shininess?: number; emissive?: number[] }[];
}

const round = (v: number[] | undefined) => v?.map((x) => +x.toFixed(3));

describe("MeshPhongMaterial(phongParametersOf(m)) and toPhongModel(m) (brdf 'three') draw the same model", () => {
  for (const model of MODELS) {
    it(model, async () => {
      const out = await h.call<PixelPair>('convertModelsPixelPair', { model });
      const s = pixelStats(decodePixels(out.three), decodePixels(out.ours), { clear: out.background });
      const what = out.sources
        .map((src, i) => {
          const p = out.parameters[i];
          return `${src.type} color ${JSON.stringify(round(src.color))} rough ${src.roughness} metal ${src.metalness} map ${!!src.map} normalMap ${!!src.normalMap} emissiveMap ${!!src.emissiveMap} side ${src.side} transparent ${src.transparent} alphaTest ${src.alphaTest} → color ${JSON.stringify(round(p.color))} specular ${JSON.stringify(round(p.specular))} shininess ${p.shininess?.toFixed(2)}`;
        })
        .join('; ');
      console.log(`[convert.models] pixels ${model}: ${formatStats(s)} [${what}]`);
      expect(out.errors, `${model}: WebGL errors`).toEqual([]);
      expect(out.drawnWith, `${model}: the materials each picture was drawn with`).toEqual({ three: ['MeshPhongMaterial'], ours: ['PhongModelMaterial'] });
      expect(s.coverage, `${model}: the model covers enough of the frame`).toBeGreaterThan(0.05);
      expect(s.p99, `${model}: p99 ≤ ${P99}/255 (${formatStats(s)})`).toBeLessThanOrEqual(P99);
      expect(s.over24, `${model}: ≤ ${OVER24 * 100}% of pixels over 24/255 (${formatStats(s)})`).toBeLessThanOrEqual(OVER24);
      // measured: max 0/255 for all four models (the same Phong parameters, the same shader chunks)
      expect(s.max, `${model}: max ≤ 1/255 (${formatStats(s)})`).toBeLessThanOrEqual(1);
      expectQuietPage();
    });
  }
});

interface Rendered {
  original: EncodedPixels;
  converted: EncodedPixels;
  drawnWith: { original: string[]; converted: string[] };
  count: number;
  types: string[];
  errors: string[];
  programs: number;
  background: [number, number, number];
}

/** Per pixel: is it the clear colour. */
function backgroundMask(p: Pixels, bg: [number, number, number]): boolean[] {
  const out: boolean[] = [];
  for (let k = 0; k < p.width * p.height; k++) out.push(p.data[k * 4] === bg[0] && p.data[k * 4 + 1] === bg[1] && p.data[k * 4 + 2] === bg[2]);
  return out;
}

/** Mean of the RGB channels (/255) over the pixels that are not background. */
function meanLevel(p: Pixels, mask: boolean[]): number {
  let sum = 0;
  let count = 0;
  mask.forEach((isBackground, k) => {
    if (isBackground) return;
    sum += (p.data[k * 4] + p.data[k * 4 + 1] + p.data[k * 4 + 2]) / 3;
    count++;
  });
  return count ? sum / count : 0;
}

/** sRGB-encoded 0..255 to linear 0..1 (IEC 61966-2-1), written here rather than taken from three. */
function linear(v: number): number {
  const c = v / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

/** Mean relative luminance (Rec. 709 weights on linear RGB) over the pixels that are not background. */
function meanLuminance(p: Pixels, mask: boolean[]): number {
  let sum = 0;
  let count = 0;
  mask.forEach((isBackground, k) => {
    if (isBackground) return;
    sum += 0.2126 * linear(p.data[k * 4]) + 0.7152 * linear(p.data[k * 4 + 1]) + 0.0722 * linear(p.data[k * 4 + 2]);
    count++;
  });
  return count ? sum / count : 0;
}

function distinctColours(p: Pixels, mask: boolean[]): number {
  const seen = new Set<number>();
  mask.forEach((isBackground, k) => void (!isBackground && seen.add((p.data[k * 4] << 16) | (p.data[k * 4 + 1] << 8) | p.data[k * 4 + 2])));
  return seen.size;
}

describe('the converted models render', () => {
  for (const model of MODELS) {
    it(`${model}: convertToPhongModel, then a frame with no WebGL error, the model's silhouette filled, the mean luminance within 15% of the loaded one`, async () => {
      const out = await h.call<Rendered>('convertModelsRender', { model });
      const original = decodePixels(out.original);
      const converted = decodePixels(out.converted);
      const before = backgroundMask(original, out.background);
      const after = backgroundMask(converted, out.background);
      const n = after.length;
      const coverage = after.filter((b) => !b).length / n;
      const coverageBefore = before.filter((b) => !b).length / n;
      const silhouetteMismatch = after.filter((b, k) => b !== before[k]).length / n;
      const colours = distinctColours(converted, after);
      const vsStandard = pixelStats(original, converted, { clear: out.background });
      const luminance = { original: meanLuminance(original, before), converted: meanLuminance(converted, after) };
      const ratio = luminance.converted / luminance.original;
      console.log(
        `[convert.models] render ${model}: ${out.count} material(s) converted to ${JSON.stringify(out.types)}; coverage ${(coverage * 100).toFixed(1)}% (as loaded ${(coverageBefore * 100).toFixed(1)}%), silhouette mismatch ${(silhouetteMismatch * 100).toFixed(3)}%, ${colours} distinct colours, ${out.programs} programs; against the picture as loaded (${out.drawnWith.original.join(', ')}; per pixel, not asserted): ${formatStats(vsStandard)}, mean level ${meanLevel(converted, after).toFixed(1)}/255 converted vs ${meanLevel(original, before).toFixed(1)}/255 as loaded; mean luminance (linear) ${luminance.converted.toFixed(4)} converted vs ${luminance.original.toFixed(4)} as loaded, ratio ${ratio.toFixed(3)}`,
      );
      expect(out.errors, `${model}: WebGL errors`).toEqual([]);
      expect(out.count).toBe(out.types.length);
      expect(out.count).toBeGreaterThan(0);
      expect(out.types.every((t) => t === 'PhongModelMaterial'), JSON.stringify(out.types)).toBe(true);
      expect(out.drawnWith.converted).toEqual(['PhongModelMaterial']);
      expect(coverage, `${model}: covered fraction`).toBeGreaterThan(0.05);
      expect(coverage, `${model}: covered fraction`).toBeLessThan(0.95);
      // Same geometry, same view: the converted model fills the silhouette the loaded one does.
      expect(silhouetteMismatch, `${model}: silhouette mismatch`).toBeLessThanOrEqual(0.001);
      // Shaded, not a flat fill.
      expect(colours, `${model}: distinct colours`).toBeGreaterThan(16);
      // As bright as three draws it: mean luminance within 15% of MeshStandardMaterial's under
      // the same lights. Measured (converted / as loaded, linear): pmndrs 1.035, bunny 1.061,
      // suzi 1.081, pmndrsDressed 1.037. Before the highlight's energy factor (specular =
      // F0 alone): 1.034, 1.039, 0.324 (suzi, a rough white metal, a third as bright), 1.032.
      expect(ratio, `${model}: mean luminance converted / as loaded`).toBeGreaterThanOrEqual(0.85);
      expect(ratio, `${model}: mean luminance converted / as loaded`).toBeLessThanOrEqual(1.15);
      expectQuietPage();
    });
  }
});

interface UnderEnvironment {
  three: EncodedPixels;
  ours: EncodedPixels;
  original: EncodedPixels;
  converted: EncodedPixels;
  count: number;
  reflections: { envMap: boolean; reflectivity: number }[];
  errors: string[];
  background: [number, number, number];
}

describe('under scene.environment (a sky made in the page), convertToPhongModel(scene)', () => {
  for (const model of ['pmndrs', 'bunny', 'suzi'] as const) {
    it(model, async () => {
      const out = await h.call<UnderEnvironment>('convertModelsEnvironment', { model });
      const three = decodePixels(out.three);
      const ours = decodePixels(out.ours);
      const original = decodePixels(out.original);
      const converted = decodePixels(out.converted);
      const pair = pixelStats(three, ours, { clear: out.background });
      const luminance = { original: meanLuminance(original, backgroundMask(original, out.background)), converted: meanLuminance(converted, backgroundMask(converted, out.background)) };
      const ratio = luminance.converted / luminance.original;
      console.log(
        `[convert.models] environment ${model}: reflections ${JSON.stringify(out.reflections)}; MeshPhongMaterial vs ours: ${formatStats(pair)}; against the picture as loaded (per pixel, not asserted): ${formatStats(pixelStats(original, converted, { clear: out.background }))}; mean luminance (linear) ${luminance.converted.toFixed(4)} converted vs ${luminance.original.toFixed(4)} as loaded, ratio ${ratio.toFixed(3)}`,
      );
      expect(out.errors, `${model}: WebGL errors`).toEqual([]);
      expect(out.count).toBe(1);
      // The metal (suzi: white, rough 1) reflects the sky: its envMap, reflectivity 1 × intensity 0.8.
      // The plastics are left to the renderer, which lights their diffuse by it (as MeshPhongMaterial's).
      const metal = model === 'suzi';
      expect(out.reflections[0].envMap, `${model}: the sky is its envMap`).toBe(metal);
      if (metal) expect(out.reflections[0].reflectivity).toBeCloseTo(0.8, 6);
      expect(pair.coverage, `${model}: the model covers enough of the frame`).toBeGreaterThan(0.05);
      // measured: max 0/255 for all three (ours takes the cube envMap and AddOperation as three's does)
      expect(pair.max, `${model}: MeshPhongMaterial vs ours, max ≤ 1/255 (${formatStats(pair)})`).toBeLessThanOrEqual(1);
      // As bright as three's MeshStandardMaterial under the same sky and lights, within 15%.
      // Measured (converted / as loaded, linear): pmndrs 1.020, bunny 1.029, suzi 0.864 (Phong
      // reflects the sky sharp, three blurs it at roughness 1: the sun's glow lands elsewhere).
      expect(ratio, `${model}: mean luminance converted / as loaded`).toBeGreaterThanOrEqual(0.85);
      expect(ratio, `${model}: mean luminance converted / as loaded`).toBeLessThanOrEqual(1.15);
      expectQuietPage();
    });
  }
});
