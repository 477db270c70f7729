import { WebGPURenderer } from 'three/webgpu';

export type Backend = 'webgl' | 'webgpu';

const renderers = new Map<Backend, Promise<WebGPURenderer>>();

/**
 * One WebGPURenderer per backend for the page: 'webgl' is forceWebGL, 'webgpu' must be the
 * native backend — three falls back to WebGL2 in silence without an adapter, so that is an error here.
 */
export function rendererFor(backend: Backend): Promise<WebGPURenderer> {
  let r = renderers.get(backend);
  if (!r) {
    r = (async () => {
      const canvas = document.createElement('canvas');
      document.body.appendChild(canvas);
      const renderer = new WebGPURenderer({ canvas, antialias: false, forceWebGL: backend === 'webgl' });
      await renderer.init();
      const native = (renderer.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
      if (native !== (backend === 'webgpu')) throw new Error(`asked for the ${backend} backend, got ${native ? 'native WebGPU' : 'WebGL2'}`);
      renderer.setPixelRatio(1);
      return renderer;
    })();
    renderers.set(backend, r);
  }
  return r;
}

/** True when the renderer reads render targets back bottom row first (three's WebGL backend). */
export const readsBottomUp = (r: WebGPURenderer): boolean => (r.backend as unknown as { isWebGPUBackend?: boolean }).isWebGPUBackend !== true;
