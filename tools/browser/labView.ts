import type { Browser } from 'playwright-core';

// The page's view alone fills the window, above the shell's chrome (header, title, panel,
// status line), whatever the shell's layout: the picture is then exactly the window's size.
const VIEW_ONLY_CSS = `
  body { overflow: hidden !important; }
  .lab-viewport { position: fixed !important; inset: 0 !important; width: 100vw !important; height: 100vh !important; z-index: 2147483000 !important; }
`;

export interface LabViewRequest {
  /** The Vite server's origin (tools/browser/server.ts). */
  baseURL: string;
  pageId: string;
  query: URLSearchParams;
  width: number;
  height: number;
  /** How long to wait for the page's "rendered" signal. */
  timeoutMs?: number;
}

/** Why a lab view could not be rendered: the page's own words (its status line, its errors). */
export class LabViewError extends Error {}

/**
 * Opens the lab at #/<page>?<query> with only the page's view on screen, waits on the page's
 * "rendered" signal (src/lab/core/renderedSignal.ts), and returns the view as a PNG. A page
 * that reports a problem (its status line) or throws fails with that text.
 */
export async function renderLabView(browser: Browser, req: LabViewRequest): Promise<Buffer> {
  const context = await browser.newContext({ viewport: { width: req.width, height: req.height }, deviceScaleFactor: 1 });
  try {
    const tab = await context.newPage();
    const errors: string[] = [];
    const thrown = new Promise<false>((resolve) => tab.on('pageerror', (e) => (errors.push(e.message), resolve(false))));
    // Into the page's HTML itself, so the page's first frame is already drawn at the window's size.
    await tab.route('**/src/lab/index.html', async (route) => {
      const response = await route.fetch();
      const body = (await response.text()).replace('</head>', `<style>${VIEW_ONLY_CSS}</style></head>`);
      await route.fulfill({ response, body });
    });
    const query = req.query.toString();
    const timeout = req.timeoutMs ?? 180_000;
    // 'commit': Vite transforms the lab's modules on first load, which can outlast a 'load' wait; the signal below is what counts.
    await tab.goto(`${req.baseURL}/src/lab/index.html#/${req.pageId}${query ? `?${query}` : ''}`, { waitUntil: 'commit', timeout });
    const raised = await Promise.race([
      tab
        .waitForFunction((id) => document.body?.dataset.rendered === id || document.querySelector('.lab-status.has-errors') !== null, req.pageId, { timeout })
        .then(() => true)
        .catch(() => false),
      thrown,
    ]);
    const status = await tab.evaluate(() => document.querySelector('.lab-status')?.textContent?.trim() ?? '');
    if (errors.length || status) throw new LabViewError([...errors, status].filter(Boolean).join('; '));
    if (!raised) throw new LabViewError(`page ${req.pageId} raised no "rendered" signal within ${timeout / 1000} s`);
    return await tab.locator('.lab-viewport').screenshot();
  } finally {
    await context.close();
  }
}
