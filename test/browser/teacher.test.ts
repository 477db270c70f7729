// The Teacher page, used as a teacher uses it: several students' result files loaded at once
// by the file input, one more dropped on the page, a corrected file loaded again, and bad files
// refused in words that name the field, the table kept as it was. File names are shown as text.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openLab } from './harness/page';

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;

beforeAll(async () => {
  lab = await openLab('#/teacher');
  await lab.page.waitForFunction(() => document.body.dataset.rendered === 'teacher', null, { timeout: 120_000 });
});
afterAll(async () => lab?.close());

const SET = 'Lecture 22: Shaders 2';
const code = (tag: string) => ({ vertex: `void main() { gl_Position = vec4(0.0); } // ${tag}`, fragment: `void main() { gl_FragColor = vec4(1.0); } // ${tag}` });
const attempts = (...statuses: ('pass' | 'fail')[]) => statuses.map((status, i) => ({ code: code(`${status} ${i}`), status, at: `2026-12-0${i + 1}T10:00:00Z` }));
const results = (exercises: unknown[]) => JSON.stringify({ format: 'shading-lab-results/1', exercises });

const ANNA = results([
  { set: SET, id: 'diffuse-clamp', status: 'pass', attempts: attempts('fail', 'pass') },
  { set: SET, id: 'phong-specular', status: 'fail', attempts: attempts('fail') },
  { set: SET, id: 'stripes-fwidth', status: 'untried', attempts: [] },
]);
const BEN = results([
  { set: SET, id: 'diffuse-clamp', status: 'fail', attempts: attempts('fail', 'fail', 'fail') },
  { set: SET, id: 'phong-specular', status: 'pass', attempts: attempts('pass') },
]);
/** A file name is the student's column: markup in it is text, never HTML. */
const MARKUP_NAME = '<img src=x onerror="window.__injected=1">.json';
const CARA = results([{ set: 'My own set', id: 'rings', status: 'pass', attempts: attempts('pass') }]);

const file = (name: string, text: string) => ({ name, mimeType: 'application/json', buffer: Buffer.from(text) });

/** Loads files through the file input, and waits for the page's answer (its data-shown count). */
async function load(page: Page, files: { name: string; text: string }[]): Promise<void> {
  const before = await page.locator('.teacher-page').getAttribute('data-shown');
  await page.locator('#teacher-files').setInputFiles(files.map((f) => file(f.name, f.text)));
  await page.waitForFunction((b) => document.querySelector('.teacher-page')!.getAttribute('data-shown') !== b, before, { timeout: 30_000 });
}

/** The table as text: header names, then per row the exercise id and each cell's text. */
const readTable = (page: Page) =>
  page.evaluate(() => {
    const t = document.querySelector('.teacher-table');
    if (!t) return null;
    const students = [...t.querySelectorAll('thead th')].slice(1).map((th) => th.textContent);
    const rows = Object.fromEntries(
      [...t.querySelectorAll('tbody tr')].map((tr) => [tr.querySelector('.teacher-id')!.textContent, [...tr.querySelectorAll('td')].map((td) => [...td.children].map((c) => c.textContent).join(' ') || td.textContent)]),
    );
    const totals = [...t.querySelectorAll('tfoot td')].map((td) => td.textContent);
    return { students, rows, totals, images: t.querySelectorAll('img').length };
  });

const problems = (page: Page) => page.$$eval('.teacher-problems li', (lis) => lis.map((li) => li.textContent ?? ''));

