import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BUILT_IN } from '../../src/course/sets';
import type { ShaderPair } from '../../src/course/format';
import { REPO_ROOT } from '../../tools/browser/server';
import { openLab } from './harness/page';
import { encodeShare } from '../../src/lab/pages/exercises/shareLink';
import { go, graded as gradedWithin, typeCode } from './exercisesPage';

// The Exercises page with teachers' sets: loaded from ?set=<url>, from the file input and by
// drag and drop; refused in words that name the field (the built-in exercises keep working);
// rules, unset-uniform warnings, compile errors at their line; progress kept per set and the
// results exported. Waits on the page's own signal (dataset.graded), never on a fixed time.

const SLOW = { timeout: 150_000 };
const graded = (page: Page, id: string) => gradedWithin(page, id, SLOW.timeout);
type Lab = Awaited<ReturnType<typeof openLab>>;

const guide = readFileSync(join(REPO_ROOT, 'docs/teachers-guide.md'), 'utf8');
const DOCS_SET = [...guide.matchAll(/```json\n([\s\S]*?)```/g)].map((m) => m[1]).find((b) => b.includes('"format"') && b.includes('"views"'))!;
const docsSet = JSON.parse(DOCS_SET) as { title: string; exercises: { id: string; title: string; starter: ShaderPair; solution: ShaderPair; mistakes: { message: string; code: ShaderPair }[] }[] };

const text = (page: Page, sel: string) => page.locator(sel).innerText();

/** Serves `body` at every URL ending in `name` (a teacher's server). */
const serve = (page: Page, name: string, body: string) => page.route(`**/${name}`, (route) => route.fulfill({ status: 200, contentType: 'application/json', body }));

