import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';

// What the lab tests read off a page: its text, and how far two pictures are apart. Pictures
// are read once the page raises its rendered signal (demoClaims.ts renderedPicture), never after a fixed wait.

export const textOf = async (page: Page, selector: string): Promise<string> => (await page.locator(selector).textContent()) ?? '';

/** Mean absolute channel difference, /255. */
export function meanDiff(a: PNG, b: PNG): number {
  let s = 0;
  for (let i = 0; i < a.data.length; i += 4) for (let c = 0; c < 3; c++) s += Math.abs(a.data[i + c] - b.data[i + c]);
  return s / ((a.data.length / 4) * 3);
}
