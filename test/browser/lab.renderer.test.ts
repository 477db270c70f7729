import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { chromium, type Page } from 'playwright-core';
import { inject } from 'vitest';
import { writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { assertWebGPU } from './harness/page';
import { BACKEND_TEXT } from '../../src/lab/core/rendererSwitch';

// The lab's renderer switch (src/lab/core/rendererSwitch.ts): each page's default view drawn by
// WebGLRenderer with the GLSL classes and by WebGPURenderer with the node classes, read off the
// canvas that drew it, must be the same picture: p99 ≤ 2/255 and max ≤ 8/255 of the per-pixel
// largest channel difference. Once on WebGPURenderer's WebGL 2 backend (the ordinary test
// Chromium has no WebGPU adapter), once on native WebGPU (the WebGPU Chromium).

const START_TIMEOUT = 180_000;
const PAGES = ['lighting', 'procedural', 'textures', 'scene'] as const;
/**
 * With MSAA (Lighting, Textures, Scene), WebGPURenderer resolves the samples in its linear
 * frame buffer and converts to sRGB after; WebGLRenderer's materials write sRGB and the canvas
 * resolves those. Edge pixels (silhouettes, shadow edges) then differ by up to ~1/5 of the
 * step: bounded by p99 and the mean over all pixels, and by max ≤ 8/255 off the edges.
 */
const MEAN_BOUND = 0.25;
/**
 * Native WebGPU on the Scene page: its shadow maps are filtered by WebGPU's comparison sampler
 * and its specular highlights follow the WGSL derivatives, so smooth pixels at a contact
 * shadow and a glossy highlight of suzi differ by up to 15/255 (measured); p99 and the mean keep
 * their bounds.
 */
const NATIVE_SMOOTH_MAX: Partial<Record<(typeof PAGES)[number], number>> = { scene: 16 };
/**
 * The Textures page's default compares with 'no filtering' (nearest / nearest): three r187
 * declares no sampler for such a texture in WGSL (it is "unfilterable") but TextureNodeMaterial
 * samples it with .bias(), and textureSampleBias needs one: the left half's pipeline is invalid.
 */
/**
 * Known to fail, asserted to fail (it.fails: the day it is fixed, this test says so). On native
 * WebGPU, three r187 declares no WGSL sampler for a texture with NearestFilter both ways and
 * loads its texels instead; TextureNodeMaterial's biased sample of it is then invalid, and the
 * Textures page's left half ('no filtering') is not drawn. Sampling it unbiased, three's
 * texel-load path drew the checks about six times too dense (repeat 6): not understood yet.
 */
const KNOWN_NATIVE_FAILURES: Partial<Record<(typeof PAGES)[number], string>> = {
  textures: 'TextureNodeMaterial samples a nearest/nearest texture (no sampler in three’s WGSL)',
};
type Picture = { width: number; height: number; data: Uint8Array };

/**
 * Installed before the lab loads: after any animation-frame callback that drew (a WebGL draw
 * call or a WebGPU submit), when asked, the canvas that draws is copied in that same task (a
 * WebGPU canvas read in a later task reads back zeros).
 */
function captureHook() {
  const w = window as unknown as { __want?: boolean; __picture?: { width: number; height: number; data: string }; __drew?: boolean };
  const drew = () => void (w.__drew = true);
  for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced'] as const) {
    const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
    const f = proto[name];
    proto[name] = function (this: unknown, ...a: unknown[]) {
      drew();
      return f.apply(this, a);
    };
  }
  const queue = (globalThis as unknown as { GPUQueue?: { prototype: { submit(...a: unknown[]): unknown } } }).GPUQueue;
  if (queue) {
    const submit = queue.prototype.submit;
    queue.prototype.submit = function (this: unknown, ...a: unknown[]) {
      drew();
      return submit.apply(this, a);
    };
  }
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) =>
    raf((t) => {
      w.__drew = false;
      cb(t);
      if (!w.__want || !w.__drew) return;
      const host = document.querySelector<HTMLElement>('.lab-viewport')!;
      const gpu = host.dataset.backend?.startsWith('webgpu') && host.querySelector<HTMLCanvasElement>('canvas.lab-canvas-webgpu');
      const source = gpu || host.querySelector<HTMLCanvasElement>('canvas.lab-canvas')!;
      const copy = Object.assign(document.createElement('canvas'), { width: source.width, height: source.height });
      const ctx = copy.getContext('2d', { willReadFrequently: true })!;
      ctx.drawImage(source, 0, 0);
      const bytes = new Uint8Array(ctx.getImageData(0, 0, copy.width, copy.height).data.buffer);
      let s = '';
      for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      w.__picture = { width: copy.width, height: copy.height, data: btoa(s) };
      w.__want = false;
    });
}

