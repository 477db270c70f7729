import type { Page } from 'playwright-core';
import type { ShaderPair } from '../../src/course/format';

// What the Exercises page's tests (exercises, course.*, guard.exercises) share: its own signal
// for a verdict (body.dataset.graded = '<exercise id>:<status>'), a route change that clears
// it first, and code typed into its two editors.

/** The status of the next verdict on exercise `id` (pass, fail, error, held…), waited for on the page's signal. */
export async function graded(page: Page, id: string, timeout = 150_000): Promise<string> {
  const handle = await page.waitForFunction(
    (x) => {
      const g = document.body.dataset.graded;
      return g && g.startsWith(`${x}:`) ? g : false;
    },
    id,
    { timeout },
  );
  return String(await handle.jsonValue()).split(':')[1];
}

/** A route of the lab (the shell remounts the page); the old verdict's signal goes first. */
export async function go(page: Page, hash: string): Promise<void> {
  await page.evaluate((h) => {
    delete document.body.dataset.graded;
    location.hash = h;
  }, hash);
}

/** `code` typed into the vertex and fragment editors. */
export async function typeCode(page: Page, code: ShaderPair): Promise<void> {
  for (const stage of ['vertex', 'fragment'] as const) await page.locator(`.ex-editor-${stage} .cm-content`).fill(code[stage]);
}
