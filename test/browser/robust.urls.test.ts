// Hostile addresses for every page of the lab, seeded so that a failure replays: random bytes,
// broken %-escapes, Object.prototype's names as keys, huge values, markup. Each case checks
// that the page says in words what was wrong or draws (its rendered signal), that nothing was
// made from the input (no element, no script run), that nothing was thrown, and that the page
// still answers (a trivial script within 1 s).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Schema } from '../../src/params/schema';
import { BRANCHES_PAGE_SCHEMA } from '../../src/lab/pages/branches/state';
import { EDITOR_SCHEMA } from '../../src/lab/pages/editor/state';
import { EXERCISES_SCHEMA } from '../../src/lab/pages/exercises/state';
import { LIGHTING_PAGE_SCHEMA } from '../../src/lab/pages/lighting/state';
import { MATERIALS_PAGE_SCHEMA } from '../../src/lab/pages/materials/state';
import { PROCEDURAL_PAGE_SCHEMA } from '../../src/lab/pages/procedural/state';
import { SCENE_PAGE_SCHEMA } from '../../src/lab/pages/scene/state';
import { TEXTURES_PAGE_SCHEMA } from '../../src/lab/pages/textures/state';
import { answers, go, injected, markup, openTab, PAGE_IDS, renders, rng, statusLines, type LabTab } from './robustLab';

import { TEACHER_SCHEMA } from '../../src/lab/pages/teacher';
const SEED = 18;
const SCHEMAS: Record<(typeof PAGE_IDS)[number], Schema> = {
  lighting: LIGHTING_PAGE_SCHEMA,
  textures: TEXTURES_PAGE_SCHEMA,
  procedural: PROCEDURAL_PAGE_SCHEMA,
  scene: SCENE_PAGE_SCHEMA,
  materials: MATERIALS_PAGE_SCHEMA,
  branches: BRANCHES_PAGE_SCHEMA,
  exercises: EXERCISES_SCHEMA,
  editor: EDITOR_SCHEMA,
  teacher: TEACHER_SCHEMA,
};
const PROTOTYPE_KEYS = ['__proto__', 'constructor', 'toString', 'valueOf', 'hasOwnProperty'];

interface HostileCase {
  name: string;
  /** The part after `#/<page id>`. */
  rest: string;
  /** The status line must hold each of these (the page's words about the input). */
  says?: string[];
  /** The address names no page: the not-found view, not the page. */
  noPage?: boolean;
}

/** `n` random bytes, %-escaped: most are no UTF-8 at all. */
const randomBytes = (next: () => number, n: number) => Array.from({ length: n }, () => `%${Math.floor(next() * 256).toString(16).padStart(2, '0')}`).join('');

/** The cases for one page, from the seed: the same seed gives the same addresses. */
function hostileCases(seed: number, id: string): HostileCase[] {
  const next = rng(seed);
  const keys = Object.keys(SCHEMAS[id as keyof typeof SCHEMAS]);
  const key = () => keys[Math.floor(next() * keys.length)];
  const marker = `pwn${Math.floor(next() * 1e9)}`;
  const html = encodeURIComponent(markup(marker));
  const k1 = key();
  const k2 = key();
  return [
    { name: 'broken escapes in keys and values', rest: `?%E0%A4%A=1&${k1}=%&%zz=${randomBytes(next, 3)}%`, says: ['unknown setting'] },
    { name: "Object.prototype's names as keys", rest: `?${PROTOTYPE_KEYS.map((k, i) => `${k}=${i}`).join('&')}`, says: PROTOTYPE_KEYS.map((k) => `unknown setting "${k}"`) },
    { name: `random bytes as the value of ${k2} and as a key`, rest: `?${k2}=${randomBytes(next, 24)}&${randomBytes(next, 8)}=${randomBytes(next, 8)}` },
    { name: `huge values (${k1}, ${k2})`, rest: `?${k1}=${'9'.repeat(400)}&${k2}=${'x'.repeat(60_000)}&demo=${'d'.repeat(5000)}` },
    { name: `markup as a value (${k1}), a key and a demo`, rest: `?${k1}=${html}&${html}=1&demo=${html}`, says: ['unknown setting'] },
    { name: 'markup and a broken escape in the page id', rest: `${html}%E0%A4%A?${k1}=1`, noPage: true },
  ].map((c) => ({ ...c, marker }) as HostileCase & { marker: string });
}

