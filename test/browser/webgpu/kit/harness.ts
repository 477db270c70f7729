// The Node side of the WebGPU tests: not loaded by the page.
// Opens the WebGPURenderer harness page (test/browser/webgpu) in the shared Chromium.
import { openHarness, type HarnessPage } from '../../harness/page';

export const openWebGPUHarness = (): Promise<HarnessPage> => openHarness('/test/browser/webgpu/index.html');

/** The two backends every WebGPU test runs on: three's WebGL2 one (forceWebGL) and native WebGPU. */
export const BACKENDS = ['webgl', 'webgpu'] as const;