async function openLabIn(endpoint: 'wsEndpoint' | 'wsEndpointWebGPU') {
  const browser = await chromium.connect(inject(endpoint));
  const page = await browser.newPage({ viewport: { width: 1100, height: 720 } });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.addInitScript(captureHook);
  await page.goto(`${inject('baseURL')}/src/lab/index.html#/lighting`, { waitUntil: 'commit', timeout: START_TIMEOUT });
  await page.waitForFunction(() => !!document.body.dataset.rendered, null, { timeout: START_TIMEOUT });
  return { browser, page, errors };
}

/** Opens `hash`, waits for the page's rendered signal and for `backend` drawing, then reads the next frame that draws. */
async function pictureAt(page: Page, hash: string, backend: string): Promise<Picture> {
  await page.evaluate((h) => {
    if (location.hash === new URL(h, location.href).hash) return;
    delete document.body.dataset.rendered;
    location.hash = h;
  }, hash);
  const id = hash.slice(2).split('?')[0];
  await page.waitForFunction((i) => document.body.dataset.rendered === i, id, { timeout: START_TIMEOUT });
  await page.waitForFunction((b) => document.querySelector<HTMLElement>('.lab-viewport')?.dataset.backend === b, backend, { timeout: START_TIMEOUT });
  return capture(page);
}

async function capture(page: Page): Promise<Picture> {
  // Two frames drawn by the backend first: a node material's first frame may still build.
  for (let i = 0; i < 3; i++) {
    await page.evaluate(() => ((window as unknown as { __want: boolean }).__want = true));
    await page.waitForFunction(() => !(window as unknown as { __want: boolean }).__want, null, { timeout: START_TIMEOUT });
  }
  const p = await page.evaluate(() => (window as unknown as { __picture: { width: number; height: number; data: string } }).__picture);
  return { width: p.width, height: p.height, data: new Uint8Array(Buffer.from(p.data, 'base64')) };
}

/** Luma range over the 5×5 neighbourhood of each pixel: high at silhouettes, texture and shadow edges. */
function edges(p: Picture): Float32Array {
  const { width: w, height: h, data } = p;
  const luma = new Float32Array(w * h);
  for (let i = 0; i < w * h; i++) luma[i] = 0.2126 * data[4 * i] + 0.7152 * data[4 * i + 1] + 0.0722 * data[4 * i + 2];
  const range = new Float32Array(w * h);
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      let lo = Infinity;
      let hi = -Infinity;
      for (let dy = -2; dy <= 2; dy++)
        for (let dx = -2; dx <= 2; dx++) {
          const v = luma[Math.min(h - 1, Math.max(0, y + dy)) * w + Math.min(w - 1, Math.max(0, x + dx))];
          lo = Math.min(lo, v);
          hi = Math.max(hi, v);
        }
      range[y * w + x] = hi - lo;
    }
  return range;
}

/** A smooth pixel: its 5×5 neighbourhood varies by at most this much luma (/255) in both pictures. */
const SMOOTH = 8;

