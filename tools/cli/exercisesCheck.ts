import { readFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import type { CheckLine } from '../../src/course/checkSet';
import { parseSet } from '../../src/course/validate';
import { builtInSet } from './builtInSet';
import { startBrowserServer } from '../browser/server';

// `npm run cli -- exercises check <file>`: the set is validated here (the same validation
// as the lab's), then graded in headless Chromium by the course's grader (tools/cli/check/).
// Exit code 0: every check holds; 1: a check failed; 2: the file is refused.

/** Not a file: the whole built-in course (lecture.json and extra/). */
export const BUILT_IN_NAME = 'built-in';

export interface CheckOutcome {
  code: number;
  lines: string[];
}

export async function checkExercisesFile(file: string, baseURL: string): Promise<CheckOutcome> {
  let parsed: ReturnType<typeof parseSet>;
  if (file === BUILT_IN_NAME) parsed = builtInSet();
  else {
    try {
      parsed = parseSet(readFileSync(file, 'utf8'));
    } catch (e) {
      return { code: 2, lines: [`exercises check: cannot read ${file}: ${(e as Error).message}`] };
    }
  }
  if (!parsed.ok) return { code: 2, lines: [`exercises check: ${file} is refused:`, ...parsed.errors.map((e) => `  ${e}`)] };
  const set = parsed.value;
  const server = await startBrowserServer();
  try {
    const browser = await chromium.connect(server.wsEndpoint());
    const tab = await browser.newPage();
    const errors: string[] = [];
    tab.on('pageerror', (e) => errors.push(e.message));
    await tab.goto(`${baseURL}/tools/cli/check/index.html`, { waitUntil: 'commit', timeout: 180_000 });
    await tab.waitForFunction(() => document.body?.dataset.ready === 'check', null, { timeout: 180_000 });
    const results = (await tab.evaluate((s) => window.checkExerciseSet(s), set as never)) as CheckLine[];
    if (errors.length) return { code: 1, lines: [`exercises check: the page failed: ${errors.join('; ')}`] };
    const bad = results.filter((r) => !r.ok);
    const lines = [`${file}: “${set.title}”, ${set.exercises.length} exercise${set.exercises.length === 1 ? '' : 's'}`];
    for (const r of results) lines.push(`${r.ok ? 'ok  ' : 'FAIL'} ${r.exercise} · ${r.what}: ${r.said}`);
    lines.push(bad.length ? `${bad.length} of ${results.length} checks failed` : `all ${results.length} checks hold`);
    return { code: bad.length ? 1 : 0, lines };
  } finally {
    await server.close();
  }
}
