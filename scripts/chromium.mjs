// Where the tests, the benchmarks and the screenshot script find Chromium, and how they start it.
import { existsSync } from 'node:fs';

export const CANDIDATES = ['/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome', '/usr/bin/google-chrome-stable'];

/** CHROME_PATH wins; otherwise the first Chromium found in the usual Debian/Ubuntu places. */
export function findChromium() {
  const override = process.env.CHROME_PATH;
  if (override) {
    if (!existsSync(override)) throw new Error(`CHROME_PATH is set to ${override}, but no file is there.`);
    return override;
  }
  return CANDIDATES.find((p) => existsSync(p)) ?? null;
}

// SwiftShader gives WebGL2 without a GPU; the network flags keep a closed network from
// stalling start-up.
export const LAUNCH_ARGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--disable-background-timer-throttling',
  '--disable-renderer-backgrounding',
];

// Native WebGPU needs all three flags (and a secure page such as http://127.0.0.1). A browser of
// its own: with them, SwiftShader's WebGL also logs driver performance notes ("GPU stall due to
// ReadPixels") that the WebGL tests, which hold the console quiet, would count.
export const WEBGPU_LAUNCH_ARGS = [...LAUNCH_ARGS, '--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader'];