/**
 * The per-pixel largest channel difference, /255: its 99th percentile, mean and maximum over
 * every pixel, and the maximum over the smooth ones (off silhouettes and edges).
 */
function difference(a: Picture, b: Picture) {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  const ea = edges(a);
  const eb = edges(b);
  const d = new Float64Array(a.width * a.height);
  let smoothMax = 0;
  let smooth = 0;
  for (let i = 0; i < d.length; i++) {
    d[i] = Math.max(...[0, 1, 2].map((c) => Math.abs(a.data[4 * i + c] - b.data[4 * i + c])));
    if (ea[i] > SMOOTH || eb[i] > SMOOTH) continue;
    smooth++;
    smoothMax = Math.max(smoothMax, d[i]);
  }
  const mean = d.reduce((s, x) => s + x, 0) / d.length;
  const sorted = d.slice().sort();
  // a picture that is all background (nothing drawn) would match trivially
  const drawn = new Set<number>();
  for (let i = 0; i < a.data.length; i += 4 * 97) drawn.add((a.data[i] << 16) | (a.data[i + 1] << 8) | a.data[i + 2]);
  return {
    p99: sorted[Math.floor(0.99 * (sorted.length - 1))],
    max: sorted[sorted.length - 1],
    mean: +mean.toFixed(3),
    smoothMax,
    smoothShare: +(smooth / d.length).toFixed(3),
    colours: drawn.size,
  };
}

/** The two pictures and their difference (×8) as PNGs, to look at (LAB_RENDERER_DUMP=folder). */
function dump(prefix: string, a: Picture, b: Picture): void {
  const diff = new Uint8Array(a.data.length);
  for (let i = 0; i < a.data.length; i += 4) {
    for (let c = 0; c < 3; c++) diff[i + c] = Math.min(255, 8 * Math.abs(a.data[i + c] - b.data[i + c]));
    diff[i + 3] = 255;
  }
  for (const [name, data] of [['webgl', a.data], ['gpu', b.data], ['diff', diff]] as const) {
    const png = new PNG({ width: a.width, height: a.height });
    png.data = Buffer.from(data);
    writeFileSync(`${prefix}-${name}.png`, PNG.sync.write(png));
  }
}

function suite(endpoint: 'wsEndpoint' | 'wsEndpointWebGPU', backend: 'webgpu-webgl2' | 'webgpu', text: string) {
  let lab: Awaited<ReturnType<typeof openLabIn>>;
  beforeAll(async () => {
    lab = await openLabIn(endpoint);
    if (backend === 'webgpu') await assertWebGPU(lab.page);
  }, START_TIMEOUT);
  afterAll(async () => lab?.browser.close());

  for (const id of PAGES) {
    const known = backend === 'webgpu' ? KNOWN_NATIVE_FAILURES[id] : undefined;
    (known ? it.fails : it)(`${id}: the default view is the same picture with WebGPU (${backend}) as with WebGL${known ? ` — fails until fixed: ${known}` : ''}`, async () => {
      lab.errors.length = 0;
      const gl = await pictureAt(lab.page, `#/${id}`, 'webgl');
      const gpu = await pictureAt(lab.page, `#/${id}?renderer=WebGPU`, backend);
      const d = difference(gl, gpu);
      if (process.env.LAB_RENDERER_DUMP) dump(`${process.env.LAB_RENDERER_DUMP}/${id}-${backend}`, gl, gpu);
      console.log(`${id} ${backend}: p99 ${d.p99}/255, mean ${d.mean}/255, max ${d.max}/255; off edges (${(100 * d.smoothShare).toFixed(1)}% of the pixels) max ${d.smoothMax}/255`);
      expect(d.colours).toBeGreaterThan(8);
      expect(await lab.page.locator('.view-notice').textContent()).toContain(text);
      expect(d.p99).toBeLessThanOrEqual(2);
      expect(d.mean).toBeLessThanOrEqual(MEAN_BOUND);
      expect(d.smoothMax).toBeLessThanOrEqual(backend === 'webgpu' ? (NATIVE_SMOOTH_MAX[id] ?? 8) : 8);
      expect(d.smoothShare).toBeGreaterThan(0.75);
      // Without MSAA (the Procedural page) nothing is resolved differently: every pixel within 8/255.
      if (id === 'procedural') expect(d.max).toBeLessThanOrEqual(8);
      expect(lab.errors).toEqual([]);
    }, 600_000);
  }
}