describe('a teacher’s set', () => {
  let lab: Lab;
  beforeAll(async () => {
    lab = await openLab('#/exercises');
    await serve(lab.page, 'teacher/normals.json', DOCS_SET);
  }, 200_000);
  afterAll(async () => lab?.close());

  it('loads from ?set=<relative url>, lists its exercises, and ex=<id> opens one; its solution passes, a mistake gets its message', async () => {
    const { page } = lab;
    const [first, second] = docsSet.exercises;
    await go(page, `#/exercises?set=teacher/normals.json&ex=${second.id}`);
    expect(await graded(page, second.id)).toBe('fail');
    expect(await text(page, '.ex-title')).toBe(second.title);
    expect(await page.locator(`.ex-item[data-exercise="${first.id}"]`).count()).toBe(1);
    expect(await text(page, '.ex-list-groups')).toContain(docsSet.title);
    await page.getByRole('button', { name: 'Show solution' }).click();
    expect(await graded(page, second.id)).toBe('pass');
    await typeCode(page, second.mistakes[1].code);
    expect(await graded(page, second.id)).toBe('fail');
    expect(await text(page, '.ex-diagnosis')).toContain(second.mistakes[1].message);
    // the built-in course is still listed
    expect(await page.locator(`.ex-item[data-exercise="${BUILT_IN.exercises[0].id}"]`).count()).toBe(1);
    expect(lab.errors).toEqual([]);
  });

  it('a share link (code=) opens a loaded set’s exercise with its code', async () => {
    const { page } = lab;
    const ex = docsSet.exercises[0];
    const encoded = await encodeShare({ exercise: ex.id, ...ex.mistakes[0].code });
    if (!encoded.ok) throw new Error(encoded.message);
    await go(page, `#/exercises?set=teacher/normals.json&ex=${ex.id}&code=${encoded.text}`);
    expect(await graded(page, ex.id)).toBe('fail');
    expect(await text(page, '.ex-diagnosis')).toContain(ex.mistakes[0].message);
  });

  it('a forbidden if fails however right the picture, with the rule’s message and line', async () => {
    const { page } = lab;
    const ex = docsSet.exercises[1];
    await go(page, `#/exercises?set=teacher/normals.json&ex=${ex.id}`);
    await graded(page, ex.id);
    const withIf = ex.solution.fragment.replace('gl_FragColor = vec4(mix(colorA, colorB, odd), 1.0);', 'if (odd > 0.5) { gl_FragColor = vec4(colorB, 1.0); } else { gl_FragColor = vec4(colorA, 1.0); }');
    expect(withIf).not.toBe(ex.solution.fragment);
    await typeCode(page, { vertex: ex.solution.vertex, fragment: withIf });
    expect(await graded(page, ex.id)).toBe('fail');
    expect(await text(page, '.ex-summary')).toMatch(/The pictures match .* but the code breaks the exercise's rules/);
    expect(await text(page, '.ex-diagnosis')).toMatch(/Pick the colour with mod and mix: no if\. \(“if” in the fragment shader, line 8\)/);
  });

  it('warns of a misspelt uniform, and puts a compile error at its own line', async () => {
    const { page } = lab;
    const ex = docsSet.exercises[1];
    await typeCode(page, { vertex: ex.solution.vertex, fragment: ex.solution.fragment.replace(/colorB/g, 'colourB') });
    expect(await graded(page, ex.id)).toBe('fail');
    expect(await text(page, '.ex-warnings')).toContain('uniform colourB is declared, but this exercise sets no uniform of that name, so it reads 0: did you mean colorB?');
    for (const line of [1, 5]) {
      const lines = ex.solution.fragment.split('\n');
      lines.splice(line - 1, 0, 'float broken = undefinedThing;');
      await typeCode(page, { vertex: ex.solution.vertex, fragment: lines.join('\n') });
      expect(await graded(page, ex.id)).toBe('error');
      expect(await text(page, '.ex-diagnosis')).toMatch(new RegExp(`fragment line ${line}: .*undefinedThing`));
    }
    // a missing ';' is reported by the compiler at the next line's first token: shown at the line that lacks it
    const lines = ex.solution.fragment.split('\n');
    const at = lines.findIndex((l) => l.includes('float odd'));
    lines[at] = lines[at].replace(/;$/, '');
    await typeCode(page, { vertex: ex.solution.vertex, fragment: lines.join('\n') });
    expect(await graded(page, ex.id)).toBe('error');
    expect(await text(page, '.ex-diagnosis')).toMatch(new RegExp(`fragment line ${at + 1}: .*syntax error.*is a ';' missing at its end\\? \\(the compiler noticed on line ${at + 2}\\)`));
  });

  it('refuses a bad set in words naming the field, shows none of its markup, and the exercises keep working', async () => {
    const { page } = lab;
    const bad = JSON.parse(DOCS_SET);
    bad.exercises[0].title = 'Normals <img src=x onerror="document.body.dataset.hacked=1">';
    await serve(page, 'teacher/bad.json', JSON.stringify(bad));
    await go(page, `#/exercises?set=teacher/bad.json&ex=${BUILT_IN.exercises[0].id}`);
    expect(await graded(page, BUILT_IN.exercises[0].id)).toBe('fail');
    const status = await text(page, '.lab-status');
    expect(status).toContain('was refused; the exercises already here keep working');
    expect(status).toContain('exercises[0].title: holds markup');
    expect(await text(page, '.ex-set-message')).toContain('exercises[0].title: holds markup ("<img src=x onerror=\\"document.body.dataset.hacked=1\\">")');
    expect(await page.locator('img').count()).toBe(0);
    expect(await page.evaluate(() => document.body.dataset.hacked)).toBeUndefined();
    await serve(page, 'teacher/notjson.json', '{"format": ');
    await go(page, '#/exercises?set=teacher/notjson.json');
    await graded(page, BUILT_IN.exercises[0].id);
    expect(await text(page, '.ex-set-message')).toMatch(/not valid JSON/);
  });

  it('opens a set from the file input, and from a file dropped on the page', async () => {
    const { page } = lab;
    const one = JSON.parse(DOCS_SET);
    one.title = 'From a file';
    await page.locator('.ex-open-input').setInputFiles({ name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(one)) });
    expect(await graded(page, docsSet.exercises[0].id)).toBe('fail');
    expect(await text(page, '.ex-set-message')).toContain('Loaded “From a file”: 2 exercises from mine.json.');
    const dropped = JSON.parse(DOCS_SET);
    dropped.title = 'Dropped';
    dropped.exercises = [dropped.exercises[1]];
    await page.evaluate(() => delete document.body.dataset.graded);
    const transfer = await page.evaluateHandle((body) => {
      const dt = new DataTransfer();
      dt.items.add(new File([body], 'dropped.json', { type: 'application/json' }));
      return dt;
    }, JSON.stringify(dropped));
    await page.locator('.ex-page').dispatchEvent('drop', { dataTransfer: transfer });
    expect(await graded(page, docsSet.exercises[1].id)).toBe('fail');
    expect(await text(page, '.ex-set-message')).toContain('Loaded “Dropped”: 1 exercise from dropped.json.');
    expect(await text(page, '.ex-list-groups')).toContain('Dropped (dropped.json)');
  });
});

