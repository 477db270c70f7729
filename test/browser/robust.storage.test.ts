// Corrupt storage for every key the lab keeps (seeded, so that a failure replays): the camera
// view each page keeps for the tab (sessionStorage shading-lab.view.<page>), the pixel
// magnifier's choice (shading-lab.pixels) and the Exercises page's progress (localStorage
// shading-lab.exercises.v1). Each value, written before the page mounts, gives a page that
// draws (its rendered signal), throws nothing, creates nothing from the value and answers; a
// kept view that cannot be drawn is dropped with a note in words and the page draws its default.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { answers, frames, go, injected, markup, openTab, renders, rng, type LabTab } from './robustLab';

const SEED = 1806;
/** The pages whose camera view is kept for the tab (core/orbitCamera.ts, keyed by the page id). */
const ORBIT_PAGES = ['lighting', 'textures', 'procedural', 'scene', 'materials', 'editor'] as const;
const MARKER = 'pwnstore';

/** A kept view whose home matches nothing and whose view is `view`: an undrawable view is dropped whatever its home. */
const keptView = (position: unknown, target: unknown) => JSON.stringify({ home: { position: [0, 0, 3], target: [0, 0, 0] }, view: { position, target } });

/** Values that cannot be drawn: each must be dropped with a note. */
const UNDRAWABLE = [
  { name: 'target = position', text: keptView([1, 2, 3], [1, 2, 3]) },
  { name: 'a coordinate of 1e308', text: keptView([1e308, 0, 1], [0, 0, 0]) },
  { name: 'an infinite coordinate (1e999)', text: keptView([0, 0, 1], [0, 1e999, 0]).replace('null', '1e999') },
  { name: 'NaN (null in JSON)', text: keptView([null, 0, 2], [0, 0, 0]) },
  { name: 'two numbers instead of three', text: keptView([0, 2], [0, 0, 0]) },
  { name: 'not JSON', text: '{"home": {"position": [0,' },
  { name: 'markup', text: JSON.stringify(markup(MARKER)) },
];

/** Random text of printable and control characters, and random JSON-ish values, from the seed. */
function randomValues(seed: number, n: number): { name: string; text: string }[] {
  const next = rng(seed);
  const out: { name: string; text: string }[] = [];
  for (let i = 0; i < n; i++) {
    const len = 1 + Math.floor(next() * 40);
    const text = Array.from({ length: len }, () => String.fromCharCode(Math.floor(next() * 0x3000))).join('');
    out.push({ name: `random text #${i}`, text: i % 2 ? text : JSON.stringify({ home: text, view: [next(), text] }) });
  }
  return out;
}

const canvas = (page: Page) => page.locator('.lab-viewport canvas.lab-canvas').first();
/** The canvas's own pixels (its drawing buffer is preserved), without what the page shows over it. */
const picture = async (page: Page) => {
  await frames(page, 4);
  const url = await canvas(page).evaluate((c) => (c as HTMLCanvasElement).toDataURL('image/png'));
  return PNG.sync.read(Buffer.from(url.split(',')[1], 'base64'));
};
const meanDiff = (a: PNG, b: PNG) => {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  let s = 0;
  for (let i = 0; i < a.data.length; i += 4) for (let c = 0; c < 3; c++) s += Math.abs(a.data[i + c] - b.data[i + c]);
  return s / ((a.data.length / 4) * 3);
};

let tab: LabTab;
beforeAll(async () => {
  tab = await openTab('#/branches');
});
afterAll(async () => tab?.close());

/** Writes `text` under `key` in the storage, then mounts the page from another one. */
async function mountWith(page: Page, area: 'session' | 'local', key: string, text: string, id: string): Promise<boolean> {
  await go(page, '#/branches');
  await renders(page, 'branches');
  await page.evaluate(([a, k, t]) => (a === 'session' ? sessionStorage : localStorage).setItem(k, t), [area, key, text] as const);
  await go(page, `#/${id}`);
  return renders(page, id);
}

