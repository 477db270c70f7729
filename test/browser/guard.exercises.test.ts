import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openLab } from './harness/page';
import { BUILT_IN } from '../../src/course/sets';
import { encodeShare } from '../../src/lab/pages/exercises/shareLink';
import { PROGRESS_KEY } from '../../src/course/progress';
import { CHECK_MARK, IN_FLIGHT_PREFIX } from '../../src/lab/pages/exercises/checker';
import { inFlight } from '../../src/course/guard/inFlight';
import type { ShaderPair } from '../../src/course/format';
import { go, graded as gradedWithin } from './exercisesPage';

// Shaders that loop too long, on the Exercises page, as they arrive: typed by a student, from
// a share link, from a saved draft, from a teacher's file. Each ends in words saying what was
// too long, and the page keeps answering while it grades: a 20 ms timer in the page records
// the longest gap between its ticks (and a long-task observer the longest task), for every
// check. The figures (time to the verdict, longest gap) are logged per loop form.

/** The exercise the loops are typed into: its views set `shininess` (30), the bound of the uniform loop. */
const EX = BUILT_IN.exercises.find((e) => e.id === 'phong-specular')!;
/** The longest the page may stop answering (issue 18: 1 s), and the longest to a verdict (20 s). */
const MAX_GAP_MS = 1000;
const MAX_VERDICT_MS = 20_000;
const graded = (page: Page, id: string) => gradedWithin(page, id, MAX_VERDICT_MS);
/**
 * The longest gap a correct shader's check gave in this run (the baseline test): its compile
 * is one task the page cannot split (SwiftShader has no KHR_parallel_shader_compile). On a
 * machine so busy that it alone holds the page longer than 1 s, the bound is twice it, as in
 * the Shader editor's guard test (guard.test.ts); on a quiet machine it is 1 s.
 */
let baselineGap = 0;
const gapBound = () => Math.max(MAX_GAP_MS, 2 * baselineGap);

