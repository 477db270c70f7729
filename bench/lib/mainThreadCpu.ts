import type { Page } from 'playwright-core';

/**
 * A reader of the page's main-thread CPU time in ms (Chrome DevTools' Performance.getMetrics
 * ThreadTime). Unlike a wall clock around a call, it leaves out the time the thread waits for
 * a core, which matters where the GPU is a CPU rasteriser drawing on the same cores meanwhile.
 */
export async function mainThreadCpu(page: Page): Promise<() => Promise<number>> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  return async () => {
    const { metrics } = await cdp.send('Performance.getMetrics');
    const thread = metrics.find((m) => m.name === 'ThreadTime');
    if (!thread) throw new Error('bench: this Chromium reports no ThreadTime in Performance.getMetrics');
    return thread.value * 1000;
  };
}
