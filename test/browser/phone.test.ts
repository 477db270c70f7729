// Every lab page on a phone (390 × 844, touch, a mobile browser's viewport): its content fits
// the width — the document does not scroll sideways and neither does any scrolling area of
// the page — with the controls folded and unfolded; on the Exercises page the verdict of a
// tapped Check is on screen and inside the width; the code editors say how the keyboard
// leaves them (Esc, then Tab), and it does. The pages are found from the navigation's links,
// as a student finds them, and each is read once it raised its rendered signal.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readdirSync, existsSync } from 'node:fs';
import { chromium, type Browser, type Page } from 'playwright-core';
import { inject } from 'vitest';

const PHONE = { width: 390, height: 844 };
let browser: Browser;
let page: Page;
let ids: string[] = [];
const errors: string[] = [];
/** Each page's Notes link as the shell showed it (read while the pages are visited for their widths). */
const notesLinks = new Map<string, { shown: boolean; href: string }>();

beforeAll(async () => {
  browser = await chromium.connect(inject('wsEndpoint'));
  const context = await browser.newContext({ viewport: PHONE, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  page = await context.newPage();
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${inject('baseURL')}/src/lab/index.html#/`, { waitUntil: 'commit', timeout: 180_000 });
  await page.waitForSelector('.lab-nav a', { timeout: 180_000 });
  if (!(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')))) throw new Error('Chromium gave no WebGL2 context: the lab needs WebGL2.');
  ids = await page.$$eval('.lab-nav a', (links) => links.map((a) => (a as HTMLAnchorElement).hash.replace(/^#\//, '')));
});
afterAll(async () => browser?.close());

/** Goes to a page and waits for its rendered signal. */
async function show(id: string): Promise<void> {
  await page.evaluate((h) => {
    delete document.body.dataset.rendered;
    // The same page again is a remount too (the browser fires no hashchange by itself).
    if (location.hash === h) dispatchEvent(new HashChangeEvent('hashchange'));
    else location.hash = h;
  }, `#/${id}`);
  await page.waitForFunction((pid) => document.body.dataset.rendered === pid, id, { timeout: 120_000 }).catch(() => {
    throw new Error(`page "${id}" raised no rendered signal at phone size: ${errors.join('; ') || 'no page error'}`);
  });
}

/**
 * What does not fit the width: the document scrolling sideways, any element that scrolls
 * sideways (overflow auto or scroll with scrollWidth > clientWidth), and any element that
 * reaches past the window's sides unless it is cut off on purpose (an ellipsis). The tab
 * strip of the lab's header is left out: it is the one row meant to scroll sideways (with
 * its arrows), and it is the shell's, not the page's.
 */
const overflows = (p: Page) =>
  p.evaluate(() => {
    const found: string[] = [];
    const W = document.documentElement.clientWidth;
    const describe = [(e: Element) => e.tagName.toLowerCase() + (typeof e.className === 'string' && e.className.trim() ? `.${e.className.trim().split(/\s+/).join('.')}` : '')][0];
    if (document.documentElement.scrollWidth > W) found.push(`the document is ${document.documentElement.scrollWidth} px wide in a ${W} px window`);
    for (const e of Array.from(document.querySelectorAll<HTMLElement>('body *'))) {
      if (e.closest('.lab-nav')) continue;
      const style = getComputedStyle(e);
      if (/auto|scroll/.test(style.overflowX) && e.clientWidth > 0 && e.scrollWidth > e.clientWidth + 1) {
        found.push(`${describe(e)} scrolls sideways: ${e.scrollWidth} px of content in ${e.clientWidth} px`);
        continue;
      }
      const r = e.getBoundingClientRect();
      if (r.width <= 1 || style.visibility === 'hidden' || (r.left >= -1 && r.right <= W + 1)) continue;
      let clip = e.parentElement;
      while (clip && getComputedStyle(clip).overflowX === 'visible') clip = clip.parentElement;
      if (clip && (getComputedStyle(clip).textOverflow === 'ellipsis' || /auto|scroll/.test(getComputedStyle(clip).overflowX))) continue;
      found.push(`${describe(e)} reaches ${Math.round(r.left)}..${Math.round(r.right)} px in a ${W} px window ("${(e.textContent ?? '').trim().slice(0, 40)}")`);
    }
    return found;
  });

describe('the lab on a phone (390 × 844, touch)', () => {
  it('the navigation lists every page of src/lab/pages', () => {
    const dirs = readdirSync('src/lab/pages').filter((d) => existsSync(`src/lab/pages/${d}/index.ts`));
    expect(ids.length).toBeGreaterThanOrEqual(8);
    expect([...ids].sort()).toEqual(dirs.sort());
  });

  it('every page fits the width, with the controls folded and unfolded', async () => {
    const found: string[] = [];
    for (const id of ids) {
      await show(id);
      notesLinks.set(id, await page.locator('.lab-notes').evaluate((a) => ({ shown: !(a as HTMLAnchorElement).hidden && a.getClientRects().length > 0, href: (a as HTMLAnchorElement).href })));
      found.push(...(await overflows(page)).map((m) => `#/${id}: ${m}`));
      await page.locator('.lab-panel-toggle[aria-expanded=false]').tap();
      found.push(...(await overflows(page)).map((m) => `#/${id} (controls shown): ${m}`));
      await page.locator('.lab-panel-toggle').tap();
    }
    expect(found, found.join('\n')).toEqual([]);
    expect(errors).toEqual([]);
  });

  it("each page's Notes link opens one of the course's notes (docs/notes), served with the lab", async () => {
    const linked = [...notesLinks].filter(([, l]) => l.shown);
    expect(linked.length).toBeGreaterThanOrEqual(8);
    for (const [id, { href }] of linked) {
      expect(new URL(href).pathname, `the ${id} page's notes`).toMatch(/\/docs\/notes\/[\w-]+\.md$/);
      const got = await page.evaluate(async (u) => {
        const r = await fetch(u);
        return { status: r.status, text: await r.text() };
      }, href);
      expect(got.status, `${id}: ${href}`).toBe(200);
      expect(got.text, `${id}: ${href}`).toMatch(/^# \S/);
    }
  });

  it('on the Exercises page, the verdict of a tapped Check is on screen and inside the width', async () => {
    await show('exercises');
    const check = page.locator('.ex-toolbar .ex-btn-primary');
    await check.scrollIntoViewIfNeeded();
    await page.evaluate(() => delete document.body.dataset.graded);
    await check.tap();
    await page.waitForFunction(() => !!document.body.dataset.graded, null, { timeout: 120_000 });
    const verdict = page.locator('.ex-page [role=status]');
    await expect.poll(() => verdict.count()).toBe(1);
    const box = await verdict.evaluate((v) => {
      const r = v.getBoundingClientRect();
      const head = v.firstElementChild!.getBoundingClientRect();
      const scroller = v.closest('.lab-viewport')!.getBoundingClientRect();
      return { left: r.left, right: r.right, headTop: head.top, headBottom: head.bottom, top: scroller.top, bottom: Math.min(scroller.bottom, innerHeight), width: innerWidth, text: v.textContent ?? '' };
    });
    expect(box.text).toMatch(/\S/);
    expect(box.left).toBeGreaterThanOrEqual(0);
    expect(box.right).toBeLessThanOrEqual(box.width);
    // Its first line (the badge and the summary) is inside the part of the page on screen.
    expect(box.headTop).toBeGreaterThanOrEqual(box.top);
    expect(box.headBottom).toBeLessThanOrEqual(box.bottom);
  });

  for (const [id, editor] of [['exercises', '.ex-editor-fragment .cm-content'], ['editor', '.editor-cm .cm-content']] as const) {
    it(`#/${id}: a visible note says Esc then Tab leaves the code editor, and it does`, async () => {
      await show(id);
      const note = page.locator('.lab-code-keys').first();
      await note.scrollIntoViewIfNeeded();
      expect(await note.isVisible()).toBe(true);
      expect(await note.textContent()).toMatch(/Esc then Tab \(within 2 s\) leaves the editor/);
      const content = page.locator(editor);
      await content.tap();
      await page.keyboard.press('Tab'); // inside the editor Tab indents: focus stays
      expect(await page.evaluate(() => !!document.activeElement?.closest('.cm-editor'))).toBe(true);
      // CodeMirror leaves Tab to the browser for 2 s after an Esc. On a loaded machine the two
      // presses can land further apart than that: such a try is timed and retried, a miss
      // within the 2 s fails.
      await page.evaluate(() => {
        const w = window as unknown as { keyTimes: Record<string, number> };
        w.keyTimes = {};
        addEventListener('keydown', (e) => (w.keyTimes[e.key] = performance.now()), { capture: true });
      });
      let left = false;
      for (let attempt = 0; attempt < 3 && !left; attempt++) {
        await content.focus();
        await page.keyboard.press('Escape');
        await page.keyboard.press('Tab');
        left = await page.evaluate(() => !document.activeElement?.closest('.cm-editor'));
        const gap = await page.evaluate(() => {
          const t = (window as unknown as { keyTimes: Record<string, number> }).keyTimes;
          return t.Tab - t.Escape;
        });
        if (!left) expect(gap, 'Tab came within 2 s of Esc and still indented').toBeGreaterThan(1900);
      }
      expect(left).toBe(true);
    });
  }
});
