import type { TestProject } from 'vitest/node';
import { startBrowserServer, startViteServer } from '../../../tools/browser/server';

declare module 'vitest' {
  export interface ProvidedContext {
    baseURL: string;
    wsEndpoint: string;
  }
}

// One Vite server and one Chromium for the whole run; each test file opens its own page.
export default async function setup(project: TestProject) {
  const { server, url } = await startViteServer();
  const browser = await startBrowserServer();
  project.provide('baseURL', url);
  project.provide('wsEndpoint', browser.wsEndpoint());
  return async () => {
    await browser.close();
    await server.close();
  };
}
