import type { TestProject } from 'vitest/node';
import { startBrowserServer, startViteServer } from '../../../tools/browser/server';

declare module 'vitest' {
  export interface ProvidedContext {
    baseURL: string;
    wsEndpoint: string;
    /** The browser with native WebGPU (test/browser/webgpu*), apart from the WebGL one. */
    wsEndpointWebGPU: string;
  }
}

// One Vite server and one Chromium for the whole run; each test file opens its own page.
export default async function setup(project: TestProject) {
  const { server, url } = await startViteServer();
  const browser = await startBrowserServer();
  const webgpu = await startBrowserServer({ webgpu: true });
  project.provide('baseURL', url);
  project.provide('wsEndpoint', browser.wsEndpoint());
  project.provide('wsEndpointWebGPU', webgpu.wsEndpoint());
  return async () => {
    await webgpu.close();
    await browser.close();
    await server.close();
  };
}
