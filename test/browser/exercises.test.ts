import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openLab } from './harness/page';
import { BUILT_IN } from '../../src/course/sets';
import { encodeShare, SHARE_MAX_LENGTH } from '../../src/lab/pages/exercises/shareLink';
import type { ShaderPair } from '../../src/course/format';
import { go, graded as gradedWithin, typeCode } from './exercisesPage';

const EXERCISES = BUILT_IN.exercises;

// The Exercises page, end to end in headless Chromium: every exercise's reference solution
// passes against the library's material, its starter fails, and every known mistake fails
// with its own message; hints, the solution button, progress, compile errors and share links.
// Everything waits on the page's own signal, document.body.dataset.graded = '<id>:pass|fail|error'
// (cleared whenever the code changes), never on a fixed time.

const SLOW = { timeout: 150_000 };
const graded = (page: Page, id: string) => gradedWithin(page, id, SLOW.timeout);

type Lab = Awaited<ReturnType<typeof openLab>>;
/** The reference solution against the library's material: its worst pixel, in /255, in any view (measured: see the report). */
const SOLUTION_MAX = 2;



const editorText = async (page: Page, stage: keyof ShaderPair) => (await page.locator(`.ex-editor-${stage} .cm-line`).allTextContents()).join('\n');


const verdict = (page: Page) => page.locator('.ex-verdict').innerText();

/** Each view's p99 and worst pixel, as the page prints them. */
async function viewStats(page: Page): Promise<{ p99: number; max: number }[]> {
  return (await page.locator('.ex-row-stats').allTextContents()).map((t) => {
    const m = /p99 (\d+)\/255 · max (\d+)\/255/.exec(t);
    if (!m) throw new Error(`no statistics in "${t}"`);
    return { p99: Number(m[1]), max: Number(m[2]) };
  });
}

describe('every exercise', () => {
  let lab: Lab;
  beforeAll(async () => {
    // not one of the routes below, which must each remount the page
    lab = await openLab('#/exercises');
  }, 200_000);
  afterAll(async () => lab?.close());

  it.each(EXERCISES.map((ex, i) => [i + 1, ex.id, ex] as const))('%i %s: the starter fails, the solution passes, each known mistake fails with its message', async (_n, id, ex) => {
    const { page } = lab;
    await go(page, `#/exercises?ex=${id}`);
    expect(await graded(page, id)).toBe('fail');
    expect(await editorText(page, 'fragment')).toBe(ex.starter.fragment);

    await page.getByRole('button', { name: 'Show solution' }).click();
    expect(await graded(page, id)).toBe('pass');
    const stats = await viewStats(page);
    expect(stats).toHaveLength(ex.views.length);
    for (const s of stats) {
      expect(s.p99).toBeLessThanOrEqual(2);
      expect(s.max).toBeLessThanOrEqual(SOLUTION_MAX);
    }
    console.log(`${id}: solution p99 ${stats.map((s) => s.p99).join(', ')}; max ${stats.map((s) => s.max).join(', ')} /255`);

    for (const m of ex.mistakes) {
      await typeCode(page, m.code);
      expect(await graded(page, id), m.id).toBe('fail');
      expect(await page.locator('.ex-diagnosis').innerText(), m.id).toContain(m.message);
    }
  });
});

