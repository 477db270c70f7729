// Evaluates a demo's claim (src/lab/core/page.ts, DemoClaim) on the lab's own canvas pixels.
// Pictures are read from the canvas's drawing buffer (toDataURL: no labels or overlays on
// top), once the page has raised its rendered signal (document.body.dataset.rendered = the
// page id) for the state asked for — never after a fixed timeout.
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import type { ClaimRect, ClaimRegion, ClaimRGB, DemoClaim, Preset } from '../../../src/lab/core/page';
import { srgbToLinear } from '../../../src/reference/output';
import { LEVEL_COLORS } from '../../../src/reference/texture/levelColor';

export interface Picture {
  width: number;
  height: number;
  /** RGBA bytes, top row first. */
  data: Uint8Array;
}

export interface Verdict {
  pass: boolean;
  /** What was measured, against what was claimed. */
  measured: string;
}

const SIGNAL_TIMEOUT = 150_000;

/** Opens `#/<pageId>?<query>` and returns the canvas once the page says it has drawn that state. */
export async function renderedPicture(page: Page, pageId: string, query: URLSearchParams): Promise<Picture> {
  const hash = `#/${pageId}?${query.toString()}`;
  await page.evaluate((h) => {
    const target = new URL(h, location.href).hash;
    if (location.hash === target && document.body.dataset.rendered) return;
    delete document.body.dataset.rendered;
    location.hash = h;
  }, hash);
  await page.waitForFunction((id) => document.body.dataset.rendered === id, pageId, { timeout: SIGNAL_TIMEOUT });
  const url = await page.evaluate(() => document.querySelector<HTMLCanvasElement>('.lab-viewport canvas')!.toDataURL('image/png'));
  const png = PNG.sync.read(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/** The URL state a region's picture is drawn from. */
export function regionQuery(preset: Preset, presets: readonly Preset[], region: ClaimRegion): URLSearchParams {
  const r = isRect(region) ? { rect: region } : region;
  const base = r.demo ? presets.find((p) => p.id === r.demo) : preset;
  if (!base) throw new Error(`claim of ${preset.id}: no demo "${r.demo}"`);
  return new URLSearchParams({ demo: base.id, ...base.state, ...(r.with ?? {}) });
}

function isRect(region: ClaimRegion): region is ClaimRect {
  return Array.isArray(region);
}

/** Every picture a claim needs, keyed by its query string. */
export function queriesOf(claim: DemoClaim, preset: Preset, presets: readonly Preset[]): URLSearchParams[] {
  const out = new Map<string, URLSearchParams>();
  const add = (r: ClaimRegion) => {
    const q = regionQuery(preset, presets, r);
    out.set(q.toString(), q);
  };
  const visit = (c: DemoClaim): void => {
    switch (c.kind) {
      case 'all':
        return c.of.forEach(visit);
      case 'pixelEquals':
        return add([0, 0, 1, 1]);
      case 'edgeWidth':
      case 'onlyColors':
      case 'meanLevel':
      case 'brightestAt':
      case 'saturation':
        return add(c.region);
      default:
        add(c.a);
        add(c.b);
    }
  };
  visit(claim);
  return [...out.values()];
}

// --- measurements -------------------------------------------------------------------------

interface Crop {
  width: number;
  height: number;
  /** RGB bytes, row by row. */
  rgb: number[];
  /** Where it sits on its picture (pixels), and the picture's size. */
  x0?: number;
  y0?: number;
  picture?: { width: number; height: number };
}

function crop(pic: Picture, rect: ClaimRect, mirror = false): Crop {
  const x0 = Math.max(0, Math.round(rect[0] * pic.width));
  const x1 = Math.min(pic.width, Math.max(x0 + 1, Math.round(rect[2] * pic.width)));
  const y0 = Math.max(0, Math.round(rect[1] * pic.height));
  const y1 = Math.min(pic.height, Math.max(y0 + 1, Math.round(rect[3] * pic.height)));
  const rgb: number[] = [];
  for (let y = y0; y < y1; y++) {
    for (let i = 0; i < x1 - x0; i++) {
      const x = mirror ? x1 - 1 - i : x0 + i;
      const o = (y * pic.width + x) * 4;
      rgb.push(pic.data[o], pic.data[o + 1], pic.data[o + 2]);
    }
  }
  return { width: x1 - x0, height: y1 - y0, rgb, x0, y0, picture: { width: pic.width, height: pic.height } };
}

const luma = (r: number, g: number, b: number) => 0.2126 * r + 0.7152 * g + 0.0722 * b;

function lumaStats(c: Crop): { mean: number; std: number } {
  let s = 0;
  let s2 = 0;
  const n = c.rgb.length / 3;
  for (let i = 0; i < c.rgb.length; i += 3) {
    const l = luma(c.rgb[i], c.rgb[i + 1], c.rgb[i + 2]);
    s += l;
    s2 += l * l;
  }
  const mean = s / n;
  return { mean, std: Math.sqrt(Math.max(0, s2 / n - mean * mean)) };
}

function rmse(a: Crop, b: Crop): number {
  const w = Math.min(a.width, b.width);
  const h = Math.min(a.height, b.height);
  let s = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      for (let c = 0; c < 3; c++) {
        const d = a.rgb[(y * a.width + x) * 3 + c] - b.rgb[(y * b.width + x) * 3 + c];
        s += d * d;
      }
    }
  }
  return Math.sqrt(s / (w * h * 3));
}

