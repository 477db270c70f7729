// The lab's shared view (src/lab/core: orbitCamera, magnifier, splitView): the camera kept
// across demo changes, Reset view, orbit kept above the plane, the pixel magnifier, the
// divider's keyboard, and the side-by-side and two-cameras layouts. Pictures are read once the
// page has raised its rendered signal, then after whole animation frames — never after a timeout.
import { chromium, type Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { presets as lightingPresets } from '../../src/lab/pages/lighting/presets';
import { presets as proceduralPresets } from '../../src/lab/pages/procedural/presets';

interface Picture {
  width: number;
  height: number;
  data: Uint8Array;
}
const SIGNAL_TIMEOUT = 150_000;

const decode = (png: Buffer): Picture => {
  const p = PNG.sync.read(png);
  return { width: p.width, height: p.height, data: new Uint8Array(p.data) };
};

/** Waits for `n` animation frames of the page (the view draws one picture per frame). */
const frames = (page: Page, n = 3) =>
  page.evaluate((count) => new Promise<void>((done) => { const step = (k: number) => (k ? requestAnimationFrame(() => step(k - 1)) : done()); step(count); }), n);

/** The canvas's drawing buffer (no labels or tools on top). */
async function drawn(page: Page): Promise<Picture> {
  await frames(page);
  const url = await page.evaluate(() => document.querySelector<HTMLCanvasElement>('.lab-viewport canvas, #host canvas')!.toDataURL('image/png'));
  return decode(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
}

/** Goes to `#/<id>?<query>` (a remount, as the demo menu does) and waits for the page's rendered signal. */
async function open(page: Page, id: string, query: Record<string, string>): Promise<void> {
  const hash = `#/${id}?${new URLSearchParams(query).toString()}`;
  await page.evaluate((h) => {
    delete document.body.dataset.rendered;
    location.hash = h;
  }, hash);
  await page.waitForFunction((pid) => document.body.dataset.rendered === pid, id, { timeout: SIGNAL_TIMEOUT });
}

/** Largest channel difference between two pictures of one size, /255. */
function maxDiff(a: Picture, b: Picture, columns: [number, number] = [0, a.width]): number {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let m = 0;
  for (let y = 0; y < a.height; y++)
    for (let x = columns[0]; x < columns[1]; x++)
      for (let c = 0; c < 3; c++) m = Math.max(m, Math.abs(a.data[(y * a.width + x) * 4 + c] - b.data[(y * a.width + x) * 4 + c]));
  return m;
}

const press = async (page: Page, key: string, times = 1) => {
  for (let i = 0; i < times; i++) await page.keyboard.press(key);
};

/**
 * A page of its own in the shared Chromium (a fresh tab: nothing kept from other tests), with
 * time for a cold Vite transform on a loaded machine. Fails, never skips, without WebGL2.
 */
async function openTab(path: string, size = { width: 1280, height: 800 }) {
  const browser = await chromium.connect(inject('wsEndpoint'));
  const page = await browser.newPage({ viewport: size });
  page.setDefaultTimeout(SIGNAL_TIMEOUT);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${inject('baseURL')}${path}`);
  expect(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')), 'WebGL2').toBe(true);
  return { page, errors, close: () => browser.close() };
}
type Tab = Awaited<ReturnType<typeof openTab>>;

const demoQuery = (p: { id: string; state: Record<string, string> }) => ({ demo: p.id, ...p.state });

describe('the camera on the Lighting page', () => {
  let lab: Tab;
  beforeAll(async () => {
    lab = await openTab('/src/lab/index.html#/lighting');
  });
  afterAll(async () => lab?.close());

  // Two demos that share the page's home viewpoint (no view of their own).
  const ownView = (p: (typeof lightingPresets)[number]) => p.ownCamera || ['azimuth', 'elevation', 'probe'].some((k) => k in p.state);
  const [first, second] = lightingPresets.filter((p) => !ownView(p));

  it('keeps the view orbited by keyboard across a demo change, and Reset view brings the home view back', async () => {
    const page = lab.page;
    await open(page, 'lighting', demoQuery(second));
    const secondHome = await drawn(page);
    await open(page, 'lighting', demoQuery(first));
    const home = await drawn(page);

    await page.focus('.lab-viewport canvas');
    await press(page, 'ArrowLeft', 6);
    await press(page, 'ArrowUp', 3);
    const orbited = await drawn(page);
    expect(maxDiff(home, orbited), 'the keys orbit').toBeGreaterThan(40);

    await open(page, 'lighting', demoQuery(second));
    const secondKept = await drawn(page);
    expect(maxDiff(secondHome, secondKept), 'the other demo is seen from the orbited view').toBeGreaterThan(20);
    await open(page, 'lighting', demoQuery(first));
    expect(maxDiff(orbited, await drawn(page)), 'back on the first demo: the same view').toBeLessThanOrEqual(2);

    await page.click('.view-reset');
    expect(maxDiff(home, await drawn(page)), 'Reset view: the freshly mounted picture').toBeLessThanOrEqual(2);

    // The keyboard's reset (R) too, and a reset view is not kept for the next demo.
    await page.focus('.lab-viewport canvas');
    await press(page, 'ArrowRight', 4);
    expect(maxDiff(home, await drawn(page))).toBeGreaterThan(40);
    await press(page, 'r');
    expect(maxDiff(home, await drawn(page))).toBeLessThanOrEqual(2);
    await open(page, 'lighting', demoQuery(second));
    expect(maxDiff(secondHome, await drawn(page))).toBeLessThanOrEqual(2);
    // The view kept for the second demo was the camera's very position: the same keys from its home reach it.
    await page.focus('.lab-viewport canvas');
    await press(page, 'ArrowLeft', 6);
    await press(page, 'ArrowUp', 3);
    expect(maxDiff(secondKept, await drawn(page))).toBeLessThanOrEqual(2);
    await press(page, 'Home');
    expect(lab.errors).toEqual([]);
  });

  it('moves the divider with the arrow keys: its value and the picture', async () => {
    const page = lab.page;
    // The page's default compares ours (left) with MeshPhongMaterial (right); here across the divider.
    await open(page, 'lighting', { layout: 'split' });
    const divider = page.locator('.split-divider');
    await expect.poll(() => divider.getAttribute('role')).toBe('separator');
    expect(await divider.getAttribute('aria-orientation')).toBe('vertical');
    expect(await divider.getAttribute('aria-label')).toBeTruthy();
    expect([await divider.getAttribute('aria-valuemin'), await divider.getAttribute('aria-valuemax')]).toEqual(['5', '95']);
    expect(await divider.getAttribute('aria-valuenow')).toBe('50');
    const before = await drawn(page);
    await divider.focus();
    await press(page, 'ArrowLeft', 5);
    expect(await divider.getAttribute('aria-valuenow')).toBe('40');
    const after = await drawn(page);
    const w = before.width;
    // Between 40 % and 50 % the right-hand material now draws; elsewhere nothing moved.
    expect(maxDiff(before, after, [Math.round(w * 0.4) + 1, Math.round(w * 0.5) - 1])).toBeGreaterThan(10);
    expect(maxDiff(before, after, [0, Math.round(w * 0.4) - 1])).toBeLessThanOrEqual(2);
    expect(maxDiff(before, after, [Math.round(w * 0.5) + 1, w])).toBeLessThanOrEqual(2);
    await page.keyboard.press('Shift+ArrowRight');
    expect(await divider.getAttribute('aria-valuenow')).toBe('50');
    await press(page, 'End');
    expect(await divider.getAttribute('aria-valuenow')).toBe('95');
    await press(page, 'Home');
    expect(await divider.getAttribute('aria-valuenow')).toBe('5');
    expect(await divider.evaluate((e) => e.matches(':focus-visible'))).toBe(true);
  });

  it('lays the sphere comparison side by side: two whole spheres, one per half', async () => {
    const page = lab.page;
    await open(page, 'lighting', { layout: 'side-by-side' });
    const p = await drawn(page);
    const half = Math.round(p.width / 2);
    for (const [x0, x1] of [[0, half], [half, p.width]]) {
      // The sphere: what is brighter than the page's background (#07080b), lit or in ambient light.
      let [minX, maxX, minY, maxY] = [Infinity, -Infinity, Infinity, -Infinity];
      for (let y = 0; y < p.height; y++)
        for (let x = x0; x < x1; x++) {
          const i = (y * p.width + x) * 4;
          if (p.data[i] + p.data[i + 1] + p.data[i + 2] > 36) [minX, maxX, minY, maxY] = [Math.min(minX, x), Math.max(maxX, x), Math.min(minY, y), Math.max(maxY, y)];
        }
      expect(minX, 'inside its half').toBeGreaterThan(x0 + 4);
      expect(maxX, 'inside its half').toBeLessThan(x1 - 4);
      expect(minY).toBeGreaterThan(4);
      expect(maxY).toBeLessThan(p.height - 4);
      // Round, not squeezed into half the width (the whole view's aspect in a half would make it
      // about half as wide as high): as wide as high, within the dark rim on the unlit side.
      expect(Math.abs(maxX - minX - (maxY - minY)) / (maxY - minY)).toBeLessThan(0.08);
    }
    expect(await page.locator('.split-label-left').isVisible()).toBe(true);
    expect(await page.locator('.split-label-right').isVisible()).toBe(true);
  });
});

describe('the Procedural page', () => {
  let lab: Tab;
  beforeAll(async () => {
    lab = await openTab('/src/lab/index.html#/procedural');
  });
  afterAll(async () => lab?.close());

  /** Fraction of the picture that is the page's background colour (#07080b) — the sky, or nothing. */
  const background = (p: Picture) => {
    let n = 0;
    for (let i = 0; i < p.data.length; i += 4) if (Math.abs(p.data[i] - 7) <= 3 && Math.abs(p.data[i + 1] - 8) <= 3 && Math.abs(p.data[i + 2] - 11) <= 3) n++;
    return n / (p.width * p.height);
  };

  it('never orbits under the plane', async () => {
    const page = lab.page;
    await open(page, 'procedural', {});
    const home = background(await drawn(page));
    expect(home).toBeLessThan(0.5);
    await page.focus('.lab-viewport canvas');
    // ArrowUp turns the view as dragging up does: the camera goes lower, towards the plane.
    for (let i = 0; i < 8; i++) {
      await press(page, 'ArrowUp', 5);
      expect(background(await drawn(page)), `after ${5 * (i + 1)} presses`).toBeLessThan(0.5);
    }
    await press(page, 'r');
    expect(Math.abs(background(await drawn(page)) - home)).toBeLessThan(0.01);
  });

  it('the magnifier shows the jaggies demo as a staircase of 4×4 blocks', async () => {
    const page = lab.page;
    const jaggies = proceduralPresets.find((p) => p.title === 'Note the jaggies');
    expect(jaggies).toBeDefined();
    // The demo without its own magnification: the toolbar's magnifier does it.
    const state = { ...jaggies!.state };
    delete state.pixelSize;
    await open(page, 'procedural', { demo: jaggies!.id, ...state, pixelSize: '1' });
    // What is on screen, the upscaling included; the labels and tools on top of the canvas hidden.
    const shot = async () => {
      const hide = await page.addStyleTag({ content: '.lab-viewport > :not(canvas) { visibility: hidden !important; }' });
      const picture = decode(await page.locator('.lab-viewport canvas').screenshot());
      await hide.evaluate((e) => (e as Element).remove());
      return picture;
    };
    await page.selectOption('.view-magnifier select', '1');
    await frames(page);
    const plain = await shot();
    await page.selectOption('.view-magnifier select', '4');
    await frames(page);
    const size = await page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('.lab-viewport canvas')!;
      return { buffer: c.width, css: c.clientWidth };
    });
    expect(size.buffer).toBe(Math.floor(size.css / 4));
    const magnified = await shot();
    // Runs of identical columns: a block n pixels wide repeats its column n times.
    const runs = (p: Picture) => {
      const same = (x: number) => {
        for (let y = 0; y < p.height; y++)
          for (let c = 0; c < 3; c++) if (Math.abs(p.data[(y * p.width + x) * 4 + c] - p.data[(y * p.width + x - 1) * 4 + c]) > 2) return false;
        return true;
      };
      const lengths: number[] = [];
      let run = 1;
      for (let x = 1; x < p.width; x++) {
        if (same(x)) run++;
        else {
          lengths.push(run);
          run = 1;
        }
      }
      lengths.sort((a, b) => a - b);
      return { median: lengths[lengths.length >> 1], shortest: lengths[0], count: lengths.length };
    };
    const m = runs(magnified);
    const q = runs(plain);
    expect(q.median, 'unmagnified: every column its own').toBe(1);
    expect(m.median, 'magnified: columns in runs of 4').toBeGreaterThanOrEqual(4);
    expect(m.shortest, 'no lone column (a 4.x scale gives runs of 4 and 5)').toBeGreaterThanOrEqual(3);
    expect(m.count).toBeGreaterThan(size.buffer * 0.8);
    await page.selectOption('.view-magnifier select', '1');
    expect(lab.errors).toEqual([]);
  });

  it('the wheel, + / − and the page\'s zoom setting are one value', async () => {
    const page = lab.page;
    await open(page, 'procedural', {});
    const zoomInUrl = () => page.evaluate(() => new URLSearchParams(location.hash.split('?')[1] ?? '').get('zoom'));
    const box = (await page.locator('.lab-viewport canvas').boundingBox())!;
    const before = await drawn(page);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel(0, -100); // one notch towards the screen: a quarter of a log2 step
    await expect.poll(zoomInUrl).toBe('0.25');
    expect(maxDiff(before, await drawn(page)), 'the picture is magnified').toBeGreaterThan(40);
    await page.focus('.lab-viewport canvas');
    await press(page, '+');
    await expect.poll(zoomInUrl).toBe('0.5');
    await press(page, '-', 3);
    await expect.poll(zoomInUrl).toBe('-0.25');
    await press(page, 'r');
    await expect.poll(zoomInUrl).toBe(null); // back to the default, which the URL leaves out
    expect(maxDiff(before, await drawn(page))).toBeLessThanOrEqual(2);
    expect(lab.errors).toEqual([]);
  });
});

describe('layouts (a page with only the view modules)', () => {
  let tab: Tab;
  beforeAll(async () => {
    tab = await openTab('/test/browser/view/index.html?layout=split', { width: 800, height: 400 });
  });
  afterAll(async () => tab?.close());

  const load = async (query: string) => {
    await tab.page.goto(`${inject('baseURL')}/test/browser/view/index.html?${query}`);
    await tab.page.waitForFunction(() => document.body.dataset.rendered === 'view', null, { timeout: SIGNAL_TIMEOUT });
    return drawn(tab.page);
  };

  /** The white disc(s) in columns [x0, x1): bounding box and area. */
  const disc = (p: Picture, x0: number, x1: number) => {
    let [minX, maxX, minY, maxY, area] = [Infinity, -Infinity, Infinity, -Infinity, 0];
    for (let y = 0; y < p.height; y++)
      for (let x = x0; x < x1; x++)
        if (p.data[(y * p.width + x) * 4] > 128) {
          area++;
          [minX, maxX, minY, maxY] = [Math.min(minX, x), Math.max(maxX, x), Math.min(minY, y), Math.max(maxY, y)];
        }
    return { minX, maxX, minY, maxY, area, cx: (minX + maxX) / 2, w: maxX - minX + 1, h: maxY - minY + 1 };
  };
  // A unit sphere 4 away under a 40° vertical field of view, 400 px high: its silhouette's radius.
  const RADIUS = (200 * Math.tan(Math.asin(1 / 4))) / Math.tan((20 * Math.PI) / 180);

  it('side-by-side shows two full, round spheres, one per half', async () => {
    const p = await load('layout=side-by-side');
    for (const [x0, x1] of [[0, 400], [400, 800]]) {
      const d = disc(p, x0, x1);
      expect(d.minX).toBeGreaterThan(x0 + 5);
      expect(d.maxX).toBeLessThan(x1 - 5);
      expect(Math.abs(d.cx - (x0 + x1) / 2)).toBeLessThanOrEqual(1.5);
      expect(Math.abs(d.w - 2 * RADIUS)).toBeLessThanOrEqual(3);
      expect(Math.abs(d.h - 2 * RADIUS)).toBeLessThanOrEqual(3);
      expect(Math.abs(d.area / (Math.PI * RADIUS * RADIUS) - 1)).toBeLessThan(0.03);
    }
    // (This page has none of the lab's stylesheet: whether each is shown is its display.)
    const display = (sel: string) => tab.page.locator(sel).evaluate((e) => getComputedStyle(e).display);
    expect(await display('.split-divider')).toBe('none');
    expect(await display('.split-label-right')).not.toBe('none');
    expect(await display('.split-gutter')).not.toBe('none');
  });

  it('split shows one sphere across the divider', async () => {
    const p = await load('layout=split');
    const d = disc(p, 0, 800);
    expect(Math.abs(d.cx - 400)).toBeLessThanOrEqual(1.5);
    expect(Math.abs(d.w - 2 * RADIUS)).toBeLessThanOrEqual(3);
    expect(await tab.page.locator('.split-divider').evaluate((e) => getComputedStyle(e).display)).not.toBe('none');
  });

  it('two-cameras shows the box from the front (left) and from 90° round (right)', async () => {
    const p = await load('layout=two-cameras&object=box');
    const at = (x: number, y: number) => Array.from(p.data.slice((y * p.width + x) * 4, (y * p.width + x) * 4 + 3));
    // three's box faces: +z red faces the first camera; turned 90° about y, the +x face (green).
    expect(at(200, 200)).toEqual([255, 0, 0]);
    expect(at(600, 200)).toEqual([0, 255, 0]);
    expect(await tab.page.locator('.split-label-right').textContent()).toContain('azimuth +90°');
  });
});