describe('progress and results', () => {
  let lab: Lab;
  const ex = BUILT_IN.exercises[0];
  beforeAll(async () => {
    lab = await openLab(`#/exercises?ex=${ex.id}`);
    await graded(lab.page, ex.id);
  }, 200_000);
  afterAll(async () => lab?.close());

  it('exports shading-lab-results.json with each exercise’s status and every attempt’s code', async () => {
    const { page } = lab;
    await typeCode(page, ex.mistakes[0].code);
    expect(await graded(page, ex.id)).toBe('fail');
    await typeCode(page, ex.solution);
    expect(await graded(page, ex.id)).toBe('pass');
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export results' }).click()]);
    expect(download.suggestedFilename()).toBe('shading-lab-results.json');
    const saved = join(mkdtempSync(join(tmpdir(), 'shading-lab-results-')), 'results.json');
    await download.saveAs(saved);
    const file = JSON.parse(readFileSync(saved, 'utf8'));
    expect(Object.keys(file)).toEqual(['format', 'exercises']);
    expect(file.format).toBe('shading-lab-results/1');
    const mine = file.exercises.find((e: { id: string }) => e.id === ex.id);
    expect(mine).toEqual({ set: 'built-in', id: ex.id, status: 'pass', attempts: [ex.mistakes[0].code, ex.solution] });
    expect(file.exercises.find((e: { id: string }) => e.id === BUILT_IN.exercises[5].id)).toEqual({ set: 'built-in', id: BUILT_IN.exercises[5].id, status: 'untried', attempts: [] });
    expect(file.exercises.length).toBe(BUILT_IN.exercises.length);
  });

  it('keeps progress across a reload, and recovers from corrupt storage in words', async () => {
    const { page } = lab;
    await page.evaluate(() => delete document.body.dataset.graded);
    await page.reload(SLOW);
    expect(await graded(page, ex.id)).toBe('pass');
    expect(await page.locator(`.ex-item[data-exercise="${ex.id}"]`).getAttribute('class')).toMatch(/passed/);
    await page.evaluate(() => {
      localStorage.setItem('shading-lab.exercises.v2', '{broken');
      delete document.body.dataset.graded;
    });
    await page.reload(SLOW);
    expect(await graded(page, ex.id)).toBe('fail');
    expect(await text(page, '.lab-status')).toContain('Your saved exercise progress could not be read (it is not valid JSON); it was set aside');
    expect(await page.evaluate(() => localStorage.getItem('shading-lab.exercises.v2.unreadable'))).toBe('{broken');
  });
});

describe('a set whose solution does not compile', () => {
  it('is refused on loading, naming the exercise, the stage and the line', async () => {
    const lab = await openLab('#/exercises');
    try {
      const broken = JSON.parse(DOCS_SET);
      broken.exercises[1].solution.fragment = broken.exercises[1].solution.fragment.replace('mix(colorA, colorB, odd)', 'mix(colorA, colorB, nothing)');
      const line = broken.exercises[1].solution.fragment.split('\n').findIndex((l: string) => l.includes('nothing')) + 1;
      await serve(lab.page, 'teacher/broken.json', JSON.stringify(broken));
      await go(lab.page, '#/exercises?set=teacher/broken.json');
      await graded(lab.page, BUILT_IN.exercises[0].id);
      expect(await text(lab.page, '.ex-set-message')).toMatch(new RegExp(`exercises\\[1\\]\\.solution\\.fragment does not compile \\(line ${line}: 'nothing' : undeclared identifier\\)`));
      expect(await lab.page.locator(`.ex-item[data-exercise="${docsSet.exercises[1].id}"]`).count()).toBe(0);
    } finally {
      await lab.close();
    }
  });
});