const VERTEX = `varying vec3 vPos;
void main() {
  vPos = position;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
const fragment = (loop: string) => `varying vec3 vPos;
uniform float shininess;
void main() {
  vec3 p = vPos;
  float a = 0.0;
  ${loop}
  gl_FragColor = vec4(vec3(fract(a)), 1.0);
}`;

const FORMS: { name: string; code: ShaderPair }[] = [
  { name: 'while (true), break at 1e30', code: { vertex: VERTEX, fragment: fragment('while (true) { a += sin(a + p.x); if (a > 1e30) break; }') } },
  { name: 'for of 10^7', code: { vertex: VERTEX, fragment: fragment('for (int i = 0; i < 10000000; i++) { a += sin(a + p.x); }') } },
  { name: 'do … while', code: { vertex: VERTEX, fragment: fragment('do { a += sin(a + p.x); } while (a < 1e30);') } },
  { name: 'nested for, no braces', code: { vertex: VERTEX, fragment: fragment('for (int i = 0; i < 100000; i++)\n    for (int j = 0; j < 100000; j++) a += sin(a + p.x);') } },
  { name: 'for with a uniform bound (shininess · 10^6)', code: { vertex: VERTEX, fragment: fragment('for (int i = 0; i < int(shininess) * 1000000; i++) { a += sin(a + p.x); }') } },
  {
    name: 'while (true) in the vertex shader',
    code: { vertex: VERTEX.replace('vPos = position;', 'float b = 0.0;\n  while (true) { b += sin(b + position.x); if (b > 1e30) break; }\n  vPos = position + b * 1e-30;'), fragment: fragment('a = p.x;') },
  },
];

/**
 * In the page, before its scripts: a 20 ms timer's gaps between ticks longer than 40 ms (start
 * and end), and the longest task, since the last reset.
 */
function installMonitor(): void {
  const w = window as unknown as { slMon: { gaps: [number, number][]; task: number; last: number; since: number; reset(): void } };
  const mon = {
    gaps: [] as [number, number][],
    task: 0,
    last: performance.now(),
    since: performance.now(),
    reset() {
      mon.gaps = [];
      mon.task = 0;
      mon.last = mon.since = performance.now();
    },
  };
  w.slMon = mon;
  setInterval(() => {
    const now = performance.now();
    if (now - mon.last > 40) mon.gaps.push([mon.last, now]);
    mon.last = now;
  }, 20);
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) mon.task = Math.max(mon.task, e.duration);
    }).observe({ type: 'longtask' });
  } catch {
    /* no long-task timing: the timer's gaps still bound the page */
  }
}

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;
beforeAll(async () => {
  lab = await openLab('#/exercises');
  await lab.page.addInitScript(installMonitor);
  await lab.page.evaluate(installMonitor);
}, 120_000);
afterAll(async () => lab?.close());

const resetMonitor = (page: Page) => page.evaluate(() => (window as unknown as { slMon: { reset(): void } }).slMon.reset());
/**
 * The longest gap since the reset (`gap`), and the longest from the first check on
 * (`checkGap`: the gaps that end after the page's first check mark since the reset; on a
 * fresh load the gaps before it are the lab's start and the page's mount, not the grading).
 */
const monitor = (page: Page) =>
  page.evaluate((mark) => {
    const m = (window as unknown as { slMon: { gaps: [number, number][]; task: number; last: number; since: number } }).slMon;
    const gaps = [...m.gaps, [m.last, performance.now()] as [number, number]];
    const from = performance.getEntriesByName(mark).map((e) => e.startTime).find((t) => t >= m.since) ?? 0;
    const longest = (list: [number, number][]) => Math.round(Math.max(0, ...list.map(([a, b]) => b - a)));
    return { gap: longest(gaps), checkGap: longest(gaps.filter(([, b]) => b > from)), task: Math.round(m.task) };
  }, CHECK_MARK);



/** A new load of the lab at `hash` (a real reload, not a hash change: the page starts afresh from storage). */
async function reload(page: Page, hash: string): Promise<void> {
  await page.evaluate((h) => history.replaceState(null, '', h), hash);
  await page.reload({ waitUntil: 'commit' });
}

const summary = (page: Page) => page.locator('.ex-verdict .ex-summary').innerText();

/** The code typed into the editors and checked; the time to the verdict and the page's longest gap meanwhile. */
async function typeAndCheck(page: Page, code: ShaderPair) {
  for (const stage of ['vertex', 'fragment'] as const) await page.locator(`.ex-editor-${stage} .cm-content`).fill(code[stage]);
  await resetMonitor(page);
  const t = Date.now();
  await page.evaluate(() => delete document.body.dataset.graded);
  await page.getByRole('button', { name: /^Check/ }).click();
  const status = await graded(page, EX.id);
  return { status, ms: Date.now() - t, ...(await monitor(page)) };
}

describe('the Exercises page bounds the loops of what it grades', () => {
  it('baseline: the solution typed in passes, with the guard (its longest gap, for the bound and the figures)', async () => {
    const { page } = lab;
    await go(page, `#/exercises?ex=${EX.id}`);
    await graded(page, EX.id);
    const r = await typeAndCheck(page, EX.solution);
    console.log(`guard [exercises, baseline] the solution: verdict in ${r.ms} ms; longest gap ${r.gap} ms, longest task ${r.task} ms`);
    expect(r.status).toBe('pass');
    baselineGap = r.gap;
  });

  for (const form of FORMS)
    it(`${form.name}: stopped by the loop guard, told in words, within 20 s, no gap over 1 s`, async () => {
      const { page } = lab;
      const r = await typeAndCheck(page, form.code);
      console.log(`guard [exercises] ${form.name}: verdict in ${r.ms} ms; longest gap ${r.gap} ms, longest task ${r.task} ms (bound ${gapBound()} ms)`);
      expect(r.status).toBe('error');
      const said = await summary(page);
      expect(said).toMatch(/loop guard stopped them/);
      expect(said).toMatch(form.name.includes('vertex') ? /vertex shader's loops ran past 256 iterations/ : /fragment shader's loops ran past 1024 iterations/);
      expect(await page.locator('.ex-badge').innerText()).toBe('Not graded');
      expect(r.ms).toBeLessThan(MAX_VERDICT_MS);
      expect(r.gap).toBeLessThan(gapBound());
      // the page still grades: the solution passes after it
      expect((await typeAndCheck(page, EX.solution)).status).toBe('pass');
    });

  it('a loop that ends within the budget but would run too long at full size: told as too long for the view, not drawn', async () => {
    const { page } = lab;
    const r = await typeAndCheck(page, { vertex: VERTEX, fragment: fragment('for (int i = 0; i < 1000; i++) { a += sin(a + p.x); }') });
    console.log(`guard [exercises] for of 1000 (under the budget, too long for a view): verdict in ${r.ms} ms; longest gap ${r.gap} ms`);
    expect(r.status).toBe('error');
    expect(await summary(page)).toMatch(/would run about [\d.]+ million iterations to draw this view \(at most 1000 for one pixel\); grading draws at most 2 million a view/);
    expect(r.gap).toBeLessThan(gapBound());
  });

  it('from a share link: the loop is stopped and told, the page answering', async () => {
    const { page } = lab;
    /** Opens a share link of `code`: its verdict, the time to it and the page's gaps meanwhile. */
    const openLink = async (code: ShaderPair) => {
      const encoded = await encodeShare({ exercise: EX.id, ...code });
      if (!encoded.ok) throw new Error(encoded.message);
      await resetMonitor(page);
      const t = Date.now();
      await go(page, `#/exercises?ex=${EX.id}&code=${encoded.text}`);
      const status = await graded(page, EX.id);
      return { status, ms: Date.now() - t, ...(await monitor(page)) };
    };
    // a link remounts the page, whose first check compiles in a new context: a link to the
    // solution is the baseline for this case, as the typed solution is for the typed ones
    const correct = await openLink(EX.solution);
    expect(correct.status).toBe('pass');
    const m = await openLink(FORMS[0].code);
    expect(m.status).toBe('error');
    expect(await summary(page)).toMatch(/loop guard stopped them/);
    const again = await openLink(EX.solution);
    const bound = Math.max(gapBound(), 2 * Math.max(correct.checkGap, again.checkGap));
    console.log(`guard [exercises, link] ${FORMS[0].name}: verdict in ${m.ms} ms; longest gap from the check on ${m.checkGap} ms (${m.gap} ms with the page's remount); a link to the solution ${correct.checkGap} and ${again.checkGap} ms; bound ${bound} ms`);
    expect(m.checkGap).toBeLessThan(bound);
  });

  it('from a saved draft, on load: the loop is stopped and told, the page answering', async () => {
    const { page } = lab;
    const loadWithDraft = async (code: ShaderPair) => {
      await page.evaluate(
        ([key, id, c]) => localStorage.setItem(key, JSON.stringify({ sets: { 'built-in': { passed: [], drafts: { [id]: c }, attempts: {} } } })),
        [PROGRESS_KEY, EX.id, code] as const,
      );
      await reload(page, `#/exercises?ex=${EX.id}`);
      const status = await graded(page, EX.id);
      return { status, ...(await monitor(page)) };
    };
    // a fresh load's first check compiles the target and the draft in a new context (the
    // rasteriser's first compiles are its slowest): the same load with a correct draft is the
    // baseline for this case, as the baseline test is for the typed ones
    const correct = await loadWithDraft(EX.solution);
    expect(correct.status).toBe('pass');
    const m = await loadWithDraft(FORMS[1].code);
    expect(m.status).toBe('error');
    expect(await summary(page)).toMatch(/loop guard stopped them/);
    expect((await page.locator('.ex-editor-fragment .cm-line').allTextContents()).join('\n')).toBe(FORMS[1].code.fragment);
    // and the same load once more after it: the machine's state on either side of the case
    const again = await loadWithDraft(EX.solution);
    const bound = Math.max(gapBound(), 2 * Math.max(correct.checkGap, again.checkGap));
    console.log(`guard [exercises, draft] ${FORMS[1].name}: longest gap from the check on ${m.checkGap} ms (${m.gap} ms with the lab's start and the page's mount); a correct draft's load ${correct.checkGap} and ${again.checkGap} ms; bound ${bound} ms`);
    expect(m.checkGap).toBeLessThan(bound);
  });

  it('from a teacher’s file whose solution loops: the set is refused, in words, the page answering', async () => {
    const { page } = lab;
    const set = { format: 'shading-lab-exercises/1', title: 'Loops', exercises: [{ ...EX, id: 'looping', solution: FORMS[0].code, mistakes: [] }] };
    await resetMonitor(page);
    const t = Date.now();
    await page.locator('.ex-open-input').setInputFiles({ name: 'loops.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(set)) });
    await page.waitForFunction(() => /was refused/.test(document.querySelector('.ex-set-message')?.textContent ?? ''), null, { timeout: MAX_VERDICT_MS });
    const ms = Date.now() - t;
    const m = await monitor(page);
    const said = await page.locator('.ex-set-message').innerText();
    expect(said).toMatch(/The exercise set loops\.json was refused/);
    expect(said).toMatch(/exercises\[0\]\.solution was not run to the end: View “[^”]+”: The fragment shader's loops ran past 1024 iterations/);
    expect(ms).toBeLessThan(MAX_VERDICT_MS);
    console.log(`guard [exercises, file] a solution with ${FORMS[0].name}: refused in ${ms} ms; longest gap ${m.gap} ms`);
    expect(m.gap).toBeLessThan(gapBound());
  });
});

describe('a draft that was being checked when the page died is not run again on load', () => {
  /** Leaves `code` as a page that froze in its check leaves it (the draft saved, the check's mark still set), and reloads. */
  async function loadHeld(page: Page, code: ShaderPair): Promise<void> {
    // the mark as inFlight's begin() writes it, computed here with a stand-in store
    const marks = new Map<string, string>();
    inFlight({ getItem: (k) => marks.get(k) ?? null, setItem: (k, v) => void marks.set(k, v), removeItem: (k) => void marks.delete(k) }, IN_FLIGHT_PREFIX).begin(
      `built-in/${EX.id}`,
      `${code.vertex}\n//--- fragment ---\n${code.fragment}`,
    );
    expect(marks.size).toBe(1);
    await page.evaluate(
      ([key, id, c, m]) => {
        localStorage.setItem(key, JSON.stringify({ sets: { 'built-in': { passed: [], drafts: { [id]: c }, attempts: {} } } }));
        for (const [k, v] of m) localStorage.setItem(k, v);
      },
      [PROGRESS_KEY, EX.id, code, [...marks]] as const,
    );
    await reload(page, `#/exercises?ex=${EX.id}`);
    expect(await graded(page, EX.id)).toBe('held');
  }
  /** Presses Run on the held draft: the verdict, and the page's longest gap meanwhile. */
  async function runHeld(page: Page) {
    await resetMonitor(page);
    await page.evaluate(() => delete document.body.dataset.graded);
    await page.getByRole('button', { name: 'Run the check' }).click();
    return { status: await graded(page, EX.id), ...(await monitor(page)) };
  }

  it('held with a message and a Run button; the button checks it and the guard gives its verdict in words', async () => {
    const { page } = lab;
    // Run on a fresh load is the new context's first check (its first compiles are the
    // rasteriser's slowest): a correct held draft's Run is the baseline, as in the draft case
    await loadHeld(page, EX.solution);
    const correct = await runHeld(page);
    expect(correct.status).toBe('pass');
    const code = FORMS[0].code;
    await loadHeld(page, code);
    // no check ran: the state is still held a moment later, nothing was drawn as yours
    await page.waitForTimeout(1500);
    expect(await page.evaluate(() => document.body.dataset.graded)).toBe(`${EX.id}:held`);
    expect(await page.locator('.ex-badge').innerText()).toBe('Not run');
    expect(await summary(page)).toMatch(/was being checked when the page last stopped .* so it was not run again\. Press Run to check it\./);
    expect((await page.locator('.ex-editor-fragment .cm-line').allTextContents()).join('\n')).toBe(code.fragment);
    const run = page.getByRole('button', { name: 'Run the check' });
    await expect(run.isVisible()).resolves.toBe(true);
    const m = await runHeld(page);
    expect(m.status).toBe('error');
    expect(await summary(page)).toMatch(/loop guard stopped them/);
    expect(await run.isVisible()).toBe(false);
    // the verdict cleared the mark: a reload checks the draft again (and the guard stops it again)
    expect(await page.evaluate((k) => Object.keys(localStorage).filter((x) => x.startsWith(k)), `${IN_FLIGHT_PREFIX}:checking:`)).toEqual([]);
    // and the correct held draft's Run once more after it: the machine's state on either side of the case
    await loadHeld(page, EX.solution);
    const again = await runHeld(page);
    const bound = Math.max(gapBound(), 2 * Math.max(correct.gap, again.gap));
    console.log(`guard [exercises, held] ${FORMS[0].name}: longest gap after Run ${m.gap} ms; a correct held draft's Run ${correct.gap} and ${again.gap} ms; bound ${bound} ms`);
    expect(m.gap).toBeLessThan(bound);
  });
});
