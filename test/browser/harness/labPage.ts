import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';

// What the lab tests read off a page: text, the canvas's pixels, and navigation by hash.

export const textOf = async (page: Page, selector: string): Promise<string> => (await page.locator(selector).textContent()) ?? '';

/** A screenshot of the canvas after `wait` ms (a few animation frames), decoded. */
export async function canvasPixels(page: Page, wait = 500, selector = '.lab-viewport canvas'): Promise<PNG> {
  await page.waitForTimeout(wait);
  return PNG.sync.read(await page.locator(selector).screenshot());
}

export async function gotoHash(page: Page, hash: string, wait = 300): Promise<void> {
  await page.evaluate((h) => (location.hash = h), hash);
  await page.waitForTimeout(wait);
}

/** Mean absolute channel difference, /255. */
export function meanDiff(a: PNG, b: PNG): number {
  let s = 0;
  for (let i = 0; i < a.data.length; i += 4) for (let c = 0; c < 3; c++) s += Math.abs(a.data[i + c] - b.data[i + c]);
  return s / ((a.data.length / 4) * 3);
}

/** Fraction of pixels whose r + g + b exceeds `threshold` (brighter than the background). */
export function litFraction(p: PNG, threshold = 60): number {
  let n = 0;
  for (let i = 0; i < p.data.length; i += 4) if (p.data[i] + p.data[i + 1] + p.data[i + 2] > threshold) n++;
  return n / (p.data.length / 4);
}