describe('the Teacher page', () => {
  it('starts empty, with a way to open files', async () => {
    const { page } = lab;
    expect(await page.locator('.teacher-empty').textContent()).toMatch(/No results/);
    expect(await page.locator('#teacher-files').getAttribute('multiple')).not.toBeNull();
    expect(await page.locator('label[for=teacher-files]').textContent()).toMatch(/Open result files/);
  });

  it('shows exercise × student for several files loaded at once, names as text', async () => {
    const { page } = lab;
    await load(page, [
      { name: 'anna.json', text: ANNA },
      { name: 'ben.json', text: BEN },
      { name: MARKUP_NAME, text: BEN },
    ]);
    const t = (await readTable(page))!;
    expect(t.students).toEqual(['anna.json', 'ben.json', MARKUP_NAME]);
    expect(t.images).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { __injected?: number }).__injected)).toBeUndefined();
    expect(t.rows['diffuse-clamp']).toEqual(['pass 2 attempts', 'fail 3 attempts', 'fail 3 attempts']);
    expect(t.rows['phong-specular']).toEqual(['fail 1 attempt', 'pass 1 attempt', 'pass 1 attempt']);
    // Ben's file has no stripes exercise: a dash, not "untried".
    expect(t.rows['stripes-fwidth']).toEqual(['untried 0 attempts', '—', '—']);
    expect(t.totals).toEqual(['1 of 3', '1 of 3', '1 of 3']);
    expect(await problems(page)).toEqual([]);
  });

  it('adds a dropped file as a column, and a file loaded again under its name replaces its column', async () => {
    const { page } = lab;
    await page.evaluate((text) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], 'cara.json', { type: 'application/json' }));
      document.querySelector('.teacher-page')!.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, CARA);
    await page.waitForFunction(() => [...document.querySelectorAll('.teacher-table thead th')].some((th) => th.textContent === 'cara.json'), null, { timeout: 30_000 });
    let t = (await readTable(page))!;
    expect(t.students).toEqual(['anna.json', 'ben.json', MARKUP_NAME, 'cara.json']);
    expect(t.rows['rings']).toEqual(['—', '—', '—', 'pass 1 attempt']);
    expect(t.rows['diffuse-clamp'][3]).toBe('—');

    const corrected = ANNA.replace('"status":"fail","attempts":[{', '"status":"pass","attempts":[{');
    await load(page, [{ name: 'anna.json', text: corrected }]);
    t = (await readTable(page))!;
    expect(t.students).toEqual(['anna.json', 'ben.json', MARKUP_NAME, 'cara.json']);
    expect(t.rows['phong-specular'][0]).toBe('pass 1 attempt');
  });

  it('refuses bad files in words naming the field, and keeps the table', async () => {
    const { page } = lab;
    const before = await readTable(page);
    const bad = [
      { name: 'notjson.json', text: '{ "format": ' },
      { name: 'format.json', text: JSON.stringify({ format: 'shading-lab-exercises/1', exercises: [] }) },
      { name: 'status.json', text: results([{ set: SET, id: 'a', status: 'done', attempts: [] }]) },
      { name: 'code.json', text: results([{ set: SET, id: 'a', status: 'fail', attempts: [{ code: { vertex: '' }, status: 'fail' }] }]) },
      { name: 'untried.json', text: results([{ set: SET, id: 'a', status: 'untried', attempts: attempts('fail') }]) },
    ];
    await load(page, bad);
    const said = await problems(page);
    expect(said).toHaveLength(5);
    expect(said[0]).toMatch(/^notjson\.json refused: not JSON/);
    expect(said[1]).toBe('format.json refused: format: got "shading-lab-exercises/1"; allowed: "shading-lab-results/1"');
    expect(said[2]).toBe('status.json refused: exercises[0].status: got "done"; allowed: one of "pass", "fail", "untried"');
    expect(said[3]).toBe('code.json refused: exercises[0].attempts[0].code.fragment: got nothing; allowed: a string');
    expect(said[4]).toMatch(/^untried\.json refused: exercises\[0\]\.status: got "untried" with 1 attempt/);
    expect(await page.locator('.lab-status').textContent()).toContain('exercises[0].status');
    expect(await readTable(page)).toEqual(before);
  });

  it('keeps nothing in its URL: a key there is reported in words, and the page still works', async () => {
    const { page } = lab;
    await page.evaluate(() => {
      delete document.body.dataset.rendered;
      location.hash = '#/teacher?students=anna';
    });
    await page.waitForFunction(() => document.body.dataset.rendered === 'teacher', null, { timeout: 120_000 });
    expect(await page.locator('.lab-status').textContent()).toMatch(/students/);
    expect(await page.locator('.teacher-empty').textContent()).toMatch(/No results/);
  });
});
