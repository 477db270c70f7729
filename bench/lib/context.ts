import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser, type Page } from 'playwright-core';
import { REPO_ROOT, startBrowserServer, startViteServer } from '../../tools/browser/server';
import { chromiumVersion, gitState, provenanceOf, webglInfo, type Provenance, type WebGLInfo } from './provenance';

/** How long a bench page may take to start (Vite's first transform of every scene on a busy machine). */
const PAGE_START_MS = 180_000;

export interface BenchContext {
  /** Opens bench/page (every export of bench/page/*.ts as window.sl.scenes[name]) at the given viewport; with `webgpu`, in a Chromium with native WebGPU (started on first use). */
  openPage(width?: number, height?: number, options?: { webgpu?: boolean }): Promise<BenchPage>;
  /** Writes bench/results/<file> (or $BENCH_RESULTS_DIR/<file>: markdown, PNG …) and returns its path. */
  writeResult(file: string, content: string | Uint8Array): string;
  resultsDir: string;
  /** The Vite server's origin, for a bench that opens the lab itself (mount.bench.ts), and the browser to open it in. */
  baseURL: string;
  browser: Browser;
  /** Commit, tree state, date, browser, WebGL renderer, Node, CPUs (lib/provenance.ts); date = now. */
  provenance(): Promise<Provenance>;
  close(): Promise<void>;
}
export interface BenchPage {
  page: Page;
  call<T>(name: string, args?: unknown): Promise<T>;
  close(): Promise<void>;
}

export async function openBenchContext(): Promise<BenchContext> {
  // The tree as it is before any result of this run is written.
  const runStarted = new Date().toISOString();
  const git = gitState();
  const { server, url } = await startViteServer();
  const browserServer = await startBrowserServer();
  const browser: Browser = await chromium.connect(browserServer.wsEndpoint());
  // BENCH_RESULTS_DIR: a check run (after a move, on a busy machine) that must not replace the published results.
  const resultsDir = process.env.BENCH_RESULTS_DIR ?? join(REPO_ROOT, 'bench', 'results');
  mkdirSync(resultsDir, { recursive: true });
  // The WebGL renderer strings, read from the first bench page opened.
  let webgl: Promise<WebGLInfo | null> | null = null;
  // WebGPU's flags change what SwiftShader's WebGL logs, so the WebGL benches keep a browser without them
  let webgpu: { server: Awaited<ReturnType<typeof startBrowserServer>>; browser: Browser } | null = null;
  const webgpuBrowser = async () => {
    if (!webgpu) {
      const server = await startBrowserServer({ webgpu: true });
      webgpu = { server, browser: await chromium.connect(server.wsEndpoint()) };
    }
    return webgpu.browser;
  };
  const context: BenchContext = {
    resultsDir,
    baseURL: url,
    browser,
    async provenance() {
      if (!webgl) {
        const p = await context.openPage(64, 64);
        await p.close();
      }
      return { ...provenanceOf(git, runStarted, chromiumVersion(browser), await webgl), date: new Date().toISOString() };
    },
    async openPage(width = 1024, height = 1024, options = {}) {
      const page = await (options.webgpu ? await webgpuBrowser() : browser).newPage({ viewport: { width, height } });
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      // 'commit', then the page's own ready flag: Vite transforms the scenes cold on first load, which can outlast a 'load' wait.
      await page.goto(`${url}/bench/page/index.html`, { waitUntil: 'commit', timeout: PAGE_START_MS });
      await page.waitForFunction(() => (window as unknown as { sl?: { ready: boolean } }).sl?.ready === true, null, { timeout: PAGE_START_MS }).catch(() => {
        throw new Error(`bench page did not start: ${errors.join('; ')}`);
      });
      webgl ??= webglInfo(page).catch(() => null);
      await webgl;
      return {
        page,
        call: <T>(name: string, args?: unknown) =>
          page.evaluate(([n, a]) => (window as unknown as { sl: { scenes: Record<string, (x: unknown) => unknown> } }).sl.scenes[n as string](a), [name, args] as const) as Promise<T>,
        close: () => page.close(),
      };
    },
    writeResult(file, content) {
      const path = join(resultsDir, file);
      writeFileSync(path, content);
      return path;
    },
    async close() {
      if (webgpu) {
        await webgpu.browser.close();
        await webgpu.server.close();
      }
      await browser.close();
      await browserServer.close();
      await server.close();
    },
  };
  return context;
}
