// The lab's shell and controls, driven as a student drives them: demo links, a demo changed
// and restored, a slider from the keyboard, a refused value, and the phone layout. Every wait
// is on the page's rendered signal (a mount's first frame), the URL, or animation frames.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { openLab } from './harness/page';
import { meanDiff, textOf } from './harness/labPage';
import { presets } from '../../src/lab/pages/lighting/presets';

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;

beforeAll(async () => {
  lab = await openLab('#/lighting');
  await lab.page.waitForFunction(() => document.body.dataset.rendered === 'lighting', null, { timeout: 120_000 });
});
afterAll(async () => lab?.close());

const GOURAUD = presets.find((p) => p.id === 'gouraud')!;

/** Goes to a hash (a remount) and waits for the page's first frame of it. */
async function show(page: Page, hash: string, id = 'lighting'): Promise<void> {
  await page.evaluate((h) => {
    delete document.body.dataset.rendered;
    // The same link again (as a student reopens it): the browser fires no hashchange by itself.
    if (decodeURIComponent(location.hash) === decodeURIComponent(h)) dispatchEvent(new HashChangeEvent('hashchange'));
    else location.hash = h;
  }, hash);
  await page.waitForFunction((pid) => document.body.dataset.rendered === pid, id, { timeout: 120_000 });
}

/** Two animation frames: whatever a control changed has been drawn. */
const frames = (page: Page) => page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
const picture = async (page: Page) => {
  await frames(page);
  return PNG.sync.read(await page.locator('.lab-viewport').screenshot());
};
/** Mean channel difference /255 of two pictures of one size (a size change is a failure, not NaN). */
const differ = (a: PNG, b: PNG) => {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  return meanDiff(a, b);
};
const hash = (page: Page) => page.evaluate(() => decodeURIComponent(location.hash));
const control = (page: Page, option: string) => page.locator(`.lab-panel .lil-controller[data-option="${option}"]`);
const numberBox = (page: Page, option: string) => control(page, option).locator('input[type=text], input[type=number]').first();

describe('demo links', () => {
  it('#/<page>?demo=<id> alone applies the demo: its controls, its text and its picture', async () => {
    const { page } = lab;
    await show(page, '#/lighting');
    expect(await numberBox(page, 'segments').inputValue()).toBe('64');
    await show(page, '#/lighting?demo=gouraud');
    expect(await numberBox(page, 'segments').inputValue()).toBe('12');
    expect(await control(page, 'shading').locator('select').inputValue()).toBe('vertex');
    expect(await textOf(page, '.lab-intro p')).toContain(GOURAUD.title);
    expect(await textOf(page, '.lab-modified')).toBe('');
    expect(await page.locator('.lab-preset select').inputValue()).toBe('gouraud');
    const byLink = await picture(page);
    // The same state written out in full draws the same picture, and repeating the demo's values is no change to it.
    await show(page, `#/lighting?${new URLSearchParams({ demo: 'gouraud', ...GOURAUD.state })}`);
    const written = await picture(page);
    expect(differ(byLink, written)).toBeLessThan(0.5);
    expect(await textOf(page, '.lab-modified')).toBe('');
    expect(await textOf(page, '.lab-status')).toBe('');
  });

  it('a key given beside the demo overrides its value and keeps the rest of the demo', async () => {
    const { page } = lab;
    await show(page, '#/lighting?demo=gouraud&segments=40');
    expect(await numberBox(page, 'segments').inputValue()).toBe('40');
    expect(await control(page, 'shading').locator('select').inputValue()).toBe('vertex');
    expect(await textOf(page, '.lab-intro p')).toContain(GOURAUD.title);
    expect(await textOf(page, '.lab-modified')).toBe('(modified)');
  });

  it('an unknown demo is reported in words and the page shows its own state', async () => {
    const { page } = lab;
    await show(page, '#/lighting?demo=no-such-demo');
    expect(await textOf(page, '.lab-status')).toContain('no demo "no-such-demo"');
    expect(await page.locator('.lab-preset select').inputValue()).toBe('');
  });
});

