// npm run bench -- mount: how long the main thread is blocked while a lab page mounts. Per page,
// the longest task (a PerformanceObserver on 'longtask': every task over 50 ms) from the
// navigation to the page's rendered signal and MOUNT_SETTLE_MS after it: on a first load of the
// lab in a fresh tab (the bundle's own evaluation included), and on remounts by the navigation
// (ROUNDS rounds over every page, interleaved so that drift hits them alike). The target
// (issue 18): no task over 300 ms on this machine, none over 1 s when it is busy. Writes
// bench/results/mount.md and mount.json.
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import type { BenchContext } from './lib/context';
import { writeBenchResults } from './lib/provenance';
import { markdownTable, median } from './lib/stats';
import { REPO_ROOT } from '../tools/browser/server';

const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 3);
/** Tasks that start this long after the rendered signal still count: a page's work just after its first frame (a cost table, a verdict). */
const MOUNT_SETTLE_MS = 1000;
const START_MS = 180_000;
const TARGET_MS = 300;
const VIEWPORT = { width: 1280, height: 800 };

/** Installed before the lab's first script: every long task of the tab, with its start. */
const OBSERVE = () => {
  const w = window as unknown as { __longTasks: [number, number][] };
  w.__longTasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) w.__longTasks.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
};

export interface MountSample {
  /** The longest task, ms (0: none over 50 ms). */
  longest: number;
  /** Tasks over 50 ms. */
  count: number;
  /** Navigation (or hash change) to the rendered signal, ms. */
  toRendered: number;
}

const pageIds = () => readdirSync(join(REPO_ROOT, 'src/lab/pages'), { withFileTypes: true }).filter((d) => d.isDirectory()).map((d) => d.name).sort();

/** The long tasks since `since` (performance.now() ms), MOUNT_SETTLE_MS after the rendered signal, and the time to it. */
async function collect(tab: Page, id: string, since: number): Promise<MountSample> {
  await tab.waitForFunction((pid) => document.body?.dataset.rendered === pid, id, { timeout: START_MS, polling: 20 });
  const renderedAt = await tab.evaluate(() => performance.now());
  await tab.waitForTimeout(MOUNT_SETTLE_MS);
  const tasks = await tab.evaluate(([from, until]) => (window as unknown as { __longTasks: [number, number][] }).__longTasks.filter(([s]) => s >= from && s <= until), [since, renderedAt + MOUNT_SETTLE_MS] as const);
  return { longest: Math.max(0, ...tasks.map(([, d]) => d)), count: tasks.length, toRendered: renderedAt - since };
}

/** A fresh tab (no kept view, no cache of the page's modules in memory) opened at the page. */
async function firstLoad(ctx: BenchContext, id: string): Promise<MountSample> {
  const context = await ctx.browser.newContext({ viewport: VIEWPORT });
  try {
    const tab = await context.newPage();
    await tab.addInitScript(OBSERVE);
    await tab.goto(`${ctx.baseURL}/src/lab/index.html#/${id}`, { waitUntil: 'commit', timeout: START_MS });
    return await collect(tab, id, 0);
  } finally {
    await context.close();
  }
}

async function remount(tab: Page, id: string): Promise<MountSample> {
  const since = await tab.evaluate((pid) => {
    delete document.body.dataset.rendered;
    const t = performance.now();
    location.hash = `#/${pid}`;
    return t;
  }, id);
  return collect(tab, id, since);
}

export default async function mount(ctx: BenchContext): Promise<void> {
  const ids = pageIds();
  // Vite transforms modules on first request: one untimed load of every page first.
  for (const id of ids) await firstLoad(ctx, id);
  const first: Record<string, MountSample> = {};
  for (const id of ids) first[id] = await firstLoad(ctx, id);

  const again: Record<string, MountSample[]> = Object.fromEntries(ids.map((id) => [id, []]));
  const context = await ctx.browser.newContext({ viewport: VIEWPORT });
  const tab = await context.newPage();
  await tab.addInitScript(OBSERVE);
  await tab.goto(`${ctx.baseURL}/src/lab/index.html#/${ids[0]}`, { waitUntil: 'commit', timeout: START_MS });
  await tab.waitForFunction(() => !!document.body?.dataset.rendered, null, { timeout: START_MS });
  // Round by round, each page from another one (the first page is left for the second and back).
  for (let r = 0; r < ROUNDS; r++) for (const id of [...ids.slice(1), ids[0]]) again[id].push(await remount(tab, id));
  const errors = await tab.evaluate(() => document.querySelectorAll('.lab-status-error').length);
  await context.close();

  const worst = (xs: MountSample[]) => Math.max(...xs.map((s) => s.longest));
  const rows = ids.map((id) => {
    const s = again[id];
    return [id, first[id].longest.toFixed(0), first[id].toRendered.toFixed(0), median(s.map((x) => x.longest)).toFixed(0), worst(s).toFixed(0), median(s.map((x) => x.toRendered)).toFixed(0)];
  });
  const all = [...Object.values(first), ...Object.values(again).flat()];
  const over = ids.filter((id) => first[id].longest > TARGET_MS || worst(again[id]) > TARGET_MS);
  const md = `# Mount: the longest main-thread task while a page of the lab mounts

Each page opened in a fresh tab (first load: the lab's modules evaluated, the page mounted, its first frame drawn), then remounted from the navigation ${ROUNDS} times, interleaved with the other pages. A task counts from the navigation to ${MOUNT_SETTLE_MS} ms after the page's rendered signal; long tasks as Chromium's PerformanceObserver reports them (every task over 50 ms; 0: none). Target: none over ${TARGET_MS} ms.

${markdownTable(['page', 'first load: longest task ms', 'first load: ms to rendered', 'remount: longest task ms (median)', 'remount: longest task ms (worst)', 'remount: ms to rendered (median)'], rows)}

**Summary:** the longest task of all is ${Math.max(...all.map((s) => s.longest)).toFixed(0)} ms; ${over.length ? `over ${TARGET_MS} ms on ${over.join(', ')}` : `no page has a task over ${TARGET_MS} ms`}. ${errors ? `The last page showed ${errors} problem(s) in its status line.` : ''}

Raw samples: \`mount.json\`. Run: \`npm run bench -- mount\` (BENCH_ROUNDS=<n> for more remounts).`;
  await writeBenchResults(ctx, 'mount', md, { rounds: ROUNDS, settleMs: MOUNT_SETTLE_MS, firstLoad: first, remount: again });
  console.log(md);
}
