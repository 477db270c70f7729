import { createServer, type ViteDevServer } from 'vite';
import { chromium, type BrowserServer } from 'playwright-core';
import { fileURLToPath } from 'node:url';
import { findChromium, LAUNCH_ARGS, WEBGPU_LAUNCH_ARGS } from '../../scripts/chromium.mjs';

export const REPO_ROOT = fileURLToPath(new URL('../../', import.meta.url));

/** A Vite dev server over the whole repository: the harness page, the lab and src/ all load from it. */
export async function startViteServer(): Promise<{ server: ViteDevServer; url: string }> {
  const server = await createServer({
    root: REPO_ROOT,
    configFile: false,
    logLevel: 'error',
    server: { host: '127.0.0.1', port: 0, strictPort: false, hmr: false, watch: null },
    // No dependency discovery: a re-optimisation would reload pages mid-test.
    optimizeDeps: { noDiscovery: true, include: [] },
  });
  await server.listen();
  const address = server.httpServer?.address();
  if (!address || typeof address === 'string') throw new Error('vite: no TCP address');
  return { server, url: `http://127.0.0.1:${address.port}` };
}

/** Headless Chromium with WebGL2 on SwiftShader; with `webgpu`, native WebGPU too (scripts/chromium.mjs says why apart). */
export async function startBrowserServer({ webgpu = false } = {}): Promise<BrowserServer> {
  const executablePath = findChromium();
  if (!executablePath) throw new Error('No Chromium found: run `node scripts/ensure-chromium.mjs` or set CHROME_PATH.');
  return chromium.launchServer({ executablePath, args: webgpu ? WEBGPU_LAUNCH_ARGS : LAUNCH_ARGS, headless: true });
}
