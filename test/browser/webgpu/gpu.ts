// One WebGPURenderer per backend for the page, resized per call. 'webgl' is three's WebGL2
// backend (forceWebGL: true); 'webgpu' must be the native one: without an adapter three falls
// back to WebGL2 with a warning only, so the backend is checked, never assumed.
import { WebGPURenderer, type Lighting } from 'three/webgpu';

export type Backend = 'webgl' | 'webgpu';

const renderers = new Map<Backend, WebGPURenderer>();

export async function gpuRenderer(backend: Backend, width: number, height: number): Promise<WebGPURenderer> {
  let r = renderers.get(backend);
  if (!r) {
    r = new WebGPURenderer({ forceWebGL: backend === 'webgl', antialias: false, alpha: false });
    await r.init();
    document.body.appendChild(r.domElement);
    renderers.set(backend, r);
  }
  const native = (r.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  if (native !== (backend === 'webgpu')) throw new Error(`asked for the ${backend} backend, three gave ${native ? 'WebGPU' : 'WebGL2'}`);
  r.setPixelRatio(1);
  r.setSize(width, height, false);
  r.setClearColor(0x000000, 1);
  return r;
}

/** A renderer of its own (not the shared one) with `lighting`, checked for its backend and sized: for light sequences that count builds. */
export async function freshLitRenderer(backend: Backend, size: number, lighting: Lighting): Promise<WebGPURenderer> {
  const r = new WebGPURenderer({ forceWebGL: backend === 'webgl', antialias: false, alpha: false });
  r.lighting = lighting;
  await r.init();
  const native = (r.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  if (native !== (backend === 'webgpu')) throw new Error(`asked for the ${backend} backend, three gave ${native ? 'WebGPU' : 'WebGL2'}`);
  r.setPixelRatio(1);
  r.setSize(size, size, false);
  r.setClearColor(0x000000, 1);
  document.body.appendChild(r.domElement);
  return r;
}
