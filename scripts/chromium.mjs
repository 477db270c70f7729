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

// SwiftShader gives WebGL2 and WebGPU without a GPU (native WebGPU needs all three of its
// flags, and a secure page such as http://127.0.0.1); the network flags keep a closed
// network from stalling start-up. The WebGL renderer string is the same with or without
// the WebGPU flags (ANGLE on SwiftShader's Vulkan either way).
export const LAUNCH_ARGS = [
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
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