const near = (c: Crop, i: number, rgb: ClaimRGB, tol: number) =>
  Math.abs(c.rgb[i] - rgb[0]) <= tol && Math.abs(c.rgb[i + 1] - rgb[1]) <= tol && Math.abs(c.rgb[i + 2] - rgb[2]) <= tol;

/** Mean width in pixels of the transitions between two colours along the rows (only those leaving colors[from], if given), and how many there were. */
function edgeWidths(c: Crop, colors: readonly [ClaimRGB, ClaimRGB], tol: number, from?: 0 | 1): { mean: number; count: number } {
  let sum = 0;
  let count = 0;
  for (let y = 0; y < c.height; y++) {
    let last = -1; // class of the last pure pixel (0 or 1), -1 none yet
    let mids = 0;
    for (let x = 0; x < c.width; x++) {
      const i = (y * c.width + x) * 3;
      const k = near(c, i, colors[0], tol) ? 0 : near(c, i, colors[1], tol) ? 1 : -1;
      if (k === -1) {
        mids++;
        continue;
      }
      if (last !== -1 && k !== last && (from === undefined || last === from)) {
        sum += mids;
        count++;
      }
      last = k;
      mids = 0;
    }
  }
  return { mean: count ? sum / count : NaN, count };
}

/** The mip level a mip-colour / heat-map pixel shows (levelColor's palette, blended between neighbours), or null if it is not one. */
function levelOf(r: number, g: number, b: number): number | null {
  const p = [r, g, b].map((v) => srgbToLinear(v / 255));
  let best = Infinity;
  let level = 0;
  for (let i = 0; i + 1 < LEVEL_COLORS.length; i++) {
    const a = LEVEL_COLORS[i];
    const d = [0, 1, 2].map((k) => LEVEL_COLORS[i + 1][k] - a[k]);
    const dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const t = Math.min(1, Math.max(0, ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1] + (p[2] - a[2]) * d[2]) / dd));
    const e = Math.hypot(p[0] - a[0] - t * d[0], p[1] - a[1] - t * d[1], p[2] - a[2] - t * d[2]);
    if (e < best) {
      best = e;
      level = i + t;
    }
  }
  return best < 0.06 ? level : null;
}

function meanLevel(c: Crop): { mean: number; share: number } {
  let s = 0;
  let n = 0;
  for (let i = 0; i < c.rgb.length; i += 3) {
    const l = levelOf(c.rgb[i], c.rgb[i + 1], c.rgb[i + 2]);
    if (l === null) continue;
    s += l;
    n++;
  }
  return { mean: n ? s / n : NaN, share: n / (c.rgb.length / 3) };
}

const f = (x: number, d = 2) => x.toFixed(d);