describe('a demo changed by a control', () => {
  it('keeps its title and text marked "(modified)", and "Back to demo" restores its state', async () => {
    const { page } = lab;
    await show(page, '#/lighting?demo=gouraud');
    const demoPicture = await picture(page);
    const box = numberBox(page, 'shininess');
    await box.fill('4');
    await box.press('Enter');
    await page.waitForFunction(() => location.hash.includes('m.shininess=4'));
    const intro = await textOf(page, '.lab-intro p');
    expect(intro).toBe(`${GOURAUD.title}: ${GOURAUD.description}`);
    expect(await textOf(page, '.lab-modified')).toBe('(modified)');
    // The link stays the demo's, with only what was changed beside it.
    expect(await hash(page)).toBe('#/lighting?demo=gouraud&m.shininess=4');
    expect(differ(await picture(page), demoPicture)).toBeGreaterThan(0.5);
    const back = page.getByRole('button', { name: 'Back to demo' });
    await expect.poll(() => back.isVisible()).toBe(true);
    await page.evaluate(() => delete document.body.dataset.rendered);
    await back.click();
    await page.waitForFunction(() => document.body.dataset.rendered === 'lighting', null, { timeout: 120_000 });
    expect(await hash(page)).toBe('#/lighting?demo=gouraud');
    expect(await numberBox(page, 'shininess').inputValue()).toBe(GOURAUD.state['m.shininess']);
    expect(await textOf(page, '.lab-modified')).toBe('');
    expect(await back.isVisible()).toBe(false);
    expect(differ(await picture(page), demoPicture)).toBeLessThan(0.5);
  });

  it('a value set back to the demo\'s leaves the link the demo\'s alone, even where that is the schema default', async () => {
    const { page } = lab;
    await show(page, '#/lighting?demo=gouraud&m.shininess=4');
    const box = numberBox(page, 'shininess');
    await box.fill(GOURAUD.state['m.shininess']); // 30: PhongModelMaterial's default, and the demo's
    await box.press('Enter');
    await page.waitForFunction(() => !location.hash.includes('m.shininess'));
    expect(await hash(page)).toBe('#/lighting?demo=gouraud');
    expect(await textOf(page, '.lab-modified')).toBe('');
  });
});

describe('controls', () => {
  it('are labelled in the lecture\'s words with the symbol, the API name and doc in the tooltip', async () => {
    const { page } = lab;
    await show(page, '#/lighting?demo=full-model');
    const diffuse = control(page, 'diffuse').first();
    expect((await diffuse.locator('.lil-name').textContent())?.replace(/\s+/g, ' ')).toBe('diffuse colour cd');
    expect(await diffuse.locator('.lil-name .lab-symbol sub').textContent()).toBe('d');
    expect(await diffuse.getAttribute('title')).toMatch(/^diffuse — c_d: diffuse reflectance/);
    expect(await control(page, 'shininess').locator('.lil-name').textContent()).toMatch(/^shininess p$/);
    expect(await control(page, 'specularModel').locator('.lil-name').textContent()).toBe('specular model');
  });

  it('a slider is focusable and operated by the arrow keys: value, URL and picture change', async () => {
    const { page } = lab;
    await show(page, '#/lighting?demo=gouraud');
    const before = await picture(page);
    const slider = control(page, 'segments').locator('.lil-slider');
    expect(await slider.getAttribute('role')).toBe('slider');
    expect(await slider.getAttribute('tabindex')).toBe('0');
    expect(await slider.getAttribute('aria-valuenow')).toBe('12');
    expect(await slider.getAttribute('aria-valuemin')).toBe('3');
    await slider.focus();
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => location.hash.includes('segments=13'));
    expect(await slider.getAttribute('aria-valuenow')).toBe('13');
    expect(await numberBox(page, 'segments').inputValue()).toBe('13');
    expect(differ(await picture(page), before)).toBeGreaterThan(0.3);
    await page.keyboard.press('End');
    await page.waitForFunction(() => location.hash.includes('segments=128'));
    await page.keyboard.press('Home');
    await page.waitForFunction(() => location.hash.includes('segments=3'));
    await page.keyboard.press('PageUp');
    await page.waitForFunction(() => location.hash.includes('segments=13'));
    expect(await slider.getAttribute('aria-valuenow')).toBe('13');
  });

  it('a typed value outside the schema is refused in words and the box shows the last good value', async () => {
    const { page } = lab;
    await show(page, '#/lighting?demo=gouraud');
    const box = numberBox(page, 'shininess');
    await box.fill('-5');
    await box.press('Enter');
    await page.waitForFunction(() => /got -5/.test(document.querySelector('.lab-status')?.textContent ?? ''));
    const status = await textOf(page, '.lab-status');
    expect(status).toContain('option "shininess" got -5');
    expect(status).toContain('allowed: a finite number ≥ 0');
    expect(status).toContain('kept 30');
    expect(await box.inputValue()).toBe('30');
    expect(await hash(page)).toBe('#/lighting?demo=gouraud');
    // Text that is no number at all: refused the same way, never read as its leading digits.
    await box.fill('12abc');
    await box.press('Enter');
    await page.waitForFunction(() => /got "12abc"/.test(document.querySelector('.lab-status')?.textContent ?? ''));
    expect(await box.inputValue()).toBe('30');
  });

  it('a typed value past the slider\'s end but allowed by the schema is taken as it is, not clamped', async () => {
    const { page } = lab;
    await show(page, '#/lighting?demo=gouraud');
    const box = numberBox(page, 'shininess');
    await box.fill('2000'); // the slider ends at 256; shininess has no upper bound
    await box.press('Enter');
    await page.waitForFunction(() => location.hash.includes('m.shininess=2000'));
    expect(await box.inputValue()).toBe('2000');
    expect(await textOf(page, '.lab-status')).toBe('');
  });
});