describe('the Exercises page', () => {
  let lab: Lab;
  const first = EXERCISES[0];
  beforeAll(async () => {
    lab = await openLab(`#/exercises?ex=${first.id}`);
    await graded(lab.page, first.id);
  }, 200_000);
  afterAll(async () => lab?.close());

  it('shows the target, yours and the difference for every view, and says why the starter fails', async () => {
    const { page } = lab;
    expect(await page.locator('.ex-row').count()).toBe(first.views.length);
    expect(await page.locator('.ex-row canvas').count()).toBe(3 * first.views.length);
    expect(await verdict(page)).toMatch(/Not yet/);
    expect(await verdict(page)).toMatch(/one flat colour/);
    expect(lab.errors).toEqual([]);
  });

  it('hints come one at a time until there are none left', async () => {
    const { page } = lab;
    for (let i = 0; i < first.hints.length; i++) {
      await page.getByRole('button', { name: `Hint ${i + 1} of ${first.hints.length}` }).click();
      expect(await page.locator('.ex-hints li').allTextContents()).toEqual(first.hints.slice(0, i + 1));
    }
    expect(await page.getByRole('button', { name: 'No more hints' }).isDisabled()).toBe(true);
  });

  it('the solution button shows the solution (not counted as done), and brings your code back', async () => {
    const { page } = lab;
    await page.getByRole('button', { name: 'Show solution' }).click();
    expect(await graded(page, first.id)).toBe('pass');
    expect(await editorText(page, 'fragment')).toBe(first.solution.fragment);
    expect(await page.locator('.ex-note').innerText()).toMatch(/not marked as done/);
    expect(await page.locator(`.ex-item[data-exercise="${first.id}"]`).getAttribute('class')).not.toMatch(/passed/);
    await page.getByRole('button', { name: 'Back to my code' }).click();
    expect(await graded(page, first.id)).toBe('fail');
    expect(await editorText(page, 'fragment')).toBe(first.starter.fragment);
  });

  it('a compile error is shown at its line, in the editor and in the verdict', async () => {
    const { page } = lab;
    await typeCode(page, { vertex: first.starter.vertex, fragment: 'varying vec3 fNormal;\nvoid main() {\n  gl_FragColor = vec4(undefinedThing, 1.0);\n}' });
    expect(await graded(page, first.id)).toBe('error');
    expect(await verdict(page)).toMatch(/Does not compile/);
    expect(await page.locator('.ex-diagnosis').innerText()).toMatch(/fragment line 3: .*undefinedThing/);
    // the driver's messages under the line, in the editor (it may add one about the constructor)
    expect((await page.locator('.ex-editor-fragment .lab-code-inline-error').allTextContents()).join('\n')).toMatch(/'undefinedThing' : undeclared identifier/);
    expect(await page.locator('.lab-status').innerText()).toMatch(/does not compile/);
  });

  it('an exercise passed with your own code is marked in the list and kept across a reload', async () => {
    const { page } = lab;
    await typeCode(page, first.solution);
    expect(await graded(page, first.id)).toBe('pass');
    const item = page.locator(`.ex-item[data-exercise="${first.id}"]`);
    expect(await item.getAttribute('class')).toMatch(/passed/);
    expect(await page.locator('.ex-list-count').innerText()).toBe(`1 / ${EXERCISES.length} passed`);
    await page.evaluate(() => delete document.body.dataset.graded);
    await page.reload(SLOW);
    expect(await graded(page, first.id)).toBe('pass');
    expect(await page.locator(`.ex-item[data-exercise="${first.id}"]`).getAttribute('class')).toMatch(/passed/);
    expect(await editorText(page, 'fragment')).toBe(first.solution.fragment);
  });

  it('choosing another exercise in the list opens it with its starter', async () => {
    const { page } = lab;
    const next = EXERCISES[1];
    await page.locator(`.ex-item[data-exercise="${next.id}"]`).click();
    expect(await graded(page, next.id)).toBe('fail');
    expect(await page.locator('.ex-title').innerText()).toBe(next.title);
    expect(new URL(page.url()).hash).toContain(`ex=${next.id}`);
  });
});

describe('share links', () => {
  const ex = EXERCISES[13]; // stripes with smoothstep
  const mistake = ex.mistakes[0];

  it('Share link puts the exercise and your code in a link that opens with it, graded', async () => {
    const a = await openLab(`#/exercises?ex=${ex.id}`);
    let link = '';
    try {
      await graded(a.page, ex.id);
      await typeCode(a.page, mistake.code);
      expect(await graded(a.page, ex.id)).toBe('fail');
      await a.page.getByRole('button', { name: 'Share link' }).click();
      await a.page.waitForFunction(() => (document.querySelector('.ex-share-input') as HTMLInputElement | null)?.value.includes('code='), null, SLOW);
      link = await a.page.locator('.ex-share-input').inputValue();
    } finally {
      await a.close();
    }
    const b = await openLab(new URL(link).hash);
    try {
      expect(await graded(b.page, ex.id)).toBe('fail');
      expect(await editorText(b.page, 'fragment')).toBe(mistake.code.fragment);
      expect(await b.page.locator('.ex-diagnosis').innerText()).toContain(mistake.message);
    } finally {
      await b.close();
    }
  });

  it('a link made for another version, or too long, is refused in words and the starter shown', async () => {
    const encoded = await encodeShare({ exercise: ex.id, ...ex.solution });
    if (!encoded.ok) throw new Error(encoded.message);
    const other = encoded.text.replace(/^1\./, '2.');
    const lab = await openLab(`#/exercises?ex=${ex.id}&code=${other}`);
    try {
      expect(await graded(lab.page, ex.id)).toBe('fail');
      expect(await lab.page.locator('.lab-status').innerText()).toMatch(/made for another version of the exercises \(link version 2; this lab reads version 1\)/);
      expect(await editorText(lab.page, 'fragment')).toBe(ex.starter.fragment);
      await go(lab.page, `#/exercises?ex=${ex.id}&code=1.${'A'.repeat(SHARE_MAX_LENGTH + 10)}`);
      expect(await graded(lab.page, ex.id)).toBe('fail');
      expect(await lab.page.locator('.lab-status').innerText()).toMatch(/This link is too long \(\d+ characters; a shared exercise has at most 6000\)/);
      expect(await editorText(lab.page, 'fragment')).toBe(ex.starter.fragment);
    } finally {
      await lab.close();
    }
  });
});