let tab: LabTab;
beforeAll(async () => {
  tab = await openTab('#/branches');
});
afterAll(async () => tab?.close());

describe('a route that does not decode or names no page', () => {
  it('#/%E0%A4%A (a cut escape) shows a page that says so, with the navigation, and throws nothing', async () => {
    const { page } = tab;
    await go(page, '#/%E0%A4%A');
    expect(await renders(page, 'not-found', 20_000)).toBe(true);
    expect(await page.locator('.lab-intro h1').textContent()).toBe('No such page');
    expect((await statusLines(page)).join(' ')).toContain('does not decode');
    expect(await page.locator('.lab-not-found a').count()).toBe(PAGE_IDS.length);
    expect(await page.locator('.lab-nav a').count()).toBe(PAGE_IDS.length);
    expect(tab.errors).toEqual([]);
    expect(await answers(page)).toBe(true);
  });

  it('#/no-such-page says that no page has that name, and shows none of them', async () => {
    const { page } = tab;
    await go(page, '#/no-such-page?x=1');
    expect(await renders(page, 'not-found', 20_000)).toBe(true);
    expect((await statusLines(page)).join(' ')).toContain('No page "no-such-page"');
    expect(await page.locator('.lab-viewport canvas').count()).toBe(0);
    // A link from it mounts the page.
    await page.locator('.lab-not-found a', { hasText: 'Branches' }).click();
    expect(await renders(page, 'branches')).toBe(true);
    expect(tab.errors).toEqual([]);
  });
});

describe.each(PAGE_IDS)('hostile addresses on the %s page', (id) => {
  const cases = hostileCases(SEED + PAGE_IDS.indexOf(id), id) as (HostileCase & { marker: string })[];
  it(`seed ${SEED + PAGE_IDS.indexOf(id)}, ${cases.length} cases: told in words or drawn, nothing injected, nothing thrown, the page answers`, async () => {
    const { page } = tab;
    for (const c of cases) {
      const label = `${id} · ${c.name}`;
      const errorsBefore = tab.errors.length;
      await go(page, `#/${id}${c.rest}`);
      const drawn = await renders(page, c.noPage ? 'not-found' : id);
      const status = (await statusLines(page)).join('\n');
      expect(drawn || status.length > 0, `${label}: neither drawn nor told`).toBe(true);
      expect(drawn, `${label}: the page (or the not-found view) drew`).toBe(true);
      for (const s of c.says ?? []) expect(status, `${label}: says "${s}"`).toContain(s);
      expect(await injected(page, c.marker), `${label}: traces of the markup`).toBe(0);
      expect(tab.errors.slice(errorsBefore), `${label}: uncaught errors`).toEqual([]);
      expect(await answers(page), `${label}: answers within 1 s`).toBe(true);
    }
  });
});

describe("the editor's URL problems", () => {
  it('stay beside its compile report: after the first compile and after the Compile button, until a control is changed', async () => {
    const { page } = tab;
    await go(page, '#/editor?shape=cube7&lights=maybe&toString=1');
    expect(await renders(page, 'editor')).toBe(true);
    await page.waitForFunction(() => Number(document.querySelector<HTMLElement>('[data-compiles]')?.dataset.compiles ?? 0) >= 1, null, { timeout: 60_000 });
    const said = async () => (await statusLines(page)).join('\n');
    for (const when of ['after the first compile', 'after the Compile button']) {
      if (when !== 'after the first compile') {
        const n = await page.evaluate(() => Number(document.querySelector<HTMLElement>('[data-compiles]')!.dataset.compiles));
        await page.locator('.editor-compile').click();
        await page.waitForFunction((k) => Number(document.querySelector<HTMLElement>('[data-compiles]')!.dataset.compiles) > k, n, { timeout: 60_000 });
      }
      const status = await said();
      expect(status, when).toContain('"shape" got "cube7"');
      expect(status, when).toContain('"lights"');
      expect(status, when).toContain('unknown setting "toString"');
    }
    // A control changed: the link's values are left behind, and so are its problems.
    await page.locator('.lab-panel .lil-controller[data-option="shape"] select').selectOption('plane');
    await page.waitForFunction(() => !(document.querySelector('.lab-status')?.textContent ?? '').includes('cube7'), null, { timeout: 30_000 });
    expect(await said()).not.toContain('toString');
    expect(tab.errors).toEqual([]);
  });
});