describe('the renderer switch, WebGPURenderer on its WebGL 2 backend', () => suite('wsEndpoint', 'webgpu-webgl2', BACKEND_TEXT.fallback));
describe('the renderer switch, native WebGPU', () => suite('wsEndpointWebGPU', 'webgpu', BACKEND_TEXT.native));

describe('the renderer control', () => {
  let lab: Awaited<ReturnType<typeof openLabIn>>;
  beforeAll(async () => {
    lab = await openLabIn('wsEndpoint');
  }, START_TIMEOUT);
  afterAll(async () => lab?.browser.close());
  const backendNow = () => lab.page.evaluate(() => document.querySelector<HTMLElement>('.lab-viewport')!.dataset.backend);
  const waitBackend = (b: string) => lab.page.waitForFunction((x) => document.querySelector<HTMLElement>('.lab-viewport')?.dataset.backend === x, b, { timeout: START_TIMEOUT });
  const select = () => lab.page.locator('.lil-controller[data-option="renderer"] select');

  it('round-trips through the URL, and switching back restores WebGL with no console errors', async () => {
    const before = await pictureAt(lab.page, '#/procedural', 'webgl');
    expect(await select().inputValue()).toBe('WebGL');
    await select().selectOption('WebGPU');
    await waitBackend('webgpu-webgl2');
    expect(await lab.page.evaluate(() => location.hash)).toMatch(/[?&]renderer=WebGPU(&|$)/);
    expect(await lab.page.locator('.view-notice').textContent()).toContain(BACKEND_TEXT.fallback);
    // Restored from the URL: a reload draws with WebGPURenderer again, the control says so.
    await lab.page.reload({ waitUntil: 'commit' });
    await lab.page.waitForFunction(() => document.body.dataset.rendered === 'procedural', null, { timeout: START_TIMEOUT });
    await waitBackend('webgpu-webgl2');
    expect(await select().inputValue()).toBe('WebGPU');
    await select().selectOption('WebGL');
    await waitBackend('webgl');
    // The link gave the key, so it stays written (pageState's rule for a link's own keys): now WebGL.
    expect(await lab.page.evaluate(() => location.hash)).toMatch(/[?&]renderer=WebGL(&|$)/);
    expect(await lab.page.locator('canvas.lab-canvas-webgpu').count()).toBe(0);
    expect(await lab.page.locator('.view-notice').textContent()).not.toContain('Renderer');
    const after = await capture(lab.page);
    expect(difference(before, after).max).toBe(0);
    expect(await backendNow()).toBe('webgl');
    expect(lab.errors).toEqual([]);
  }, 600_000);

  it('says in words what the WebGPU picture leaves out, and keeps drawing', async () => {
    await pictureAt(lab.page, '#/procedural?renderer=WebGPU&overlay=error', 'webgpu-webgl2');
    expect(await lab.page.locator('.view-notice').textContent()).toContain('The error overlay has no WebGPU version yet');
    // The lecture's own shader is a ShaderMaterial: no node twin; the page says so.
    await pictureAt(lab.page, '#/procedural?renderer=WebGPU&shader=lecture', 'webgpu-webgl2');
    await lab.page.waitForFunction(() => /has no node material yet/.test(document.querySelector('.view-notice')?.textContent ?? ''), null, { timeout: 60_000 });
    expect(lab.errors).toEqual([]);
  }, 600_000);
});
