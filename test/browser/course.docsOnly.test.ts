import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openLab } from './harness/page';
import type { ShaderPair } from '../../src/course/format';
import { graded as gradedWithin, typeCode as typeInto } from './exercisesPage';

// issue 17, "done when": a set written only from docs/exercises.md (test/fixtures/docs-only-set.json:
// a rim light, and a checkerboard without branches, neither in the course) grades in the lab.
// It is fetched by `#/exercises?set=` from the lab's own server, as a teacher's would be: every
// starter fails, every solution passes, and every mistake fails with its own message.

const FILE = 'test/fixtures/docs-only-set.json';
const set = JSON.parse(readFileSync(FILE, 'utf8')) as { title: string; exercises: { id: string; title: string; starter: ShaderPair; solution: ShaderPair; mistakes: { id: string; message: string; code: ShaderPair }[] }[] };
const TIMEOUT = { timeout: 60_000 };
const graded = (page: Page, id: string) => gradedWithin(page, id, TIMEOUT.timeout);


/** The old verdict's signal cleared, then the code typed. */
async function typeCode(page: Page, code: ShaderPair): Promise<void> {
  await page.evaluate(() => delete document.body.dataset.graded);
  await typeInto(page, code);
}

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;
beforeAll(async () => {
  lab = await openLab('#/exercises');
}, 200_000);
afterAll(async () => lab?.close());

describe('a set written from docs/exercises.md alone', () => {
  it.each(set.exercises.map((ex) => [ex.id, ex] as const))('%s: loaded by ?set=, the starter fails, the solution passes, each mistake fails with its message', async (id, ex) => {
    const { page } = lab;
    await page.evaluate((h) => {
      delete document.body.dataset.graded;
      location.hash = h;
    }, `#/exercises?set=../../${FILE}&ex=${id}`);
    expect(await graded(page, id)).toBe('fail');
    expect(await page.locator('.ex-title').innerText()).toBe(ex.title);
    expect(await page.locator('.ex-list-groups').innerText()).toContain(set.title);
    expect(await page.locator('.ex-set-message').innerText()).toContain(`Loaded “${set.title}”: ${set.exercises.length} exercises`);

    await page.evaluate(() => delete document.body.dataset.graded);
    await page.getByRole('button', { name: 'Show solution' }).click();
    expect(await graded(page, id)).toBe('pass');
    for (const stats of await page.locator('.ex-row-stats').allTextContents()) expect(stats).toMatch(/p99 [0-2]\/255 · max [0-2]\/255 ✓/);

    for (const m of ex.mistakes) {
      await typeCode(page, m.code);
      expect(await graded(page, id), m.id).toBe('fail');
      expect(await page.locator('.ex-diagnosis').innerText(), m.id).toContain(m.message);
    }
    expect(lab.errors).toEqual([]);
  });
});