/** The centroid (picture pixels, pixel centres) of a crop's pixels within 3 of its peak luma. */
function brightestSpot(c: Crop): { x: number; y: number } {
  const l: number[] = [];
  for (let i = 0; i < c.rgb.length; i += 3) l.push(luma(c.rgb[i], c.rgb[i + 1], c.rgb[i + 2]));
  let peak = -Infinity;
  for (const v of l) peak = Math.max(peak, v);
  let sx = 0;
  let sy = 0;
  let n = 0;
  l.forEach((v, i) => {
    if (v < peak - 3) return;
    sx += i % c.width;
    sy += Math.floor(i / c.width);
    n++;
  });
  return { x: c.x0! + sx / n + 0.5, y: c.y0! + sy / n + 0.5 };
}

/** Evaluates a claim; `picture` gives the picture of a region's state (see regionQuery). */
export function evaluateClaim(claim: DemoClaim, region: (r: ClaimRegion) => Crop, pixel: (at: readonly [number, number]) => ClaimRGB): Verdict {
  switch (claim.kind) {
    case 'all': {
      const vs = claim.of.map((c) => evaluateClaim(c, region, pixel));
      return { pass: vs.every((v) => v.pass), measured: vs.map((v) => `${v.pass ? '✓' : '✗'} ${v.measured}`).join('; ') };
    }
    case 'pixelEquals': {
      const got = pixel(claim.at);
      const off = Math.max(...got.map((v, i) => Math.abs(v - claim.rgb[i])));
      return { pass: off <= claim.tolerance, measured: `pixel (${claim.at.join(', ')}) = (${got.join(', ')}), ${claim.formula} = (${claim.rgb.join(', ')}): off by ${off} (≤ ${claim.tolerance})` };
    }
    case 'regionDarker': {
      const a = lumaStats(region(claim.a)).mean;
      const b = lumaStats(region(claim.b)).mean;
      return { pass: b - a >= claim.by, measured: `mean luma ${f(a, 1)} vs ${f(b, 1)}: darker by ${f(b - a, 1)} (≥ ${claim.by})` };
    }
    case 'regionCalmer': {
      const a = lumaStats(region(claim.a)).std;
      const b = lumaStats(region(claim.b)).std;
      return { pass: b - a >= claim.by, measured: `luma std ${f(a, 1)} vs ${f(b, 1)}: calmer by ${f(b - a, 1)} (≥ ${claim.by})` };
    }
    case 'regionsDiffer': {
      const e = rmse(region(claim.a), region(claim.b));
      return { pass: e >= claim.rmse, measured: `RMSE ${f(e)} (≥ ${claim.rmse})` };
    }
    case 'regionsMatch': {
      const e = rmse(region(claim.a), region(claim.b));
      return { pass: e <= claim.rmse, measured: `RMSE ${f(e)} (≤ ${claim.rmse})` };
    }
    case 'edgeWidth': {
      const { mean, count } = edgeWidths(region(claim.region), claim.colors, claim.tolerance, claim.from);
      const pass = count >= 10 && (claim.min === undefined || mean >= claim.min) && (claim.max === undefined || mean <= claim.max);
      const which = claim.from === undefined ? '' : ` leaving colour ${claim.from + 1}`;
      return { pass, measured: `edges${which} ${f(mean)} px wide on average over ${count} crossings (${claim.min ?? 0} … ${claim.max ?? '∞'})` };
    }
    case 'onlyColors': {
      const c = region(claim.region);
      let n = 0;
      for (let i = 0; i < c.rgb.length; i += 3) if (claim.colors.some((rgb) => near(c, i, rgb, claim.tolerance))) n++;
      const share = n / (c.rgb.length / 3);
      return { pass: share >= claim.atLeast, measured: `${f(share * 100, 1)}% of the pixels are one of the colours (≥ ${claim.atLeast * 100}%)` };
    }
    case 'finerLevels': {
      const a = meanLevel(region(claim.a));
      const b = meanLevel(region(claim.b));
      const pass = a.share > 0.5 && b.share > 0.5 && b.mean - a.mean >= claim.by;
      return { pass, measured: `mean level ${f(a.mean)} vs ${f(b.mean)}: finer by ${f(b.mean - a.mean)} (≥ ${claim.by}; ${f(a.share * 100, 0)}%/${f(b.share * 100, 0)}% of pixels read)` };
    }
    case 'levelsMatch': {
      const a = meanLevel(region(claim.a));
      const b = meanLevel(region(claim.b));
      const pass = a.share > 0.5 && b.share > 0.5 && Math.abs(a.mean - b.mean) <= claim.within;
      return { pass, measured: `mean level ${f(a.mean)} vs ${f(b.mean)}: apart by ${f(Math.abs(a.mean - b.mean))} (≤ ${claim.within}; ${f(a.share * 100, 0)}%/${f(b.share * 100, 0)}% of pixels read)` };
    }
    case 'levelShift': {
      const a = meanLevel(region(claim.a));
      const b = meanLevel(region(claim.b));
      const shift = b.mean - a.mean;
      const pass = a.share > 0.5 && b.share > 0.5 && Math.abs(shift - claim.by) <= claim.within;
      return { pass, measured: `mean level ${f(a.mean)} vs ${f(b.mean)}: coarser by ${f(shift)} (${claim.by} ± ${claim.within}; ${f(a.share * 100, 0)}%/${f(b.share * 100, 0)}% of pixels read)` };
    }
    case 'saturation': {
      const c = region(claim.region);
      let sum = 0;
      for (let i = 0; i < c.rgb.length; i += 3) {
        const hi = Math.max(c.rgb[i], c.rgb[i + 1], c.rgb[i + 2]);
        sum += hi ? (hi - Math.min(c.rgb[i], c.rgb[i + 1], c.rgb[i + 2])) / hi : 0;
      }
      const s = sum / (c.rgb.length / 3);
      const pass = (claim.min === undefined || s >= claim.min) && (claim.max === undefined || s <= claim.max);
      return { pass, measured: `mean saturation ${f(s, 3)} (${claim.min ?? 0} … ${claim.max ?? 1})` };
    }
    case 'brightestAt': {
      const c = region(claim.region);
      const { x, y } = brightestSpot(c);
      const [w, h] = [c.picture!.width, c.picture!.height];
      const off = Math.hypot(x - claim.at[0] * w, y - claim.at[1] * h);
      return { pass: off <= claim.within, measured: `brightest spot at (${f(x / w, 3)}, ${f(y / h, 3)}), ${claim.formula} at (${f(claim.at[0], 3)}, ${f(claim.at[1], 3)}): ${f(off, 1)} px apart (≤ ${claim.within})` };
    }
    case 'meanLevel': {
      const a = meanLevel(region(claim.region));
      const pass = a.share > 0.5 && a.mean >= claim.min && a.mean <= claim.max;
      return { pass, measured: `mean level ${f(a.mean)} (${claim.min} … ${claim.max}; ${f(a.share * 100, 0)}% of pixels read)` };
    }
  }
}

/** Opens every picture the claim needs (in order, each on its rendered signal) and evaluates it. */
export async function checkClaim(page: Page, pageId: string, preset: Preset, presets: readonly Preset[]): Promise<Verdict> {
  const claim = preset.claim;
  if (!claim) return { pass: false, measured: 'no claim' };
  const pictures = new Map<string, Picture>();
  for (const q of queriesOf(claim, preset, presets)) pictures.set(q.toString(), await renderedPicture(page, pageId, q));
  const pictureOf = (r: ClaimRegion) => pictures.get(regionQuery(preset, presets, r).toString())!;
  const own = pictureOf([0, 0, 1, 1]) ?? pictures.values().next().value!;
  return evaluateClaim(
    claim,
    (r) => {
      const rect = isRect(r) ? r : r.rect;
      return crop(pictureOf(r), rect, !isRect(r) && !!r.mirror);
    },
    (at) => {
      const x = Math.min(own.width - 1, Math.floor(at[0] * own.width));
      const y = Math.min(own.height - 1, Math.floor(at[1] * own.height));
      const o = (y * own.width + x) * 4;
      return [own.data[o], own.data[o + 1], own.data[o + 2]];
    },
  );
}