describe.each(ORBIT_PAGES)('the %s page with a corrupt kept view (sessionStorage shading-lab.view.<page>)', (id) => {
  it(`${UNDRAWABLE.length} undrawable views: each dropped with a note, the page's default view drawn`, async () => {
    const { page } = tab;
    await page.evaluate(() => sessionStorage.clear());
    await go(page, `#/${id}`);
    expect(await renders(page, id)).toBe(true);
    const home = await picture(page);
    for (const v of UNDRAWABLE) {
      const label = `${id} · ${v.name}`;
      const errorsBefore = tab.errors.length;
      expect(await mountWith(page, 'session', `shading-lab.view.${id}`, v.text, id), `${label}: drawn`).toBe(true);
      expect(await page.locator('.view-notice').textContent(), label).toMatch(/The view kept for this page in this tab could not be drawn \(.+\): dropped; showing the page's own view\./);
      expect(meanDiff(home, await picture(page)), `${label}: the default view, mean /255`).toBeLessThan(0.5);
      expect(await page.evaluate((k) => sessionStorage.getItem(k), `shading-lab.view.${id}`), `${label}: forgotten`).toBeNull();
      expect(await injected(page, MARKER), label).toBe(0);
      expect(tab.errors.slice(errorsBefore), `${label}: uncaught errors`).toEqual([]);
      expect(await answers(page), label).toBe(true);
    }
  });

  it(`seed ${SEED + ORBIT_PAGES.indexOf(id)}, 4 random values: drawn, nothing thrown, nothing injected`, async () => {
    const { page } = tab;
    for (const v of randomValues(SEED + ORBIT_PAGES.indexOf(id), 4)) {
      const errorsBefore = tab.errors.length;
      expect(await mountWith(page, 'session', `shading-lab.view.${id}`, v.text, id), `${id} · ${v.name}: drawn`).toBe(true);
      expect(tab.errors.slice(errorsBefore), `${id} · ${v.name}: uncaught errors`).toEqual([]);
      expect(await answers(page)).toBe(true);
    }
  });
});

describe('other keys', () => {
  it(`seed ${SEED}, the magnifier's choice (shading-lab.pixels): 8 corrupt values, each drawn at ×1 with no error`, async () => {
    const { page } = tab;
    const values = ['"x"', '{"a":1}', '1e308', '-8', '3', 'null', '[8]', ...randomValues(SEED, 1).map((v) => v.text)];
    for (const text of values) {
      const errorsBefore = tab.errors.length;
      expect(await mountWith(page, 'session', 'shading-lab.pixels', text, 'lighting'), `pixels=${text}: drawn`).toBe(true);
      expect(await page.locator('.view-magnifier select').inputValue(), `pixels=${text}`).toBe('1');
      expect(tab.errors.slice(errorsBefore), `pixels=${text}: uncaught errors`).toEqual([]);
      expect(await answers(page)).toBe(true);
    }
    await page.evaluate(() => sessionStorage.removeItem('shading-lab.pixels'));
  });

  it(`seed ${SEED}, the Exercises page's progress (localStorage shading-lab.exercises.v1): 6 corrupt values, each graded with no error`, async () => {
    const { page } = tab;
    const values = [
      '{{{',
      'null',
      JSON.stringify({ passed: 'all', drafts: [] }),
      JSON.stringify({ passed: [1, null, {}], drafts: { __proto__: { vertex: 1 }, x: 'y' } }),
      JSON.stringify({ passed: [], drafts: { 'no-such-exercise': { vertex: markup(MARKER), fragment: markup(MARKER) } } }),
      ...randomValues(SEED + 100, 1).map((v) => v.text),
    ];
    for (const text of values) {
      const errorsBefore = tab.errors.length;
      expect(await mountWith(page, 'local', 'shading-lab.exercises.v1', text, 'exercises'), `progress=${text.slice(0, 40)}: graded`).toBe(true);
      expect(await injected(page, MARKER)).toBe(0);
      expect(tab.errors.slice(errorsBefore), `progress=${text.slice(0, 40)}: uncaught errors`).toEqual([]);
      expect(await answers(page)).toBe(true);
    }
    await page.evaluate(() => localStorage.removeItem('shading-lab.exercises.v1'));
  });
});