describe('at phone width (390 × 844)', () => {
  let phone: Lab;
  beforeAll(async () => {
    phone = await openLab('#/lighting', { width: 390, height: 844 });
    await phone.page.waitForFunction(() => document.body.dataset.rendered === 'lighting', null, { timeout: 120_000 });
  });
  afterAll(async () => phone?.close());

  it('nothing is wider than the screen, and the navigation scrolls with a hint or fits', async () => {
    const { page } = phone;
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    const nav = await page.locator('.lab-nav').evaluate((n) => ({ scroll: n.scrollWidth, client: n.clientWidth, overflowX: getComputedStyle(n).overflowX }));
    const hint = await page.locator('.lab-nav-wrap').evaluate((w) => w.classList.contains('more-right'));
    if (nav.scroll > nav.client) {
      expect(nav.overflowX).toBe('auto');
      expect(hint, 'a nav that scrolls shows a hint on its right').toBe(true);
      const arrow = await page.locator('.lab-nav-wrap').evaluate((w) => getComputedStyle(w, '::after').opacity);
      expect(arrow).toBe('1');
    } else expect(hint).toBe(false);
    // The last tab can be reached: focusing it scrolls it into view.
    const last = page.locator('.lab-tab').last();
    await last.focus();
    await expect.poll(async () => {
      const box = await last.boundingBox();
      return box !== null && box.x >= 0 && box.x + box.width <= 391;
    }).toBe(true);
  });

  it('the control panel folds away behind a toggle', async () => {
    const { page } = phone;
    const toggle = page.locator('.lab-panel-toggle');
    expect(await toggle.isVisible()).toBe(true);
    expect(await toggle.getAttribute('aria-expanded')).toBe('false');
    expect(await page.locator('.lab-panel').isVisible()).toBe(false);
    const collapsed = await page.locator('.lab-viewport').boundingBox();
    await toggle.click();
    expect(await toggle.getAttribute('aria-expanded')).toBe('true');
    expect(await page.locator('.lab-panel').isVisible()).toBe(true);
    expect(await control(page, 'shininess').isVisible()).toBe(true);
    const open = await page.locator('.lab-viewport').boundingBox();
    expect(open!.height).toBeLessThan(collapsed!.height);
    await toggle.click();
    expect(await page.locator('.lab-panel').isVisible()).toBe(false);
  });

  it('a clamped description has a "more" button that shows all of it', async () => {
    const { page } = phone;
    const p = page.locator('.lab-intro p');
    const more = page.locator('.lab-more');
    const clamped = await p.evaluate((e) => e.scrollHeight > e.clientHeight + 1);
    expect(clamped, "the Lighting page's description is longer than two lines at 390 px").toBe(true);
    expect(await more.isVisible()).toBe(true);
    const before = (await p.boundingBox())!.height;
    await more.click();
    expect((await p.boundingBox())!.height).toBeGreaterThan(before + 10);
    expect(await p.evaluate((e) => e.scrollHeight <= e.clientHeight + 1)).toBe(true);
    expect(await more.textContent()).toBe('less');
  });
});
